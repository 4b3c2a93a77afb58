// The colour filter, region weights and scores: no LibTorch needed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <deque>
#include <string>
#include <vector>

#include "cganrrt/core/config.hpp"
#include "cganrrt/core/error.hpp"
#include "cganrrt/core/render.hpp"
#include "cganrrt/gan/gan_config.hpp"
#include "cganrrt/gan/input_channels.hpp"
#include "cganrrt/gan/metrics.hpp"
#include "cganrrt/gan/targets.hpp"
#include "support/ascii_map.hpp"

namespace cganrrt::gan {
namespace {

// The region as text: '#' obstacle, 'o' in the region, '.' free and outside.
std::vector<std::string> draw(const core::Grid<float>& region, const core::OccupancyGrid& map) {
  std::vector<std::string> rows;
  for (int y = 0; y < map.height(); ++y) {
    std::string row;
    for (int x = 0; x < map.width(); ++x) {
      row += map.occupied(x, y) ? '#' : region(x, y) > 0 ? 'o' : '.';
    }
    rows.push_back(row);
  }
  return rows;
}

TEST(GanMetrics, IouAndDice) {
  core::Grid<std::uint8_t> a(4, 1, 0);
  core::Grid<std::uint8_t> b(4, 1, 0);
  a(0, 0) = a(1, 0) = 1;
  b(1, 0) = b(2, 0) = 1;
  const RegionScores s = region_scores(a, b);
  EXPECT_DOUBLE_EQ(s.iou, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(s.dice, 0.5);
  EXPECT_TRUE(is_green({0, 255, 0}));
  EXPECT_FALSE(is_green({255, 255, 255}));
  EXPECT_FALSE(is_green({0, 0, 255}));
}

TEST(GanMetrics, RegionWeightsAreGreenFreePixels) {
  const auto m = testing::ascii_map({"....", "..#.", "...."});
  core::RgbImage out(4, 3, {255, 255, 255});
  out.set(1, 1, {20, 230, 40});   // green on free space
  out.set(2, 1, {0, 255, 0});     // green on the obstacle: never a weight
  out.set(3, 1, {150, 200, 90});  // greenish, but not by 64 over red
  const auto w = region_weights(out, m.map);
  EXPECT_EQ(draw(w, m.map), (std::vector<std::string>{"....", ".o#.", "...."}));
}

TEST(GanMetrics, GrowRegionAlternatesSquareAndDiamondSteps) {
  const auto m = testing::ascii_map({
      ".........",
      ".........",
      ".........",
      ".........",
      ".........",
      ".........",
      ".........",
  });
  core::Grid<float> r(9, 7, 0.0f);
  r(4, 3) = 0.5f;
  grow_region(r, m.map, 2);
  EXPECT_EQ(draw(r, m.map), (std::vector<std::string>{
                                ".........",
                                "...ooo...",
                                "..ooooo..",
                                "..ooooo..",
                                "..ooooo..",
                                "...ooo...",
                                ".........",
                            }));
  EXPECT_FLOAT_EQ(r(4, 3), 0.5f);  // the region keeps its weights
  EXPECT_FLOAT_EQ(r(4, 1), 1.0f);  // grown cells get weight 1
}

TEST(GanMetrics, GrowRegionGoesAroundObstaclesNotThroughThem) {
  const auto m = testing::ascii_map({
      "...#....",
      "...#....",
      "...#....",
      "........",
  });
  core::Grid<float> r(8, 4, 0.0f);
  r(1, 0) = 1.0f;
  grow_region(r, m.map, 4);
  // Four steps reach (4, 3) around the wall's end, but nothing right of the wall above it.
  EXPECT_EQ(draw(r, m.map), (std::vector<std::string>{
                                "ooo#....",
                                "ooo#....",
                                "ooo#....",
                                "ooooo...",
                            }));
  const auto same = r;
  grow_region(r, m.map, 0);
  EXPECT_EQ(r.cells(), same.cells());
  EXPECT_THROW(grow_region(r, m.map, -1), core::Error);
}

TEST(GanMetrics, RegionWeightsGrowOnlyOverFreeSpace) {
  const auto m = testing::ascii_map({".....", ".#...", "....."});
  core::RgbImage out(5, 3, {255, 255, 255});
  out.set(0, 1, {0, 255, 0});
  auto w = region_weights(out, m.map);
  grow_region(w, m.map, 1);
  EXPECT_EQ(draw(w, m.map), (std::vector<std::string>{"oo...", "o#...", "oo..."}));
}

// Discs of radius 1 (OpenCV draws the pixel and its 4 neighbours), which keeps them off the
// fixtures' walls as a dataset's clearance keeps its discs off obstacles.
core::RgbImage input_of(const testing::AsciiMap& m) {
  core::RgbImage image = core::render_map(m.map);
  core::draw_problem(image, m.start, m.goal, 1.0);
  return image;
}

std::size_t count_green(const core::RgbImage& image) {
  std::size_t n = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) n += image.at(x, y) == core::colors::kPath ? 1 : 0;
  }
  return n;
}

// Whether the green, red and blue pixels join pixel a to pixel b (8-connected).
bool joined(const core::RgbImage& image, core::Pixel a, core::Pixel b) {
  const auto marked = [&](int x, int y) {
    if (x < 0 || y < 0 || x >= image.width || y >= image.height) return false;
    const core::Rgb c = image.at(x, y);
    return c == core::colors::kPath || c == core::colors::kStart || c == core::colors::kGoal;
  };
  std::vector<bool> seen(static_cast<std::size_t>(image.width) * image.height, false);
  std::deque<core::Pixel> open{a};
  seen[static_cast<std::size_t>(a.second) * image.width + a.first] = true;
  while (!open.empty()) {
    const auto [x, y] = open.front();
    open.pop_front();
    if (core::Pixel{x, y} == b) return true;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const std::size_t i = static_cast<std::size_t>(y + dy) * image.width + (x + dx);
        if (!marked(x + dx, y + dy) || seen[i]) continue;
        seen[i] = true;
        open.push_back({x + dx, y + dy});
      }
    }
  }
  return false;
}

