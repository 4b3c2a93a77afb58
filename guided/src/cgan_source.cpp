// The generator's region source. The generator itself is LibTorch's, reached through
// gan::torch_backend(), so that this library loads LibTorch only when a model is used.
#include <chrono>
#include <sstream>

#include "cganrrt/core/enum.hpp"
#include "cganrrt/core/error.hpp"
#include "cganrrt/core/heading_bins.hpp"
#include "cganrrt/core/render.hpp"
#include "cganrrt/gan/backend.hpp"
#include "cganrrt/gan/input_channels.hpp"
#include "cganrrt/gan/metrics.hpp"
#include "cganrrt/guided/cgan_source.hpp"
#include "support.hpp"

namespace cganrrt::guided {

namespace {
// A probability head's channels over a view, as one image for tiling and mirrored samples: the
// path probability, then a heading model's bins (gan::Probabilities). Mirrored or transposed, the
// headings turn with the pixels (core::mirrored_bin).
struct Planes {
  Planes() = default;
  Planes(int w, int h) : width(w), height(h) {}
  explicit Planes(gan::Probabilities p) : width(p.path.width()), height(p.path.height()) {
    grids.push_back(std::move(p.path));
    for (auto& h : p.headings) grids.push_back(std::move(h));
  }
  int width = 0;
  int height = 0;
  std::vector<core::Grid<float>> grids;
  int bins() const { return static_cast<int>(grids.size()) - 1; }
};

// `p` with `move` applied to each grid (of `width` x `height` after it), heading bin k going to
// bin `turn(k)`.
template <class Move, class Turn>
Planes moved(const Planes& p, int width, int height, Move move, Turn turn) {
  Planes out(width, height);
  out.grids.resize(p.grids.size());
  out.grids[0] = move(p.grids[0]);
  for (int k = 0; k < p.bins(); ++k) {
    out.grids[static_cast<std::size_t>(1 + turn(k))] =
        move(p.grids[static_cast<std::size_t>(1 + k)]);
  }
  return out;
}
Planes mirrored(const Planes& p, bool x, bool y) {
  return moved(
      p, p.width, p.height, [&](const core::Grid<float>& g) { return core::mirrored(g, x, y); },
      [&](int k) { return core::mirrored_bin(k, p.bins(), x, y, false); });
}
Planes transposed(const Planes& p) {
  return moved(
      p, p.height, p.width, [](const core::Grid<float>& g) { return core::transposed(g); },
      [&](int k) { return core::mirrored_bin(k, p.bins(), false, false, true); });
}

void copy_pixel(core::RgbImage& to, int x, int y, const core::RgbImage& from, int fx, int fy) {
  to.set(x, y, from.at(fx, fy));
}
void copy_pixel(Planes& to, int x, int y, const Planes& from, int fx, int fy) {
  if (to.grids.empty()) to.grids.assign(from.grids.size(), core::Grid<float>(to.width, to.height));
  for (std::size_t c = 0; c < from.grids.size(); ++c) to.grids[c](x, y) = from.grids[c](fx, fy);
}
// gan::check_region_threshold, its error naming the model file.
void check_threshold(const std::string& path, const gan::ModelConfig& config, double threshold) {
  try {
    gan::check_region_threshold(config, threshold);
  } catch (const core::InputError& e) {
    throw core::InputError(path + ": " + e.what());
  }
}
}  // namespace

struct CganSource::Impl {
  std::unique_ptr<gan::Generator> generator;
  CganOptions options;
  planner::Vehicle vehicle;
  // A car model's car in model pixels for the prediction under way (set by view_input).
  std::optional<gan::VehicleCondition> car;
  const gan::VehicleCondition* car_input() const { return car ? &*car : nullptr; }

  bool probability_head() const { return generator->config().head == gan::HeadKind::kProbability; }

  // `pass` (the generator on an image of the model's size, or of whole multiples of it, for a
  // car model's car) over a view: a single pass, or with ViewMode::kTiled one pass per tile of
  // the model's size. Image is the pass's output: core::RgbImage or core::Grid<float>.
  template <class Image, class Pass>
  Image run(const core::RgbImage& input, const gan::VehicleCondition* condition, Pass pass) {
    const int size = generator->config().image_size;
    if (options.view != ViewMode::kTiled || input.width == size) return pass(input, condition);
    Image output(input.width, input.height);
    core::RgbImage tile(size, size);
    for (int ty = 0; ty < input.height; ty += size) {
      for (int tx = 0; tx < input.width; tx += size) {
        for (int y = 0; y < size; ++y) {
          for (int x = 0; x < size; ++x) tile.set(x, y, input.at(tx + x, ty + y));
        }
        const Image out = pass(tile, condition);
        for (int y = 0; y < size; ++y) {
          for (int x = 0; x < size; ++x) copy_pixel(output, tx + x, ty + y, out, x, y);
        }
      }
    }
    return output;
  }

