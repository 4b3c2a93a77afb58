#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cganrrt/gan/gan_config.hpp"

namespace cganrrt::gan {

// One image of a dataset split (input | target side by side), with its map's car for a car model
// and its heading target (datagen::headings_file) for a model with a heading output.
struct TrainingImage {
  std::string file;
  std::optional<VehicleCondition> car;
  std::string headings;  // empty unless the model has a heading output
};

// The PNG images of `dataset`/`split` in name order. For a car model each carries its car from
// the dataset's manifest.jsonl, and with model.heading_output its heading target. Throws
// core::InputError naming the file when the manifest is missing, an image has no car or no
// heading target there, or its car is outside the model's range.
std::vector<TrainingImage> training_images(const std::filesystem::path& dataset,
                                           const std::string& split, const ModelConfig& model);

}  // namespace cganrrt::gan