TEST(FocalTarget, FindsTheDiscsAndJoinsThemThroughFreeSpace) {
  for (const auto& m : {testing::fixture_bugtrap(), testing::fixture_narrow_passage(),
                        testing::fixture_single_wall()}) {
    const core::RgbImage input = input_of(m);
    const auto [s, g] = disc_centres(input, "test");
    EXPECT_EQ(s, (core::Pixel{static_cast<int>(m.start.x), static_cast<int>(m.start.y)}));
    EXPECT_EQ(g, (core::Pixel{static_cast<int>(m.goal.x), static_cast<int>(m.goal.y)}));
    const core::RgbImage narrow = focal_target(input, 0.02, "test");
    const core::RgbImage wide = focal_target(input, 0.5, "test");
    EXPECT_TRUE(joined(narrow, s, g));
    EXPECT_GT(count_green(narrow), 0u);
    EXPECT_LE(count_green(narrow), count_green(wide));
    EXPECT_LT(count_green(narrow), m.map.free_cell_count());
    for (int y = 0; y < input.height; ++y) {
      for (int x = 0; x < input.width; ++x) {
        // Green only on free pixels; the discs and the map stay as they were.
        if (narrow.at(x, y) == core::colors::kPath) {
          EXPECT_FALSE(m.map.occupied(x, y));
        } else {
          EXPECT_TRUE(narrow.at(x, y) == input.at(x, y));
        }
      }
    }
  }
}

TEST(FocalTarget, FindsTheCentresOfDatasetSizedDiscs) {
  for (const core::Point2 c :
       {core::Point2{10.5, 20.5}, core::Point2{33.2, 47.9}, core::Point2{57.5, 6.5}}) {
    core::RgbImage image(64, 64);
    core::draw_problem(image, c, {64 - c.x, 64 - c.y}, 5.0);
    const auto [s, g] = disc_centres(image, "test");
    EXPECT_LE(std::abs(s.first - static_cast<int>(c.x)), 1);
    EXPECT_LE(std::abs(s.second - static_cast<int>(c.y)), 1);
    EXPECT_LE(std::abs(g.first - static_cast<int>(64 - c.x)), 1);
    EXPECT_LE(std::abs(g.second - static_cast<int>(64 - c.y)), 1);
  }
}

