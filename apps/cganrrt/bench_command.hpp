#pragma once

#include <CLI/CLI.hpp>

namespace cganrrt::apps {

// `cganrrt bench`: Table I of the paper done properly: CGAN-RRT* against RRT* on many problems
// and seeds, measured against the exact optimum.
void setup_bench_command(CLI::App& app);

}  // namespace cganrrt::apps
