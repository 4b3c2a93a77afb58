#include <gtest/gtest.h>

#include <cmath>

#include "cganrrt/core/grid.hpp"
#include "cganrrt/core/occupancy.hpp"
#include "cganrrt/core/render.hpp"

namespace cganrrt::core {
namespace {

TEST(Render, MapColoursAndDisc) {
  OccupancyGrid map(16, 16);
  map.set_occupied(0, 0, true);
  RgbImage image = render_map(map);
  EXPECT_EQ(image.at(0, 0), colors::kObstacle);
  EXPECT_EQ(image.at(1, 0), colors::kFree);
  draw_disc(image, {8.5, 8.5}, 3, colors::kStart);
  EXPECT_EQ(image.at(8, 8), colors::kStart);
  EXPECT_EQ(image.at(10, 8), colors::kStart);
  EXPECT_EQ(image.at(13, 8), colors::kFree);
}

TEST(Render, HeadingStrokesPaintNoObstacleAndKeepTheDiscCentres) {
  OccupancyGrid map(40, 40);
  for (int y = 0; y < 40; ++y) map.set_occupied(20, y, true);  // a wall 6.5 px right of the start
  const RgbImage base = render_map(map);
  RgbImage image = base;
  draw_problem(image, {14.5, 20.5}, 0.0, {30.5, 10.5}, M_PI / 2, 3.0, 8.0);
  int stroke = 0;
  for (int y = 0; y < 40; ++y) {
    for (int x = 0; x < 40; ++x) {
      if (map.occupied(x, y)) {
        EXPECT_EQ(image.at(x, y), colors::kObstacle) << x << "," << y;
      }
      stroke += image.at(x, y) == colors::kStartHeading;
    }
  }
  EXPECT_GT(stroke, 0);                               // the part between the disc and the wall
  EXPECT_EQ(image.at(30, 18), colors::kGoalHeading);  // yaw 90 deg: toward +y, below the disc
  // The discs read back exactly as without strokes.
  RgbImage plain = base;
  draw_problem(plain, {14.5, 20.5}, {30.5, 10.5}, 3.0);
  const ProblemDiscs discs = problem_discs(image);
  const ProblemDiscs expected = problem_discs(plain);
  ASSERT_TRUE(discs.start && discs.goal && expected.start && expected.goal);
  EXPECT_EQ(discs.start->x, expected.start->x);
  EXPECT_EQ(discs.start->y, expected.start->y);
  EXPECT_EQ(discs.goal->x, expected.goal->x);
  EXPECT_EQ(discs.goal->y, expected.goal->y);
}

TEST(Render, PolylineCoversItsPixels) {
  RgbImage image(16, 16);
  draw_polyline(image, {{0.5, 4.5}, {15.5, 4.5}}, colors::kPath, 1);
  for (int x = 0; x < 16; ++x) EXPECT_EQ(image.at(x, 4), colors::kPath) << x;
  EXPECT_EQ(image.at(3, 6), colors::kFree);
}

TEST(Render, HconcatPlacesSideBySide) {
  const RgbImage a(3, 2, {1, 2, 3});
  const RgbImage b(4, 2, {4, 5, 6});
  const RgbImage c = hconcat(a, b);
  EXPECT_EQ(c.width, 7);
  EXPECT_EQ(c.at(2, 1), (Rgb{1, 2, 3}));
  EXPECT_EQ(c.at(3, 1), (Rgb{4, 5, 6}));
}

TEST(Render, MirrorsAndTransposeMovePixelsAndUndoThemselves) {
  RgbImage a(3, 2, {255, 255, 255});
  a.set(0, 0, {1, 0, 0});
  a.set(2, 1, {0, 2, 0});
  a.set(1, 1, {0, 0, 3});
  EXPECT_EQ(mirrored(a, true, false).at(2, 0), (Rgb{1, 0, 0}));
  EXPECT_EQ(mirrored(a, false, true).at(0, 1), (Rgb{1, 0, 0}));
  EXPECT_EQ(mirrored(a, true, true).at(0, 0), (Rgb{0, 2, 0}));
  const RgbImage t = transposed(a);
  EXPECT_EQ(t.width, 2);
  EXPECT_EQ(t.height, 3);
  EXPECT_EQ(t.at(1, 2), (Rgb{0, 2, 0}));
  EXPECT_EQ(t.at(1, 1), (Rgb{0, 0, 3}));
  for (const bool x : {false, true}) {
    for (const bool y : {false, true}) {
      EXPECT_EQ(mirrored(mirrored(a, x, y), x, y).pixels, a.pixels) << x << y;
    }
  }
  EXPECT_EQ(transposed(t).pixels, a.pixels);
}

// The grid versions move cells as the image versions move pixels.
TEST(Render, GridMirrorsAndTransposeMatchTheImageOnes) {
  RgbImage a(3, 2, {255, 255, 255});
  Grid<float> g(3, 2, 0.0f);
  for (int y = 0; y < 2; ++y) {
    for (int x = 0; x < 3; ++x) {
      const auto v = static_cast<std::uint8_t>(1 + x + 3 * y);
      a.set(x, y, {v, 0, 0});
      g(x, y) = v;
    }
  }
  const auto same = [](const RgbImage& image, const Grid<float>& grid) {
    ASSERT_EQ(image.width, grid.width());
    ASSERT_EQ(image.height, grid.height());
    for (int y = 0; y < grid.height(); ++y) {
      for (int x = 0; x < grid.width(); ++x) EXPECT_EQ(image.at(x, y).r, grid(x, y)) << x << y;
    }
  };
  for (const bool x : {false, true}) {
    for (const bool y : {false, true}) same(mirrored(a, x, y), mirrored(g, x, y));
  }
  same(transposed(a), transposed(g));
}

}  // namespace
}  // namespace cganrrt::core
