// The colour filter, region weights and scores: no LibTorch needed.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cganrrt/core/error.hpp"
#include "cganrrt/gan/metrics.hpp"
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

}  // namespace
}  // namespace cganrrt::gan
