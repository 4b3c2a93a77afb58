// The generator as a region source on maps of any size, with the bundled model.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "cganrrt/core/enum.hpp"
#include "cganrrt/core/heading_bins.hpp"
#include "cganrrt/core/render.hpp"
#include "cganrrt/gan/input_channels.hpp"
#include "cganrrt/gan/metrics.hpp"
#include "cganrrt/gan/networks.hpp"
#include "cganrrt/gan/predictor.hpp"
#include "cganrrt/gan/torchscript.hpp"
#include "cganrrt/guided/cgan_source.hpp"
#include "cganrrt/guided/guided_planner.hpp"
#include "cganrrt/guided/plan_request.hpp"
#include "support/guided_run_check.hpp"
#include "support/scratch_dir.hpp"

namespace cganrrt::guided {
namespace {

// A wall across the map with one door, in proportion to the map: thin walls and a narrow door
// on large maps, as a finer scan of the same layout.
core::OccupancyGrid wall_with_door(int w, int h) {
  core::OccupancyGrid map(w, h);
  const int x0 = w / 2;
  const int thick = std::max(1, w / 64);
  for (int y = 0; y < h; ++y) {
    if (y >= h * 7 / 10 && y < h * 8 / 10) continue;
    for (int x = x0; x < x0 + thick; ++x) map.set_occupied(x, y, true);
  }
  map.update_clearance();
  return map;
}

class CganSourceSizes : public ::testing::TestWithParam<std::pair<int, int>> {};

TEST_P(CganSourceSizes, GuidesPlanningInTheMapsOwnPixels) {
  const auto [w, h] = GetParam();
  const core::OccupancyGrid map = wall_with_door(w, h);
  const planner::Problem problem{{w * 0.15 + 0.5, h * 0.3 + 0.5}, {w * 0.85 + 0.5, h * 0.3 + 0.5}};
  CganOptions options;
  options.model = CGANRRT_TEST_MODEL;
  CganSource cgan(options);
  cgan.seed(1);

  const Region raw = cgan.region(map, problem);
  ASSERT_EQ(raw.weight.width(), w);
  ASSERT_EQ(raw.weight.height(), h);
  ASSERT_TRUE(raw.view);
  EXPECT_EQ(raw.view->size, cgan.image_size());
  EXPECT_DOUBLE_EQ(raw.view->scale, std::max(w, h) / static_cast<double>(cgan.image_size()));
  EXPECT_DOUBLE_EQ(raw.disc_radius, cgan.disc_radius() * raw.view->scale);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (map.occupied(x, y)) {
        ASSERT_EQ(raw.weight(x, y), 0.0f) << x << "," << y;
      }
    }
  }

  GuidedConfig config;
  config.planner.connection = planner::Connection::kRrt;
  config.shaping.grow_px = 2;
  config.shaping.connect = true;
  GuidedPlanner guided(config, &cgan);
  core::Rng rng(1);
  const GuidedRun run = guided.plan(
      map, problem, planner::first_solution() | planner::iterations(2000000), 120.0, rng);
  ASSERT_TRUE(run.region);
  EXPECT_FALSE(run.region_empty);
  EXPECT_EQ(run.guided_from_iteration, 1u);
  ASSERT_EQ(run.result.status, planner::PlanStatus::kSolved);
  EXPECT_TRUE(map.path_free(run.result.points()));
  EXPECT_EQ(run.result.path.front().point(), problem.start.point());
  EXPECT_EQ(run.result.path.back().point(), problem.goal.point());
}

INSTANTIATE_TEST_SUITE_P(Sizes, CganSourceSizes,
                         ::testing::Values(std::pair{65, 81}, std::pair{256, 256},
                                           std::pair{530, 481}, std::pair{1024, 1024},
                                           std::pair{4096, 4096}));

