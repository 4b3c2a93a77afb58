#pragma once

#include <CLI/CLI.hpp>

namespace cganrrt::apps {

// `cganrrt train`: train the conditional GAN from a YAML config and export gen.pt.
void setup_train_command(CLI::App& app);

}  // namespace cganrrt::apps