TEST(FocalTarget, LeavesAnInputWhoseGoalIsUnreachableUnchanged) {
  const core::RgbImage input = input_of(testing::fixture_enclosed_goal());
  EXPECT_EQ(focal_target(input, 0.1, "test").pixels, input.pixels);
}

TEST(FocalTarget, RefusesAnInputWithoutItsDiscs) {
  const testing::AsciiMap m = testing::fixture_single_wall();
  core::RgbImage only_start = core::render_map(m.map);
  core::draw_disc(only_start, m.start, 1.0, core::colors::kStart);
  EXPECT_THROW(focal_target(only_start, 0.1, "x.png"), core::InputError);
  EXPECT_THROW(disc_centres(core::render_map(m.map), "x.png"), core::InputError);
}

TEST(ExtraInputChannels, AreTheStatedFieldsInTheStatedOrder) {
  const testing::AsciiMap m = testing::fixture_single_wall();
  const core::RgbImage input = input_of(m);
  ModelConfig config;
  EXPECT_TRUE(extra_input_channels(input, config, "test").empty());
  config.input_start_goal = config.input_clearance = config.input_coords = true;
  const std::vector<core::Grid<float>> c = extra_input_channels(input, config, "test");
  ASSERT_EQ(c.size(), 5u);
  const int w = input.width;
  const int h = input.height;
  const double diagonal = std::hypot(w, h);
  const int sx = static_cast<int>(m.start.x);
  const int sy = static_cast<int>(m.start.y);
  const int gx = static_cast<int>(m.goal.x);
  const int gy = static_cast<int>(m.goal.y);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      EXPECT_NEAR(c[0](x, y), 2 * std::hypot(x - sx, y - sy) / diagonal - 1, 1e-5);
      EXPECT_NEAR(c[1](x, y), 2 * std::hypot(x - gx, y - gy) / diagonal - 1, 1e-5);
      // Clearance by brute force: the nearest wall pixel (the wall is column 8, rows 1-6).
      double nearest = 1e9;
      for (int oy = 0; oy < h; ++oy) {
        for (int ox = 0; ox < w; ++ox) {
          if (m.map.occupied(ox, oy)) nearest = std::min(nearest, std::hypot(x - ox, y - oy));
        }
      }
      EXPECT_NEAR(c[2](x, y), 2 * std::min(nearest, double{kClearanceCapPx}) / kClearanceCapPx - 1,
                  1e-4);
      EXPECT_NEAR(c[3](x, y), 2 * (x + 0.5) / w - 1, 1e-6);
      EXPECT_NEAR(c[4](x, y), 2 * (y + 0.5) / h - 1, 1e-6);
    }
  }
  EXPECT_FLOAT_EQ(c[0](sx, sy), -1.0f);
  EXPECT_FLOAT_EQ(c[2](8, 3), -1.0f);  // on the wall
  EXPECT_THROW(extra_input_channels(core::render_map(m.map), config, "x.png"), core::InputError);
}

// A 40 x 30 map whose wall (column 20) has a narrow gap (rows 5-7) on the straight way from start
// to goal and a wide one (rows 20-29) below; `closed`: no gap at all.
testing::AsciiMap two_gaps(bool closed) {
  testing::AsciiMap m;
  m.map = core::OccupancyGrid(40, 30);
  for (int y = 0; y < 30; ++y) {
    if (closed || (y > 7 && y < 20)) m.map.set_occupied(20, y, true);
  }
  m.map.update_clearance();
  m.start = {5.5, 6.5};
  m.goal = {34.5, 6.5};
  return m;
}

// Octile distance: the grid distance over an open 8-connected grid.
double octile(int ax, int ay, int bx, int by) {
  const double dx = std::abs(ax - bx);
  const double dy = std::abs(ay - by);
  return std::max(dx, dy) + (std::sqrt(2.0) - 1) * std::min(dx, dy);
}