// The native and tiled views (the comparison): the map at scale 1 in a square of whole
// model tiles, and every free map pixel's weight is the green of the view pixel it sits on.
TEST(CganSource, NativeAndTiledViewsPredictAtTheMapsOwnScale) {
  const int w = 530;
  const int h = 481;
  const core::OccupancyGrid map = wall_with_door(w, h);
  const planner::Problem problem{{w * 0.15 + 0.5, h * 0.3 + 0.5}, {w * 0.85 + 0.5, h * 0.3 + 0.5}};
  for (const ViewMode mode : {ViewMode::kNative, ViewMode::kTiled}) {
    CganOptions options;
    options.model = CGANRRT_TEST_MODEL;
    options.view = mode;
    options.dropout = options.batch_stats = false;
    CganSource cgan(options);
    const Region r = cgan.region(map, problem);
    ASSERT_TRUE(r.view);
    EXPECT_EQ(r.view->size, 3 * cgan.image_size());
    EXPECT_EQ(r.view->scale, 1.0);
    EXPECT_EQ(r.view->pad_x, (768 - w) / 2);
    EXPECT_EQ(r.view->pad_y, (768 - h) / 2);
    ASSERT_EQ(r.output.width, 768);
    ASSERT_EQ(r.weight.width(), w);
    std::size_t green = 0;
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const bool on = gan::is_green(r.output.at(x + r.view->pad_x, y + r.view->pad_y));
        const float expected = !map.occupied(x, y) && on ? 1.0f : 0.0f;
        ASSERT_EQ(r.weight(x, y), expected) << core::enum_name(mode) << " " << x << "," << y;
        green += expected > 0 ? 1 : 0;
      }
    }
    EXPECT_GT(green, 0u) << core::enum_name(mode);
  }
  // A native pass beyond kMaxNativeViewPx is a clear error, not gigabytes of activations.
  CganOptions options;
  options.model = CGANRRT_TEST_MODEL;
  options.view = ViewMode::kNative;
  CganSource native(options);
  const core::OccupancyGrid large(kMaxNativeViewPx + 1, 64);
  EXPECT_THROW(native.region(large, {{10.5, 10.5}, {2000.5, 50.5}}), core::InputError);
}

// The probability head's merged samples: the region is where the mean of the samples' path
// probabilities (each taken back from its mirrored input) reaches the model's threshold,
// recomputed here from the predictor itself. Deterministic passes, so the samples differ only by
// the mirror; the merged region must differ from the first sample's alone.
TEST(CganSource, MergedProbabilitySamplesThresholdTheirMean) {
  const core::OccupancyGrid map = wall_with_door(256, 256);
  const planner::Problem problem{{40.5, 70.5}, {215.5, 70.5}};
  gan::Predictor predictor = gan::Predictor::load(CGANRRT_TEST_MODEL);
  ASSERT_EQ(predictor.config().head, gan::HeadKind::kProbability);
  predictor.set_inference_modes(false, false);
  core::RgbImage input = core::render_map(map);
  core::draw_problem(input, problem.start.point(), problem.goal.point(),
                     predictor.config().disc_radius);
  const core::Grid<float> p0 = predictor.probability(input);
  const core::Grid<float> p1 =
      core::mirrored(predictor.probability(core::mirrored(input, true, false)), true, false);
  const auto cut = static_cast<float>(predictor.config().threshold);

  CganOptions options;
  options.model = CGANRRT_TEST_MODEL;
  options.dropout = options.batch_stats = false;
  CganSource single(options);
  options.samples = 2;
  options.mirrored = true;
  CganSource merged(options);
  const Region one = single.region(map, problem);
  const Region two = merged.region(map, problem);
  ASSERT_TRUE(one.view && one.view->identity());
  std::size_t inside = 0;
  std::size_t changed = 0;
  std::size_t free = 0;
  for (int y = 0; y < 256; ++y) {
    for (int x = 0; x < 256; ++x) {
      if (map.occupied(x, y)) continue;
      ++free;
      const float expected = (p0(x, y) + p1(x, y)) / 2.0f >= cut ? 1.0f : 0.0f;
      ASSERT_EQ(two.weight(x, y), expected) << x << "," << y;
      ASSERT_EQ(one.weight(x, y), p0(x, y) >= cut ? 1.0f : 0.0f) << x << "," << y;
      ASSERT_EQ(gan::is_green(two.output.at(x, y)), expected > 0) << x << "," << y;
      inside += expected > 0 ? 1 : 0;
      changed += one.weight(x, y) != two.weight(x, y) ? 1 : 0;
    }
  }
  EXPECT_GT(inside, 0u);
  EXPECT_LT(inside, free);
  EXPECT_GT(changed, 0u);
}

