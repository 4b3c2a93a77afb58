#pragma once

#include <string>

#include "cganrrt/gan/networks.hpp"

namespace cganrrt::gan {

// Writes `generator` as a TorchScript module that torch::jit::load (C++) and torch.jit.load
// (Python) run without cganrrt: parameters and buffers flattened into one module, a generated
// TorchScript forward, the attributes `dropout_active` and `batch_stats` (the inference modes),
// and the metadata file "cganrrt.json" (format, version, model config, colour convention).
// Written atomically.
void export_generator(UNetGenerator& generator, const std::string& path);

// The metadata text export_generator stores.
std::string generator_metadata(const ModelConfig& config);

}  // namespace cganrrt::gan
