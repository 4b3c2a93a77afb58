#pragma once

#include <torch/script.h>

#include <string>
#include <vector>

#include "cganrrt/gan/networks.hpp"

namespace cganrrt::gan {

// Writes `generator` as a TorchScript module that torch::jit::load (C++) and torch.jit.load
// (Python) run without cganrrt: parameters and buffers flattened into one module, a generated
// TorchScript forward, the attributes `dropout_active` and `batch_stats` (the inference modes),
// and the metadata file "cganrrt.json" (format, version, model config, colour convention, how it
// was trained, the weights' checksum). Written atomically.
void export_generator(UNetGenerator& generator, const std::string& path,
                      const TrainingRecord& training = {});

// CRC-32 (zlib's) of a module's parameters then buffers, in their order, as float32 bytes, as
// 8 hex digits. gen.pt stores it at export and Predictor::load checks it, so a file whose weights
// were damaged (bytes overwritten inside the zip, which LibTorch does not check) is refused.
std::string weights_checksum(const torch::jit::Module& module);

// The module Predictor runs on the CPU: the exported one's parameters (shared, not copied) and
// attributes, with the decoder's transposed convolutions (kernel 4, stride 2, padding 1) of the
// blocks named in `phase_blocks` rewritten as one 3x3 convolution with four times the output
// channels (one per output pixel phase) and a pixel shuffle. The results are the same up to float
// rounding; LibTorch runs these transposed convolutions with a slow single-threaded kernel on the
// CPU, the rewrite with its multi-threaded convolution.
torch::jit::Module inference_module(const torch::jit::Module& exported, const ModelConfig& config,
                                    const std::vector<bool>& phase_blocks);

// The blocks Predictor rewrites when it predicts with 2 or more threads: those with an input of at
// least 16 px (measured by cganrrt-bench-inference: smaller ones are faster as they are).
std::vector<bool> multi_threaded_blocks(const ModelConfig& config);

// The weights of that 3x3 convolution for a transposed convolution's [in, out, 4, 4] weights:
// [4 out, in, 3, 3], output channel 4 c + 2 a + b being pixel (2 y + a, 2 x + b) of channel c.
torch::Tensor phase_weights(const torch::Tensor& transposed);

}  // namespace cganrrt::gan
