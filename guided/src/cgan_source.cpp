// The LibTorch half of the guided library: built only with CGANRRT_WITH_TORCH (otherwise
// cgan_source_unavailable.cpp stands in).
#include <chrono>

#include "cganrrt/core/error.hpp"
#include "cganrrt/core/render.hpp"
#include "cganrrt/gan/metrics.hpp"
#include "cganrrt/gan/predictor.hpp"
#include "cganrrt/guided/cgan_source.hpp"
#include "support.hpp"

namespace cganrrt::guided {

struct CganSource::Impl {
  gan::Predictor predictor;
  CganOptions options;

  // One generator output for a view: a single pass, or with ViewMode::kTiled one pass per tile
  // of the model's size.
  core::RgbImage run(const core::RgbImage& input) {
    const int size = predictor.config().image_size;
    if (options.view != ViewMode::kTiled || input.width == size) return predictor.predict(input);
    core::RgbImage output(input.width, input.height);
    core::RgbImage tile(size, size);
    for (int ty = 0; ty < input.height; ty += size) {
      for (int tx = 0; tx < input.width; tx += size) {
        for (int y = 0; y < size; ++y) {
          for (int x = 0; x < size; ++x) tile.set(x, y, input.at(tx + x, ty + y));
        }
        const core::RgbImage out = predictor.predict(tile);
        for (int y = 0; y < size; ++y) {
          for (int x = 0; x < size; ++x) output.set(tx + x, ty + y, out.at(x, y));
        }
      }
    }
    return output;
  }

  // The generator's output for `input` under symmetry `symmetry` (0-7), taken back. Bit 0:
  // left-right, bit 1: upside down, bit 2: about the diagonal; the input goes through the
  // mirrors, then the transpose, and the output back in the reverse order.
  core::RgbImage predict(const core::RgbImage& input, int symmetry) {
    if (symmetry == 0) return run(input);
    const bool x = (symmetry & 1) != 0;
    const bool y = (symmetry & 2) != 0;
    const bool t = (symmetry & 4) != 0;
    core::RgbImage in = core::mirrored(input, x, y);
    if (t) in = core::transposed(in);
    core::RgbImage out = run(in);
    if (t) out = core::transposed(out);
    return core::mirrored(out, x, y);
  }

  // The merged samples over the view: the share of samples that drew each pixel green, and the
  // union of their green regions drawn on the first output.
  std::pair<core::Grid<float>, core::RgbImage> merged(const core::RgbImage& input) {
    const int k = options.samples;
    core::RgbImage output = run(input);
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
    for (int i = 1; i < k; ++i) add(predict(input, options.mirrored ? i % 8 : 0), true);
    if (k > 1) {
      for (float& v : share.cells()) v /= static_cast<float>(k);
    }
    return {std::move(share), std::move(output)};
  }
};

CganSource::CganSource(const CganOptions& options)
    : path_(options.model.empty() ? default_model_path() : options.model) {
  CGANRRT_CHECK(options.samples >= 1, "samples must be at least 1, got " << options.samples);
  impl_ = std::make_unique<Impl>(Impl{gan::Predictor::load(path_, options.device), options});
  impl_->predictor.set_inference_modes(options.dropout, options.batch_stats);
  if (options.threshold) {
    try {
      impl_->predictor.set_threshold(*options.threshold);
    } catch (const core::InputError& e) {
      throw core::InputError(path_ + ": " + e.what());
    }
  }
  if (options.view == ViewMode::kTiled && impl_->predictor.config().input_start_goal) {
    throw core::InputError(path_ +
                           ": this model takes start and goal channels, which a tile without "
                           "the discs cannot give it; use the reduced or native view");
  }
}
CganSource::~CganSource() = default;

int CganSource::image_size() const { return impl_->predictor.config().image_size; }
double CganSource::disc_radius() const { return impl_->predictor.config().disc_radius; }
void CganSource::seed(std::uint64_t seed) { gan::Predictor::seed(seed); }
void CganSource::prepare_thread() {
  // One LibTorch thread, so that the planner keeps the other core; the first forward pass on a
  // thread sets up LibTorch's buffers (~100 ms), so it happens here rather than in a timed run.
  gan::Predictor::set_threads(1);
  impl_->predictor.warm_up();
}

Region CganSource::region(const core::OccupancyGrid& map, const planner::Problem& problem) {
  const auto t0 = std::chrono::steady_clock::now();
  const ModelView view = fit_view(map.width(), map.height(), image_size(), impl_->options.view);
  if (impl_->options.view == ViewMode::kNative && view.size > kMaxNativeViewPx) {
    throw core::InputError("--model-view native: one pass over a " + std::to_string(view.size) +
                           " px square needs gigabytes of activations; it is allowed up to " +
                           std::to_string(kMaxNativeViewPx) + " px (use reduced or tiled)");
  }
  core::RgbImage input =
      core::render_map(view.identity() ? map : reduce_map(map, view, impl_->options.reduction));
  core::draw_problem(input, view.to_view(problem.start), view.to_view(problem.goal), disc_radius());
  auto [share, output] = impl_->merged(input);
  Region r;
  r.weight = weight_to_map(share, view, map);
  r.output = std::move(output);
  r.view = view;
  r.disc_radius = disc_radius() * view.scale;
  r.guidance_s = detail::seconds_since(t0);
  return r;
}

}  // namespace cganrrt::guided
