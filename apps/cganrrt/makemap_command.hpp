#pragma once

#include <CLI/CLI.hpp>

namespace cganrrt::apps {

// `cganrrt makemap`: write one map of a family as a PNG (obstacles black).
void setup_makemap_command(CLI::App& app);

}  // namespace cganrrt::apps
