#pragma once

#include <CLI/CLI.hpp>

namespace cganrrt::apps {

// `cganrrt eval`: the paper's connectivity test plus region scores on a dataset's test splits.
void setup_eval_command(CLI::App& app);

}  // namespace cganrrt::apps
