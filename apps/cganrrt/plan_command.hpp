#pragma once

#include <CLI/CLI.hpp>

namespace cganrrt::apps {

// `cganrrt plan`: plan on one map and report the run.
void setup_plan_command(CLI::App& app);

}  // namespace cganrrt::apps
