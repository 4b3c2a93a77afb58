#include <gtest/gtest.h>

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

}  // namespace
}  // namespace cganrrt::core
