// The cganrrt_gan_backend plugin: gan::Backend over LibTorch (backend.hpp).
#include "cganrrt/gan/backend.hpp"
#include "cganrrt/gan/predictor.hpp"

namespace cganrrt::gan {

namespace {

class TorchGenerator final : public Generator {
 public:
  explicit TorchGenerator(Predictor predictor) : predictor_(std::move(predictor)) {}
  const ModelConfig& config() const override { return predictor_.config(); }
  core::RgbImage predict(const core::RgbImage& input, const VehicleCondition* car) override {
    return predictor_.predict(input, car);
  }
  core::Grid<float> probability(const core::RgbImage& input, const VehicleCondition* car) override {
    return predictor_.probability(input, car);
  }
  Probabilities probabilities(const core::RgbImage& input, const VehicleCondition* car) override {
    return predictor_.probabilities(input, car);
  }
  void set_inference_modes(bool dropout, bool batch_stats) override {
    predictor_.set_inference_modes(dropout, batch_stats);
  }
  void set_threshold(double threshold) override { predictor_.set_threshold(threshold); }
  void warm_up() override { predictor_.warm_up(); }

 private:
  Predictor predictor_;
};

class TorchBackend final : public Backend {
 public:
  std::unique_ptr<Generator> load(const std::string& path,
                                  const std::string& device) const override {
    return std::make_unique<TorchGenerator>(Predictor::load(path, device));
  }
  void seed(std::uint64_t seed) const override { Predictor::seed(seed); }
  void set_threads(int n) const override { Predictor::set_threads(n); }
  void write_calibrated(const std::string& in, const std::string& out, double threshold,
                        const CalibrationRecord& record) const override {
    gan::write_calibrated(in, out, threshold, record);
  }
  TrainReport train(const GanConfig& config, const TrainOptions& options) const override {
    return gan::train(config, options);
  }
  SpeedReport measure_speed(const ModelConfig& model, const TrainConfig& train,
                            int steps) const override {
    return gan::measure_speed(model, train, steps);
  }
};

}  // namespace

}  // namespace cganrrt::gan

extern "C" __attribute__((visibility("default"))) const cganrrt::gan::Backend*
cganrrt_gan_backend_v1() {
  static const cganrrt::gan::TorchBackend backend;
  return &backend;
}
