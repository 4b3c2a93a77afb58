#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "cganrrt/core/grid.hpp"
#include "cganrrt/core/image.hpp"
#include "cganrrt/gan/gan_config.hpp"

namespace cganrrt::gan {

// The probability head's outputs over an input: the path probability per pixel and, for a model
// with a heading output, each heading bin's (ModelConfig::heading_channels() grids, bin k
// centred on k 360 / core::kHeadingBins degrees; none otherwise).
struct Probabilities {
  core::Grid<float> path;
  std::vector<core::Grid<float>> headings;
};

// A trained generator loaded from gen.pt (see export_generator). Torch stays behind this header.
class Predictor {
 public:
  // Throws core::InputError naming the file when it is missing, truncated, not TorchScript, not a
  // cganrrt generator, or its metadata and tensor shapes disagree. Runs one warm-up prediction.
  static Predictor load(const std::string& path, const std::string& device = "cpu");
  Predictor(Predictor&&) noexcept;
  Predictor& operator=(Predictor&&) noexcept;
  ~Predictor();

  const ModelConfig& config() const;
  // Runs the generator on an input image (map + start and goal discs) of the model's size, or
  // of sides that are multiples of it (one fully convolutional pass). A car model also needs the
  // car (`car`, checked against its range: gan::check_vehicle) and its input carries heading
  // strokes; a point-robot model ignores `car`.
  core::RgbImage predict(const core::RgbImage& input, const VehicleCondition* car = nullptr);
  // The probability head's path probability per pixel of `input` (what predict() thresholds).
  // Throws core::InputError for the rgb head, which has none.
  core::Grid<float> probability(const core::RgbImage& input, const VehicleCondition* car = nullptr);
  // The same and, for a model with a heading output, its heading bins', from one pass.
  Probabilities probabilities(const core::RgbImage& input, const VehicleCondition* car = nullptr);
  void set_inference_modes(bool dropout, bool batch_stats);
  // The probability head's region threshold for the predictions that follow (gen.pt carries the
  // one it was calibrated with). Throws core::InputError for the rgb head and outside (0, 1).
  void set_threshold(double threshold);
  // Seeds the dropout noise, so a prediction can be repeated.
  static void seed(std::uint64_t seed);
  // One prediction on a blank image: the first forward pass on a thread sets up LibTorch's kernels
  // and buffers (~100 ms here, about 7x a later one), so load() and a new prediction thread call
  // this to keep that one-time cost out of the predictions that are timed.
  void warm_up();
  // LibTorch's intra-op threads for predictions made on the calling thread (load() sets all
  // cores; OpenMP keeps the count per thread, so a worker thread sets its own). With 2 or more on
  // the CPU, predictions run a decoder rewritten for threads (gan::inference_module; the same
  // results up to float rounding).
  static void set_threads(int n);

 private:
  struct Impl;
  explicit Predictor(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// Writes a copy of the generator `in` as `out` (atomically; `out` may be `in`) whose metadata has
// model.threshold = `threshold` and `record` as its calibration (cganrrt calibrate). Throws
// core::InputError naming the file for anything Predictor::load refuses, for the rgb head and
// for a threshold outside (0, 1).
void write_calibrated(const std::string& in, const std::string& out, double threshold,
                      const CalibrationRecord& record);

}  // namespace cganrrt::gan