// calibrate's sweep: one prediction cut at several thresholds gives what region() gives with each
// threshold set, with the same dropout noise; lower thresholds hold higher ones' regions.
TEST(CganSource, RegionsAtThresholdsAreTheRegionsWithEachThresholdSet) {
  const core::OccupancyGrid map = wall_with_door(256, 256);
  const planner::Problem problem{{40.5, 70.5}, {215.5, 70.5}};
  const std::vector<double> thresholds{0.3, 0.5, 0.7};
  CganOptions options;
  options.model = CGANRRT_TEST_MODEL;
  options.samples = 2;
  options.mirrored = true;
  CganSource sweep(options);
  sweep.seed(7);
  const std::vector<Region> regions = sweep.regions_at(map, problem, thresholds);
  ASSERT_EQ(regions.size(), thresholds.size());
  std::vector<std::size_t> area;
  for (std::size_t i = 0; i < thresholds.size(); ++i) {
    options.threshold = thresholds[i];
    CganSource one(options);
    one.seed(7);
    const Region r = one.region(map, problem);
    ASSERT_EQ(r.weight.cells(), regions[i].weight.cells()) << thresholds[i];
    ASSERT_EQ(r.output.pixels, regions[i].output.pixels) << thresholds[i];
    EXPECT_GT(regions[i].guidance_s, 0.0);
    area.push_back(static_cast<std::size_t>(
        std::count(r.weight.cells().begin(), r.weight.cells().end(), 1.0f)));
    if (i > 0) {
      for (std::size_t c = 0; c < r.weight.size(); ++c) {
        if (regions[i].weight.cells()[c] > 0) {
          ASSERT_GT(regions[i - 1].weight.cells()[c], 0);
        }
      }
    }
  }
  EXPECT_GT(area.front(), area.back());  // the thresholds cut different regions
  EXPECT_GT(area.back(), 0u);
  EXPECT_THROW(sweep.regions_at(map, problem, {1.5}), core::InputError);
}

// An untrained car model (64 px) for Dubins and Reeds-Shepp cars of 6-16 model px, with the
// poses' yaws also as input planes when `heading_planes`.
std::string car_model(const testing::ScratchDir& scratch, bool heading_planes = false,
                      bool heading_output = false) {
  gan::ModelConfig m;
  m.image_size = 64;
  m.ngf = 4;
  m.ndf = 4;
  m.levels = 6;
  m.disc_radius = 3;
  m.head = gan::HeadKind::kProbability;
  m.vehicle.motions = {"dubins", "reeds-shepp"};
  m.vehicle.turning_radius_min = 6;
  m.vehicle.turning_radius_max = 16;
  m.vehicle.heading_length = 4;
  m.vehicle.heading_planes = heading_planes;
  m.heading_output = heading_output;
  gan::UNetGenerator g(m);
  gan::init_weights(*g, 3);
  const std::string file = scratch.path("car.pt");
  gan::export_generator(g, file);
  return file;
}

// Eight deterministic samples, one under each symmetry of the square, of the model `model`.
CganOptions mirrored_samples(const std::string& model) {
  CganOptions options;
  options.model = model;
  options.samples = 8;
  options.mirrored = true;
  options.dropout = options.batch_stats = false;
  return options;
}

// A car model's input for `problem` on `map` at the model's size: the map with the discs and
// their heading strokes as the model draws them.
core::RgbImage car_input(const gan::Predictor& predictor, const core::OccupancyGrid& map,
                         const planner::Problem& problem) {
  core::RgbImage input = core::render_map(map);
  core::draw_problem(input, problem.start.point(), problem.start.yaw, problem.goal.point(),
                     problem.goal.yaw, predictor.config().disc_radius,
                     predictor.config().vehicle.heading_length);
  return input;
}

// The mirrored-samples tests' problem (headings 0.4 and 2.0 rad) and car (radius 10, footprint 1,
// of motion `kind`), and that car as a car model is asked about it.
struct MirroredCase {
  planner::Problem problem{{14.5, 20.5}, {50.5, 44.5}};
  planner::Vehicle car;
  gan::VehicleCondition asked;
};
MirroredCase mirrored_case(planner::VehicleKind kind) {
  MirroredCase c;
  c.problem.start.yaw = 0.4;
  c.problem.goal.yaw = 2.0;
  c.car.kind = kind;
  c.car.turning_radius = 10;
  c.car.robot_radius = 1;
  c.asked = {std::string(core::enum_name(kind)), 10, 1, c.problem.start.yaw, c.problem.goal.yaw};
  return c;
}

// Symmetry `s` (0-7) of the square, computed here apart from the source's own: bit 0 mirrors
// left-right, bit 1 upside down, bit 2 transposes after the mirrors; a prediction comes back in
// the reverse order.
struct Symmetry {
  bool x, y, t;
  explicit Symmetry(int s) : x((s & 1) != 0), y((s & 2) != 0), t((s & 4) != 0) {}
  core::RgbImage on(const core::RgbImage& input) const {
    core::RgbImage in = core::mirrored(input, x, y);
    return t ? core::transposed(in) : in;
  }
  gan::VehicleCondition on(const gan::VehicleCondition& car) const {
    return gan::mirrored(car, x, y, t);
  }
  core::Grid<float> back(core::Grid<float> g) const {
    if (t) g = core::transposed(g);
    return core::mirrored(g, x, y);
  }
};