  // run() on `input` under symmetry `symmetry` (0-7), taken back. Bit 0: left-right, bit 1:
  // upside down, bit 2: about the diagonal; the input (and the car's yaws) go through the
  // mirrors, then the transpose, and the output back in the reverse order.
  template <class Image, class Pass>
  Image sample(const core::RgbImage& input, int symmetry, Pass pass) {
    if (symmetry == 0) return run<Image>(input, car_input(), pass);
    const bool x = (symmetry & 1) != 0;
    const bool y = (symmetry & 2) != 0;
    const bool t = (symmetry & 4) != 0;
    core::RgbImage in = core::mirrored(input, x, y);
    if (t) in = core::transposed(in);
    std::optional<gan::VehicleCondition> turned = car;
    if (turned) turned = gan::mirrored(*turned, x, y, t);
    Image out = run<Image>(in, turned ? &*turned : nullptr, pass);
    using core::mirrored;
    using core::transposed;
    if (t) out = transposed(out);
    return mirrored(out, x, y);
  }

  int symmetry(int i) const { return options.mirrored ? i % 8 : 0; }

  // The merged samples over the view: each pixel's weight and a heading model's bins, and the
  // generator's image with the region green.
  Merged merged(const core::RgbImage& input) {
    return probability_head() ? mean_region(input) : union_region(input);
  }

  // The probability head's: where the mean of the samples' path probabilities reaches the
  // threshold (weight 1), drawn on the input.
  Merged mean_region(const core::RgbImage& input) {
    return cut(mean_probabilities(input), input, generator->config().threshold);
  }

  // The mean of the samples' probabilities, each sample's taken back from its symmetry.
  Planes mean_probabilities(const core::RgbImage& input) {
    const int k = options.samples;
    const auto pass = [this](const core::RgbImage& in, const gan::VehicleCondition* c) {
      return Planes(generator->probabilities(in, c));
    };
    Planes mean = sample<Planes>(input, 0, pass);
    for (int i = 1; i < k; ++i) {
      const Planes p = sample<Planes>(input, symmetry(i), pass);
      for (std::size_t g = 0; g < p.grids.size(); ++g) {
        for (std::size_t c = 0; c < p.grids[g].size(); ++c) {
          mean.grids[g].cells()[c] += p.grids[g].cells()[c];
        }
      }
    }
    if (k > 1) {
      for (auto& g : mean.grids) {
        for (float& v : g.cells()) v /= static_cast<float>(k);
      }
    }
    return mean;
  }

  // The region p >= threshold of a probability over the view (gan::probability_region), its
  // heading bins' probabilities, and `input` with it green.
  static Merged cut(const Planes& p, const core::RgbImage& input, double threshold) {
    Merged m;
    m.weight = gan::probability_region(p.grids[0], threshold);
    m.headings.assign(p.grids.begin() + 1, p.grids.end());
    m.image = input;
    core::overlay_mask(m.image, m.weight, core::colors::kPath);
    return m;
  }

