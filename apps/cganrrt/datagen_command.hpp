#pragma once

#include <CLI/CLI.hpp>

namespace cganrrt::apps {

// `cganrrt datagen`: build the training and test dataset (resumable, sharded, multi-threaded).
void setup_datagen_command(CLI::App& app);

}  // namespace cganrrt::apps