TEST(CganSource, ACarModelSeesTheCarInModelPixels) {
  const testing::ScratchDir scratch("cganrrt_car_model");
  CganOptions options;
  options.model = car_model(scratch);
  const core::OccupancyGrid map = wall_with_door(128, 128);  // the model sees it at half scale
  planner::Problem problem{{20.5, 40.5}, {108.5, 40.5}};
  problem.start.yaw = 0.0;
  problem.goal.yaw = M_PI / 2;
  planner::Vehicle car;
  car.kind = planner::VehicleKind::kDubins;
  car.turning_radius = 24;  // 12 model px
  CganSource cgan(options, car);
  const Region r = cgan.region(map, problem);
  // The model's input carries the heading strokes: the generator's picture is drawn on it.
  std::size_t start_stroke = 0;
  std::size_t goal_stroke = 0;
  for (int y = 0; y < r.output.height; ++y) {
    for (int x = 0; x < r.output.width; ++x) {
      start_stroke += r.output.at(x, y) == core::colors::kStartHeading;
      goal_stroke += r.output.at(x, y) == core::colors::kGoalHeading;
    }
  }
  EXPECT_GT(start_stroke + goal_stroke, 0u);
  // 40 map px on a map at half scale is 20 model px: outside the model's range, named.
  car.turning_radius = 40;
  CganSource wide(options, car);
  try {
    wide.region(map, problem);
    FAIL() << "a 20 model px car was accepted";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not a dubins car of turning radius 20 px"),
              std::string::npos)
        << e.what();
  }
  // The same car on a map of the model's size is 40 model px, and 8 px there is within range.
  car.turning_radius = 8;
  CganSource small(options, car);
  EXPECT_NO_THROW(small.region(wall_with_door(64, 64), {{10.5, 20.5}, {54.5, 20.5}}));
  // A car model guides only cars.
  try {
    CganSource point(options);
    FAIL() << "a car model accepted the point robot";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a car model"), std::string::npos) << e.what();
  }
}

// Each mirrored sample of a heading-planes model sees the yaws turned with its input: the
// source's region is the threshold of the mean over the eight symmetries computed here with the
// predictor (brute force), and not that of the same mean with the yaws left unturned.
TEST(CganSource, MirroredSamplesTurnAHeadingPlanesModelsYaws) {
  const testing::ScratchDir scratch("cganrrt_car_planes");
  const CganOptions options = mirrored_samples(car_model(scratch, true));
  const core::OccupancyGrid map(64, 64);  // the model's size: the view is the map
  const MirroredCase c = mirrored_case(planner::VehicleKind::kReedsShepp);
  const planner::Problem& problem = c.problem;
  CganSource cgan(options, c.car);
  gan::Predictor predictor = gan::Predictor::load(options.model);
  predictor.set_inference_modes(false, false);
  const core::RgbImage input = car_input(predictor, map, problem);
  const gan::VehicleCondition& asked = c.asked;
  const auto mean = [&](bool turn) {
    core::Grid<float> sum;
    for (int s = 0; s < 8; ++s) {
      const Symmetry sym(s);
      const gan::VehicleCondition c = turn ? sym.on(asked) : asked;
      const core::Grid<float> p = sym.back(predictor.probability(sym.on(input), &c));
      if (s == 0) {
        sum = p;
      } else {
        for (std::size_t i = 0; i < p.size(); ++i) sum.cells()[i] += p.cells()[i];
      }
    }
    for (float& v : sum.cells()) v /= 8.0f;
    return sum;
  };
  const core::Grid<float> turned = mean(true);
  const core::Grid<float> unturned = mean(false);
  // The median of the mean probability cuts the region about in half.
  std::vector<float> sorted = turned.cells();
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double threshold = sorted[sorted.size() / 2];
  const std::vector<Region> regions = cgan.regions_at(map, problem, {threshold});
  ASSERT_EQ(regions.size(), 1u);
  const core::Grid<float> want = gan::probability_region(turned, threshold);
  EXPECT_EQ(regions[0].weight.cells(), want.cells());
  EXPECT_NE(regions[0].weight.cells(), gan::probability_region(unturned, threshold).cells());
}

