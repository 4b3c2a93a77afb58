#pragma once

#include <CLI/CLI.hpp>

namespace cganrrt::apps {

// `cganrrt calibrate`: choose a probability-head generator's region threshold on a dataset split
// (a sweep of the connectivity test) and write gen.pt with it.
void setup_calibrate_command(CLI::App& app);

}  // namespace cganrrt::apps
