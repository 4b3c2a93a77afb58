#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cganrrt/gan/gan_config.hpp"
#include "cganrrt/guided/model_view.hpp"
#include "cganrrt/guided/region.hpp"
#include "cganrrt/planner/tree_planner.hpp"

namespace cganrrt::guided {

// The largest square a native pass runs on (ViewMode::kNative): its activations grow with the
// area (cganrrt plan on a 2048 px map with the bundled model peaks at 1.0 GB, against 0.32 GB
// with the reduced view; so about 11 GB at 8192 px).
inline constexpr int kMaxNativeViewPx = 2048;

struct CganOptions {
  std::string model;  // gen.pt; empty: default_model_path(), the car model's for a car
  std::string device = "cpu";
  bool dropout = true;      // the paper keeps dropout and batch statistics on when predicting
  bool batch_stats = true;  // off for both: a deterministic prediction
  // Generator samples merged per prediction; 1 is the paper's single prediction. The rgb head's
  // region is their union (a pixel's weight is the share of samples that drew it green); the
  // probability head's is where the samples' mean path probability reaches the threshold (weight
  // 1), so its area stays about that of one sample while their errors average out.
  int samples = 1;
  // With samples > 1: sample i runs on the input under the (i mod 8)-th symmetry of the square
  // (none, left-right, upside down, both, then the same four followed by a transpose) and its
  // output is taken back before merging, so the samples err in different places.
  bool mirrored = false;
  // The probability head's region threshold; unset: the one in gen.pt's metadata (chosen on
  // validation maps, see cganrrt calibrate). The rgb head has none (core::InputError).
  std::optional<double> threshold;
  Reduction reduction = Reduction::kAny;  // how a map larger than the model is reduced
  ViewMode view = ViewMode::kReduced;     // or a native or tiled pass on large maps
};

// A generator's predicted region (the paper's green pixels), for maps of any size: the map is
// fitted to the model's input (fit_view for CganOptions::view, reduce_map), the start and goal
// discs are drawn at the model's scale with the radius the model was trained with, and the green
// pixels come back to map pixels on real free space (weight_to_map). The source owns the loaded
// model. A car model (gen.pt's model.vehicle) also gets the car: heading strokes on the discs
// and its motion and turning radius in model pixels, which must be within the model's range.
// A point-robot model may guide a car too: its region then ignores heading.
class CganSource : public RegionSource {
 public:
  // Throws core::InputError naming the file for a missing or foreign model, a car model without
  // a car, and when this cganrrt was built without LibTorch.
  explicit CganSource(const CganOptions& options, const planner::Vehicle& vehicle = {});
  ~CganSource() override;
  CganSource(const CganSource&) = delete;
  CganSource& operator=(const CganSource&) = delete;

  Region region(const core::OccupancyGrid& map, const planner::Problem& problem) override;
  // A probability-head model's regions at each of `thresholds` from one prediction: region()
  // with each threshold set, and the same dropout noise (cganrrt calibrate's sweep). Each one's
  // guidance_s is the prediction's plus its own cut. Throws core::InputError for the rgb head
  // and for a threshold outside (0, 1).
  std::vector<Region> regions_at(const core::OccupancyGrid& map, const planner::Problem& problem,
                                 const std::vector<double>& thresholds);
  void seed(std::uint64_t seed) override;
  // A car model's car (a point-robot model takes any robot); checked as the constructor does.
  void set_vehicle(const planner::Vehicle& vehicle) override;
  void prepare_thread() override;
  std::string describe() const override { return path_; }

  const std::string& path() const { return path_; }
  int image_size() const;
  double disc_radius() const;  // in model pixels, from the model's metadata

 private:
  struct Impl;
  // The samples merged over the view: each pixel's weight, a heading model's bins'
  // probabilities (none for another), and the generator's image with the region green.
  struct Merged {
    core::Grid<float> weight;
    std::vector<core::Grid<float>> headings;
    core::RgbImage image;
  };
  // The model's input for a problem on `map`, and the view it is on.
  core::RgbImage view_input(const core::OccupancyGrid& map, const planner::Problem& problem,
                            ModelView& view) const;
  // Merged samples over the view as a region on `map`; a heading model's bins become its heading
  // histogram inside the region.
  Region to_region(Merged merged, const ModelView& view, const core::OccupancyGrid& map) const;
  std::string path_;
  std::unique_ptr<Impl> impl_;
};

// The model used when none is named: $CGANRRT_MODEL, else the bundled default model, found at
// share/cganrrt/models/default/gen.pt under the prefix of the binary that holds this library (the
// build tree or an installed tree; never a source path). For a car ($CGANRRT_CAR_MODEL, else
// share/cganrrt/models/car/gen.pt) the bundled car model. Throws core::InputError when neither
// is there.
std::string default_model_path(const planner::Vehicle& vehicle = {});

// Writes a copy of the probability-head model `in` as `out` (atomically; it may be `in`) with
// `threshold` and `record` in its metadata (gan::write_calibrated). Throws core::InputError for
// what a planner would refuse to load, the rgb head, and a threshold outside (0, 1).
void write_calibrated(const std::string& in, const std::string& out, double threshold,
                      const gan::CalibrationRecord& record);

}  // namespace cganrrt::guided