  // The rgb head's: the share of samples that drew each pixel green (the union of their regions,
  // drawn on the first output).
  Merged union_region(const core::RgbImage& input) {
    const int k = options.samples;
    const auto pass = [this](const core::RgbImage& in, const gan::VehicleCondition* c) {
      return generator->predict(in, c);
    };
    core::RgbImage output = run<core::RgbImage>(input, car_input(), pass);
    core::Grid<float> share(input.width, input.height, 0.0f);
    const auto add = [&](const core::RgbImage& out, bool paint) {
      for (int y = 0; y < out.height; ++y) {
        for (int x = 0; x < out.width; ++x) {
          if (!gan::is_green(out.at(x, y))) continue;
          share(x, y) += 1.0f;
          if (paint && !gan::is_green(output.at(x, y))) output.set(x, y, core::colors::kPath);
        }
      }
    };
    add(output, false);
    for (int i = 1; i < k; ++i) add(sample<core::RgbImage>(input, symmetry(i), pass), true);
    if (k > 1) {
      for (float& v : share.cells()) v /= static_cast<float>(k);
    }
    return {std::move(share), {}, std::move(output)};
  }
};

CganSource::CganSource(const CganOptions& options, const planner::Vehicle& vehicle)
    : path_(options.model.empty() ? default_model_path(vehicle) : options.model) {
  CGANRRT_CHECK(options.samples >= 1, "samples must be at least 1, got " << options.samples);
  impl_ = std::make_unique<Impl>(
      Impl{gan::torch_backend().load(path_, options.device), options, vehicle, std::nullopt});
  set_vehicle(vehicle);
  impl_->generator->set_inference_modes(options.dropout, options.batch_stats);
  if (options.threshold) {
    check_threshold(path_, impl_->generator->config(), *options.threshold);
    impl_->generator->set_threshold(*options.threshold);
  }
  if (options.view == ViewMode::kTiled && impl_->generator->config().input_start_goal) {
    throw core::InputError(path_ +
                           ": this model takes start and goal channels, which a tile without "
                           "the discs cannot give it; use the reduced or native view");
  }
}
CganSource::~CganSource() = default;

void CganSource::set_vehicle(const planner::Vehicle& vehicle) {
  const gan::VehicleInputs& serves = impl_->generator->config().vehicle;
  if (serves.car() && !vehicle.is_car()) {
    std::ostringstream out;
    out << path_ << ": a car model (turning radius " << serves.turning_radius_min << "-"
        << serves.turning_radius_max
        << " model px) guides only cars; plan with --vehicle dubins or reeds-shepp, or use a "
           "point-robot model";
    throw core::InputError(out.str());
  }
  impl_->vehicle = vehicle;
}

void write_calibrated(const std::string& in, const std::string& out, double threshold,
                      const gan::CalibrationRecord& record) {
  gan::torch_backend().write_calibrated(in, out, threshold, record);
}

int CganSource::image_size() const { return impl_->generator->config().image_size; }
double CganSource::disc_radius() const { return impl_->generator->config().disc_radius; }
void CganSource::seed(std::uint64_t seed) { gan::torch_backend().seed(seed); }
void CganSource::prepare_thread() {
  // One LibTorch thread, so that the planner keeps the other core; the first forward pass on a
  // thread sets up LibTorch's buffers (~100 ms), so it happens here rather than in a timed run.
  gan::torch_backend().set_threads(1);
  impl_->generator->warm_up();
}

core::RgbImage CganSource::view_input(const core::OccupancyGrid& map,
                                      const planner::Problem& problem, ModelView& view) const {
  view = fit_view(map.width(), map.height(), image_size(), impl_->options.view);
  if (impl_->options.view == ViewMode::kNative && view.size > kMaxNativeViewPx) {
    throw core::InputError("--model-view native: one pass over a " + std::to_string(view.size) +
                           " px square needs gigabytes of activations; it is allowed up to " +
                           std::to_string(kMaxNativeViewPx) + " px (use reduced or tiled)");
  }
  core::RgbImage input =
      core::render_map(view.identity() ? map : reduce_map(map, view, impl_->options.reduction));
  const gan::VehicleInputs& serves = impl_->generator->config().vehicle;
  if (!serves.car()) {
    core::draw_problem(input, view.to_view(problem.start.point()),
                       view.to_view(problem.goal.point()), disc_radius());
    return input;
  }
  const planner::Vehicle& v = impl_->vehicle;
  impl_->car =
      gan::VehicleCondition{std::string(core::enum_name(v.kind)), v.turning_radius / view.scale,
                            v.robot_radius / view.scale, problem.start.yaw, problem.goal.yaw};
  gan::check_vehicle(serves, *impl_->car, path_);
  core::draw_problem(input, view.to_view(problem.start.point()), problem.start.yaw,
                     view.to_view(problem.goal.point()), problem.goal.yaw, disc_radius(),
                     serves.heading_length);
  return input;
}

Region CganSource::to_region(Merged merged, const ModelView& view,
                             const core::OccupancyGrid& map) const {
  Region r;
  r.weight = weight_to_map(merged.weight, view, map);
  r.output = std::move(merged.image);
  if (!merged.headings.empty()) {
    // The model's headings inside its region; uniform elsewhere (no histogram).
    r.heading_bins = static_cast<int>(merged.headings.size());
    r.heading_weight.assign(r.weight.size() * merged.headings.size(), 0.0f);
    for (std::size_t k = 0; k < merged.headings.size(); ++k) {
      const core::Grid<float> h = weight_to_map(merged.headings[k], view, map);
      for (std::size_t c = 0; c < h.size(); ++c) {
        if (r.weight.cells()[c] > 0) {
          r.heading_weight[c * merged.headings.size() + k] = h.cells()[c];
        }
      }
    }
  }
  r.view = view;
  r.disc_radius = disc_radius() * view.scale;
  return r;
}

Region CganSource::region(const core::OccupancyGrid& map, const planner::Problem& problem) {
  const auto t0 = std::chrono::steady_clock::now();
  ModelView view;
  const core::RgbImage input = view_input(map, problem, view);
  Region r = to_region(impl_->merged(input), view, map);
  r.guidance_s = detail::seconds_since(t0);
  return r;
}

std::vector<Region> CganSource::regions_at(const core::OccupancyGrid& map,
                                           const planner::Problem& problem,
                                           const std::vector<double>& thresholds) {
  for (const double t : thresholds) check_threshold(path_, impl_->generator->config(), t);
  const auto t0 = std::chrono::steady_clock::now();
  ModelView view;
  const core::RgbImage input = view_input(map, problem, view);
  const Planes p = impl_->mean_probabilities(input);
  const double shared_s = detail::seconds_since(t0);
  std::vector<Region> regions;
  for (const double t : thresholds) {
    const auto t1 = std::chrono::steady_clock::now();
    regions.push_back(to_region(Impl::cut(p, input, t), view, map));
    regions.back().guidance_s = shared_s + detail::seconds_since(t1);
  }
  return regions;
}

}  // namespace cganrrt::guided
