// The torch-free half of the model description: checks of ModelConfig and of gen.pt metadata,
// so that tools and fuzzers can use them without LibTorch.
#include <nlohmann/json.hpp>

#include <type_traits>

#include "cganrrt/core/config.hpp"
#include "cganrrt/core/enum.hpp"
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
  for (const std::string& m : vehicle.motions) {
    if (m != "dubins" && m != "reeds-shepp") {
      fail("vehicle.motions", "unknown car motion '" + m + "'; expected dubins or reeds-shepp");
    }
  }
  if (vehicle.turning_radius_min > vehicle.turning_radius_max) {
    fail("vehicle.turning_radius_min", "must be at most turning_radius_max");
  }
  if (heading_output && (head != HeadKind::kProbability || !vehicle.car())) {
    fail("heading_output",
         "a heading output needs head: probability and a car "
         "(model.vehicle.motions)");
  }
}

namespace {

template <class T, class W, class = void>
struct HasSerialize : std::false_type {};
template <class T, class W>
struct HasSerialize<T, W, std::void_t<decltype(std::declval<T&>().serialize(std::declval<W&>()))>>
    : std::true_type {};

// Writes a config struct into JSON through its serialize(): numbers, booleans and strings as
// themselves, enums by name, nested structs as objects, in the order the fields are listed.
class JsonWriter {
 public:
  explicit JsonWriter(nlohmann::ordered_json& out) : out_(out) {}
  template <class T, class... Limits>
  void visit(const char* key, T& value, Limits...) {
    if constexpr (std::is_enum_v<T>) {
      out_[key] = std::string(core::enum_name(value));
    } else if constexpr (HasSerialize<T, JsonWriter>::value) {
      JsonWriter nested(out_[key] = nlohmann::ordered_json::object());
      value.serialize(nested);
    } else {
      out_[key] = value;
    }
  }

 private:
  nlohmann::ordered_json& out_;
};

struct Meta {
  std::string format;
  int version = 0;
  ModelConfig model;
  std::string dropout_rule;
  std::string colors;
  TrainingRecord training;
  CalibrationRecord calibration;
  std::string weights_crc32;  // gan::weights_checksum at export; empty in older files
  template <class A>
  void serialize(A& a) {
    a.visit("format", format);
    a.visit("version", version);
    a.visit("model", model);
    a.visit("dropout_rule", dropout_rule);
    a.visit("colors", colors);
    a.visit("training", training);
    a.visit("calibration", calibration);
    a.visit("weights_crc32", weights_crc32);
  }
};

std::string to_json(Meta& meta) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  JsonWriter writer(out);
  meta.serialize(writer);
  return out.dump(2);
}

// The metadata read and checked; `source` names the file in errors.
Meta parse_meta(const std::string& json, const std::string& source) {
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
  return meta;
}
}  // namespace

std::string generator_metadata(const ModelConfig& config, const TrainingRecord& training,
                               const std::string& weights_crc32) {
  Meta meta{"cganrrt-generator",
            1,
            config,
            "dropout in the three decoder blocks after the innermost one",
            "RGB, N x 3 x H x W in [-1, 1]; input: free white, obstacles black, start red disc, "
            "goal blue disc, then the channels model.input_* switch on (start and goal distances, "
            "clearance, x and y, route fields; see gan::extra_input_channels); output: with "
            "model.head rgb, the "
            "input's RGB with the predicted path region green; with probability, N x 1 x H x W, "
            "the path probability, the region where it is at least model.threshold, then with "
            "model.heading_output the probability of each heading bin (bin k centred on "
            "k 360 / bins degrees from +x toward +y)",
            training,
            {},
            weights_crc32};
  if (config.head == HeadKind::kRgb) {
    meta.calibration.rule = "none: the rgb head's region is its green pixels";
  }
  return to_json(meta);
}

ModelConfig parse_generator_metadata(const std::string& json, const std::string& source) {
  return parse_meta(json, source).model;
}

std::string metadata_weights_crc32(const std::string& json, const std::string& source) {
  return parse_meta(json, source).weights_crc32;
}

std::string stamped_metadata(const std::string& json, const std::string& source,
                             const std::string& weights_crc32) {
  Meta meta = parse_meta(json, source);
  meta.weights_crc32 = weights_crc32;
  return to_json(meta);
}

void check_region_threshold(const ModelConfig& config, double threshold) {
  if (config.head != HeadKind::kProbability) {
    throw core::InputError(
        "a region threshold needs a model with the probability head; this "
        "one has the rgb head (its region is its green pixels)");
  }
  if (!(threshold > 0 && threshold < 1)) {
    throw core::InputError("a region threshold must lie in (0, 1), got " +
                           std::to_string(threshold));
  }
}

std::string calibrated_metadata(const std::string& json, const std::string& source,
                                double threshold, const CalibrationRecord& record) {
  Meta meta = parse_meta(json, source);
  try {
    check_region_threshold(meta.model, threshold);
  } catch (const core::InputError& e) {
    throw core::InputError(source + ": " + e.what());
  }
  meta.model.threshold = threshold;
  meta.calibration = record;
  return to_json(meta);
}

}  // namespace cganrrt::gan