TEST(ExtraInputChannels, RouteFieldsAreGridDistancesOverTheShortestRoutes) {
  ModelConfig config;
  config.input_route_fields = true;
  // On an open map, the fields are octile distances over the start-goal distance.
  testing::AsciiMap open;
  open.map = core::OccupancyGrid(40, 30);
  open.map.update_clearance();
  open.start = {5.5, 6.5};
  open.goal = {34.5, 20.5};
  const std::vector<core::Grid<float>> f = extra_input_channels(input_of(open), config, "test");
  ASSERT_EQ(f.size(), 2u);
  const double length = octile(5, 6, 34, 20);
  for (int y = 0; y < 30; ++y) {
    for (int x = 0; x < 40; ++x) {
      EXPECT_NEAR(f[0](x, y), std::min(octile(x, y, 5, 6) / length, 2.0) - 1, 1e-5);
      EXPECT_NEAR(f[1](x, y), std::min(octile(x, y, 34, 20) / length, 2.0) - 1, 1e-5);
    }
  }
  EXPECT_FLOAT_EQ(f[0](5, 6), -1.0f);
  EXPECT_FLOAT_EQ(f[0](34, 20), 0.0f);

  // Through the narrow gap for the point robot; a footprint of radius 2 closes it, so its fields
  // take the wide way round: the gap is out of reach, and the goal farther.
  const core::RgbImage gaps = input_of(two_gaps(false));
  const std::vector<core::Grid<float>> point = extra_input_channels(gaps, config, "test");
  const std::vector<core::Grid<float>> car = extra_input_channels(gaps, config, "test", 2.0);
  ASSERT_EQ(car.size(), 2u);
  EXPECT_LT(point[0](20, 6), 0.0f);  // about halfway along the shortest route
  EXPECT_FLOAT_EQ(car[0](20, 6), 1.0f);
  EXPECT_FLOAT_EQ(car[0](34, 6), 0.0f);  // the goal, at the route's own length
  EXPECT_FLOAT_EQ(car[0](5, 6), -1.0f);
  // A footprint wider than every way: the ungrown map's fields.
  const std::vector<core::Grid<float>> wide = extra_input_channels(gaps, config, "test", 12.0);
  EXPECT_EQ(wide[0].cells(), point[0].cells());
  // No way at all: +1 everywhere.
  const std::vector<core::Grid<float>> none =
      extra_input_channels(input_of(two_gaps(true)), config, "test");
  for (const core::Grid<float>& c : none) {
    EXPECT_TRUE(std::all_of(c.cells().begin(), c.cells().end(), [](float v) { return v == 1.0f; }));
  }
  config.input_start_goal = config.input_clearance = config.input_coords = true;
  EXPECT_EQ(extra_input_channels(gaps, config, "test").size(), 7u);  // the route fields last
  EXPECT_EQ(config.in_channels(), 10);
}

TEST(VehiclePlanes, HeadingPlanesHoldCosAndSinOfTheStartsYawThenTheGoals) {
  VehicleInputs model;
  model.motions = {"dubins", "reeds-shepp"};
  model.turning_radius_min = 8;
  model.turning_radius_max = 32;
  const VehicleCondition car{"dubins", 14.0, 2.0, 0.4, -2.5};
  EXPECT_EQ(vehicle_planes(model, car, 5, 4, "test").size(), 2u);
  model.heading_planes = true;
  ModelConfig config;
  config.vehicle = model;
  EXPECT_EQ(config.in_channels(), 9);
  const std::vector<core::Grid<float>> planes = vehicle_planes(model, car, 5, 4, "test");
  ASSERT_EQ(planes.size(), 6u);
  const std::vector<double> want{2.0 * (14 - 8) / 24 - 1, -1.0,           std::cos(0.4),
                                 std::sin(0.4),           std::cos(-2.5), std::sin(-2.5)};
  for (std::size_t i = 0; i < planes.size(); ++i) {
    EXPECT_EQ(planes[i].width(), 5);
    EXPECT_EQ(planes[i].height(), 4);
    for (const float v : planes[i].cells()) EXPECT_NEAR(v, want[i], 1e-6) << "plane " << i;
  }
}

// The direction, in radians, from `centre` to the centroid of the pixels of `color`.
double stroke_direction(const core::RgbImage& image, core::Point2 centre, core::Rgb color) {
  double sx = 0;
  double sy = 0;
  int n = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (!(image.at(x, y) == color)) continue;
      sx += x + 0.5;
      sy += y + 0.5;
      ++n;
    }
  }
  EXPECT_GT(n, 0);
  return std::atan2(sy / n - centre.y, sx / n - centre.x);
}

