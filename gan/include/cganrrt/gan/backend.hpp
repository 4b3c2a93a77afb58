#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "cganrrt/core/grid.hpp"
#include "cganrrt/core/image.hpp"
#include "cganrrt/gan/gan_config.hpp"
#include "cganrrt/gan/predictor.hpp"
#include "cganrrt/gan/trainer.hpp"

namespace cganrrt::gan {

// A generator loaded from gen.pt: gan::Predictor (predictor.hpp) behind an interface that holds
// no LibTorch, so that the code using one need not link LibTorch. See Predictor for each call.
class Generator {
 public:
  virtual ~Generator() = default;
  virtual const ModelConfig& config() const = 0;
  virtual core::RgbImage predict(const core::RgbImage& input, const VehicleCondition* car) = 0;
  virtual core::Grid<float> probability(const core::RgbImage& input,
                                        const VehicleCondition* car) = 0;
  virtual Probabilities probabilities(const core::RgbImage& input, const VehicleCondition* car) = 0;
  virtual void set_inference_modes(bool dropout, bool batch_stats) = 0;
  virtual void set_threshold(double threshold) = 0;
  virtual void warm_up() = 0;
};

// What cganrrt does with LibTorch: loading generators, training, and rewriting a model's
// metadata. It lives in the cganrrt_gan_backend plugin, which links LibTorch and is opened on
// first use (torch_backend()), so that a program which never uses a model (a planner without
// one, the OMPL adaptor, the Python module until a model is used) starts without loading
// LibTorch, which takes about 0.5 s. Each call is the function of the same name in predictor.hpp
// or trainer.hpp.
class Backend {
 public:
  virtual ~Backend() = default;
  virtual std::unique_ptr<Generator> load(const std::string& path,
                                          const std::string& device) const = 0;
  virtual void seed(std::uint64_t seed) const = 0;
  virtual void set_threads(int n) const = 0;
  virtual void write_calibrated(const std::string& in, const std::string& out, double threshold,
                                const CalibrationRecord& record) const = 0;
  virtual TrainReport train(const GanConfig& config, const TrainOptions& options) const = 0;
  virtual SpeedReport measure_speed(const ModelConfig& model, const TrainConfig& train,
                                    int steps) const = 0;
};

// The LibTorch backend, opened on the first call. Throws core::InputError when this cganrrt was
// built without LibTorch, or when the plugin cannot be loaded (with the loader's reason).
const Backend& torch_backend();

}  // namespace cganrrt::gan
