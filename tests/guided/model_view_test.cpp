#include <gtest/gtest.h>

#include "cganrrt/core/enum.hpp"
#include "cganrrt/guided/model_view.hpp"
#include "support/ascii_map.hpp"

namespace cganrrt::guided {
namespace {

TEST(ModelView, FitsAnyMapIntoTheSquareCentred) {
  const ModelView same = fit_view(256, 256, 256);
  EXPECT_TRUE(same.identity());
  const ModelView wide = fit_view(530, 481, 256);
  EXPECT_DOUBLE_EQ(wide.scale, 530.0 / 256);
  EXPECT_EQ(wide.pad_x, 0);
  EXPECT_EQ(wide.pad_y, (530 - 481) / 2);
  const ModelView small = fit_view(65, 81, 256);
  EXPECT_DOUBLE_EQ(small.scale, 81.0 / 256);
  EXPECT_EQ(small.pad_x, 8);
  EXPECT_EQ(small.pad_y, 0);
  // The map's centre lands on the view's centre (up to half a map pixel of odd padding).
  const core::Point2 c = wide.to_view({530 / 2.0, 481 / 2.0});
  EXPECT_NEAR(c.x, 128, 0.5 / wide.scale);
  EXPECT_NEAR(c.y, 128, 0.5 / wide.scale);
}

// A map scaled up k times by pixel replication.
core::OccupancyGrid replicated(const core::OccupancyGrid& map, int k) {
  return core::OccupancyGrid(core::resampled(map.to_grid(), k));
}

TEST(ModelView, NativeAndTiledViewsKeepTheMapsScaleInWholeTiles) {
  for (const ViewMode mode : {ViewMode::kNative, ViewMode::kTiled}) {
    const ModelView v = fit_view(530, 481, 256, mode);
    EXPECT_EQ(v.size, 768);
    EXPECT_EQ(v.scale, 1.0);
    EXPECT_EQ(v.pad_x, 119);
    EXPECT_EQ(v.pad_y, 143);
    EXPECT_EQ(v.to_view({10.5, 20.5}).x, 129.5);
    const ModelView exact = fit_view(1024, 1024, 256, mode);
    EXPECT_EQ(exact.size, 1024);
    EXPECT_TRUE(exact.identity());
    // No larger than the model: fitted to it, as the reduced view does.
    const ModelView small = fit_view(200, 100, 256, mode);
    const ModelView reduced = fit_view(200, 100, 256);
    EXPECT_EQ(small.size, reduced.size);
    EXPECT_EQ(small.scale, reduced.scale);
    EXPECT_EQ(small.pad_y, reduced.pad_y);
  }
  EXPECT_EQ(fit_view(1024, 1024, 256, ViewMode::kReduced).size, 256);
}

TEST(ModelView, EveryReductionUndoesAnIntegerReplication) {
  const auto base = testing::fixture_bugtrap().map;
  for (const Reduction r : {Reduction::kAny, Reduction::kMajority, Reduction::kFree}) {
    for (const int k : {1, 3, 4}) {
      const core::OccupancyGrid big = replicated(base, k);
      const ModelView view = fit_view(big.width(), big.height(), base.width());
      const core::OccupancyGrid back = reduce_map(big, view, r);
      ASSERT_EQ(back.width(), base.width());
      // The 18 x 8 fixture sits between obstacle margins of 5 view rows above and below.
      ASSERT_EQ(view.pad_y, 5 * k);
      for (int v = 0; v < back.height(); ++v) {
        for (int u = 0; u < back.width(); ++u) {
          const int y = v - 5;
          const bool want = y < 0 || y >= base.height() || base.occupied(u, y);
          EXPECT_EQ(back.occupied(u, v), want)
              << core::enum_name(r) << " k=" << k << " at " << u << "," << v;
        }
      }
    }
  }
}

// A 1-px wall with a 1-px door in a 64 px map, seen by a 16 px model (s = 4).
core::OccupancyGrid thin_wall_with_door() {
  core::OccupancyGrid map(64, 64);
  for (int y = 0; y < 64; ++y) {
    if (y != 30) map.set_occupied(33, y, true);
  }
  map.update_clearance();
  return map;
}

TEST(ModelView, AnyKeepsThinWallsFreeKeepsDoors) {
  const core::OccupancyGrid map = thin_wall_with_door();
  const ModelView view = fit_view(64, 64, 16);
  const core::OccupancyGrid any = reduce_map(map, view, Reduction::kAny);
  const core::OccupancyGrid free = reduce_map(map, view, Reduction::kFree);
  const core::OccupancyGrid majority = reduce_map(map, view, Reduction::kMajority);
  int any_wall = 0, free_wall = 0, majority_wall = 0;
  for (int v = 0; v < 16; ++v) {
    any_wall += any.occupied(8, v);
    free_wall += free.occupied(8, v);
    majority_wall += majority.occupied(8, v);
  }
  EXPECT_EQ(any_wall, 16);      // the wall survives, the door closes (its view pixel touches wall)
  EXPECT_EQ(free_wall, 0);      // free space survives, the wall vanishes
  EXPECT_EQ(majority_wall, 0);  // 1 of 4 columns is wall
  // Everything outside the wall's column is free in every variant.
  for (int v = 0; v < 16; ++v) {
    EXPECT_FALSE(any.occupied(3, v));
    EXPECT_FALSE(free.occupied(12, v));
  }
}

TEST(ModelView, TheMarginIsObstacle) {
  const core::OccupancyGrid map(100, 50);  // all free, wider than tall
  const ModelView view = fit_view(100, 50, 20);
  EXPECT_EQ(view.pad_y, 25);
  for (const Reduction r : {Reduction::kAny, Reduction::kMajority, Reduction::kFree}) {
    const core::OccupancyGrid v = reduce_map(map, view, r);
    for (int u = 0; u < 20; ++u) {
      EXPECT_TRUE(v.occupied(u, 0)) << core::enum_name(r);   // above the map
      EXPECT_TRUE(v.occupied(u, 19)) << core::enum_name(r);  // below it
      EXPECT_FALSE(v.occupied(u, 10)) << core::enum_name(r);
    }
  }
}

TEST(ModelView, WeightsComeBackOnFreePixelsOnly) {
  const core::OccupancyGrid map = thin_wall_with_door();
  for (const int size : {16, 64, 256}) {  // reduced, the same, scaled up
    const ModelView view = fit_view(64, 64, size);
    core::Grid<float> w(size, size, 0.0f);
    // Mark the view's left half.
    for (int v = 0; v < size; ++v) {
      for (int u = 0; u < size / 2; ++u) w(u, v) = 1.0f;
    }
    const core::Grid<float> back = weight_to_map(w, view, map);
    ASSERT_EQ(back.width(), 64);
    for (int y = 0; y < 64; ++y) {
      for (int x = 0; x < 64; ++x) {
        const float want = map.occupied(x, y) ? 0.0f : (x < 32 ? 1.0f : 0.0f);
        EXPECT_EQ(back(x, y), want) << size << " at " << x << "," << y;
      }
    }
  }
}

}  // namespace
}  // namespace cganrrt::guided