double angle_between(double a, double b) { return std::abs(std::remainder(a - b, 2 * M_PI)); }

// The oracle is the picture: under each of the eight symmetries a model input goes through
// (training's flips, the mirrored samples), the heading strokes of the turned image point
// along the yaws gan::mirrored gives.
TEST(VehiclePlanes, MirroredYawsTurnAsTheHeadingStrokesDo) {
  const int size = 64;
  const core::Point2 start{20.5, 27.5};
  const core::Point2 goal{44.5, 40.5};
  for (const double start_yaw : {0.3, 1.9, -2.4}) {
    const double goal_yaw = start_yaw + 2.2;
    core::RgbImage image = core::render_map(core::OccupancyGrid(size, size));
    core::draw_problem(image, start, start_yaw, goal, goal_yaw, 3, 8);
    for (int symmetry = 0; symmetry < 8; ++symmetry) {
      const bool x = (symmetry & 1) != 0;
      const bool y = (symmetry & 2) != 0;
      const bool t = (symmetry & 4) != 0;
      core::RgbImage turned = core::mirrored(image, x, y);
      if (t) turned = core::transposed(turned);
      const auto moved = [&](core::Point2 p) {
        if (x) p.x = size - p.x;
        if (y) p.y = size - p.y;
        return t ? core::Point2{p.y, p.x} : p;
      };
      const VehicleCondition car = mirrored({"dubins", 10.0, 2.0, start_yaw, goal_yaw}, x, y, t);
      const double start_seen = stroke_direction(turned, moved(start), core::colors::kStartHeading);
      const double goal_seen = stroke_direction(turned, moved(goal), core::colors::kGoalHeading);
      EXPECT_LT(angle_between(start_seen, car.start_yaw), 0.15) << start_yaw << " " << symmetry;
      EXPECT_LT(angle_between(goal_seen, car.goal_yaw), 0.15) << start_yaw << " " << symmetry;
      // Every symmetry but the identity turns these yaws: the unturned ones would be wrong.
      if (symmetry != 0) {
        EXPECT_GT(angle_between(start_seen, start_yaw) + angle_between(goal_seen, goal_yaw), 0.3)
            << start_yaw << " " << symmetry;
      }
    }
  }
}

TEST(GeneratorMetadata, WritesEveryFieldTypedAndReadsBackTheSameModel) {
  ModelConfig m;  // every field moved off its default
  m.image_size = 128;
  m.ngf = 24;
  m.ndf = 40;
  m.levels = 7;
  m.d_layers = 2;
  m.discriminator = DiscriminatorKind::kImage;
  m.dropout = 0.25;
  m.dropout_at_inference = !m.dropout_at_inference;
  m.batch_stats_at_inference = !m.batch_stats_at_inference;
  m.disc_radius = 2.5;
  m.input_start_goal = m.input_clearance = m.input_coords = true;
  m.vehicle.motions = {"dubins"};
  m.vehicle.heading_planes = true;
  m.head = HeadKind::kProbability;
  m.threshold = 0.35;
  const TrainingRecord t{4, 8, 2, TargetKind::kFocal, 0.2};
  const std::string json = generator_metadata(m, t);
  ModelConfig back = parse_generator_metadata(json, "gen.pt");
  EXPECT_EQ(core::ConfigWriter::to_yaml(back), core::ConfigWriter::to_yaml(m));
  // Typed as the fields are (a number, a boolean, an enum by name), not as strings.
  EXPECT_NE(json.find("\"image_size\": 128,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"input_coords\": true,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"head\": \"probability\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"target\": \"focal\",\n    \"focal_slack\": 0.2"), std::string::npos)
      << json;
  // The default model is unchanged by a round trip too.
  ModelConfig fallback;
  ModelConfig fallback_back = parse_generator_metadata(generator_metadata(fallback), "gen.pt");
  EXPECT_EQ(core::ConfigWriter::to_yaml(fallback_back), core::ConfigWriter::to_yaml(fallback));
}

}  // namespace
}  // namespace cganrrt::gan
