// The torch-free half of the model description: checks of ModelConfig and of gen.pt metadata,
// so that tools and fuzzers can use them without LibTorch.
#include "cganrrt/core/config.hpp"
#include "cganrrt/core/error.hpp"
#include "cganrrt/gan/gan_config.hpp"

namespace cganrrt::gan {

void ModelConfig::validate(const std::string& source) const {
  const auto fail = [&](const std::string& key, const std::string& message) {
    throw core::ConfigError(source + ": model." + key + ": " + message);
  };
  if (image_size % (1 << levels) != 0) {
    fail("image_size", "must be divisible by 2^levels = " + std::to_string(1 << levels) +
                           " (the U-Net halves it levels times), got " +
                           std::to_string(image_size));
  }
  if (levels < 5) fail("levels", "must be at least 5 (three dropout blocks plus ends)");
  if ((image_size >> d_layers) < 4) fail("d_layers", "leaves the discriminator under 4 px");
}

namespace {
struct Meta {
  std::string format;
  int version = 0;
  ModelConfig model;
  std::string dropout_rule;
  std::string colors;
  TrainingRecord training;
  template <class A>
  void serialize(A& a) {
    a.visit("format", format);
    a.visit("version", version);
    a.visit("model", model);
    a.visit("dropout_rule", dropout_rule);
    a.visit("colors", colors);
    a.visit("training", training);
  }
};
}  // namespace

ModelConfig parse_generator_metadata(const std::string& json, const std::string& source) {
  // JSON is YAML, so the strict config reader checks every key and value.
  Meta meta;
  try {
    meta = core::ConfigReader::read_string<Meta>(json, source + " metadata");
  } catch (const core::ConfigError& e) {
    throw core::InputError(std::string(e.what()) + " (is it a cganrrt generator?)");
  }
  if (meta.format != "cganrrt-generator") {
    throw core::InputError(source + ": metadata format '" + meta.format +
                           "' is not a cganrrt generator");
  }
  if (meta.version != 1) {
    throw core::InputError(source + ": generator format version " + std::to_string(meta.version) +
                           " is not supported (expected 1); re-export it with this cganrrt");
  }
  try {
    meta.model.validate(source + " metadata");
  } catch (const core::ConfigError& e) {
    throw core::InputError(e.what());
  }
  return meta.model;
}

}  // namespace cganrrt::gan