// A heading model's region carries its heading bins inside the region alone; mirrored samples
// turn each sample's headings back with its pixels: the region's histogram is the mean over the
// 8 symmetries of bin mirrored_bin(k) of the mirrored input's prediction, taken back.
TEST(CganSource, AHeadingModelsRegionHoldsItsMirroredSamplesHeadings) {
  const testing::ScratchDir scratch("cganrrt_car_headings");
  const CganOptions options = mirrored_samples(car_model(scratch, false, true));
  core::OccupancyGrid map(64, 64);  // the model's size: the view is the map
  map.fill_rect(30, 0, 34, 20, true);
  const MirroredCase c = mirrored_case(planner::VehicleKind::kDubins);
  const planner::Problem& problem = c.problem;
  CganSource cgan(options, c.car);
  gan::Predictor predictor = gan::Predictor::load(options.model);
  predictor.set_inference_modes(false, false);
  const core::RgbImage input = car_input(predictor, map, problem);
  const gan::VehicleCondition& asked = c.asked;
  constexpr int kBins = core::kHeadingBins;
  std::vector<core::Grid<float>> want(kBins, core::Grid<float>(64, 64, 0.0f));
  core::Grid<float> path(64, 64, 0.0f);
  for (int s = 0; s < 8; ++s) {
    const Symmetry sym(s);
    const gan::VehicleCondition c = sym.on(asked);
    const gan::Probabilities p = predictor.probabilities(sym.on(input), &c);
    const core::Grid<float> p_back = sym.back(p.path);
    for (std::size_t i = 0; i < path.size(); ++i) path.cells()[i] += p_back.cells()[i] / 8;
    for (int k = 0; k < kBins; ++k) {
      const core::Grid<float> h =
          sym.back(p.headings[core::mirrored_bin(k, kBins, sym.x, sym.y, sym.t)]);
      for (std::size_t i = 0; i < h.size(); ++i) want[k].cells()[i] += h.cells()[i] / 8;
    }
  }
  std::vector<float> sorted = path.cells();
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double threshold = sorted[sorted.size() / 2];
  const std::vector<Region> regions = cgan.regions_at(map, problem, {threshold});
  ASSERT_EQ(regions.size(), 1u);
  const Region& r = regions[0];
  ASSERT_EQ(r.heading_bins, kBins);
  ASSERT_EQ(r.heading_weight.size(), r.weight.size() * kBins);
  std::size_t inside = 0;
  for (std::size_t i = 0; i < r.weight.size(); ++i) {
    inside += r.weight.cells()[i] > 0;
    for (int k = 0; k < kBins; ++k) {
      const float got = r.heading_weight[i * kBins + static_cast<std::size_t>(k)];
      if (r.weight.cells()[i] > 0) {
        EXPECT_NEAR(got, want[k].cells()[i], 1e-5) << "pixel " << i << " bin " << k;
      } else {
        EXPECT_EQ(got, 0.0f) << "pixel " << i << " bin " << k;
      }
    }
  }
  EXPECT_GT(inside, 100u);
  EXPECT_LT(inside, r.weight.size() - 100);
}

// The bundled car model guides a Reeds-Shepp car through a door: its region alone (no bridge)
// holds most of the car's path, and the same request with an empty region fails the check.
TEST(CganSource, TheBundledCarModelGuidesACarThroughADoor) {
  const core::OccupancyGrid map = wall_with_door(256, 256);
  PlanRequest r;
  r.map = "wall with a door";
  r.planner = PlannerKind::kCganRrtStar;
  r.vehicle.kind = planner::VehicleKind::kReedsShepp;
  r.vehicle.turning_radius = 12;
  r.vehicle.robot_radius = 2;
  r.start = {40.5, 70.5, 0};
  r.goal = {215.5, 70.5, 0};
  r.guidance.model = CGANRRT_TEST_CAR_MODEL;
  r.guidance.region_connect = false;
  r.iterations = 6000;
  r.seed = 3;
  const PlanReport learned = plan(r, map);
  EXPECT_TRUE(testing::guided_along_its_path(learned, map, 0.7));
  EXPECT_EQ(learned.guidance, CGANRRT_TEST_CAR_MODEL);

  testing::EmptySource empty;
  const PlanReport unguided = plan(r, map, &empty);
  EXPECT_FALSE(testing::guided_along_its_path(unguided, map, 0.7));
  EXPECT_TRUE(unguided.region_empty);
}

TEST(CganSource, AMissingModelIsAClearError) {
  CganOptions options;
  options.model = "/nonexistent/gen.pt";
  try {
    CganSource cgan(options);
    FAIL() << "loaded a missing model";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/gen.pt: no such model file"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace cganrrt::guided
