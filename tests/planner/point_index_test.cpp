#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <utility>
#include <vector>

#include "cganrrt/core/rng.hpp"
#include "cganrrt/planner/point_index.hpp"

namespace cganrrt::planner {
namespace {

TEST(PointIndex, NearestAndWithinMatchBruteForce) {
  core::Rng rng(1);
  PointIndex index(256, 200);
  std::vector<core::Point2> points;
  std::vector<std::uint32_t> found;
  for (int n = 0; n < 6000; ++n) {
    // Clustered points (like a tree) plus some spread ones, and points on the box border.
    core::Point2 p = n % 5 == 0 ? core::Point2{rng.uniform(0, 256), rng.uniform(0, 200)}
                                : core::Point2{rng.uniform(10, 40), rng.uniform(150, 200)};
    if (n % 97 == 0) p = {256.0, 200.0};
    EXPECT_EQ(index.insert(p), static_cast<std::uint32_t>(points.size()));
    points.push_back(p);
    if (n % 7 != 0) continue;
    const core::Point2 q{rng.uniform(0, 256), rng.uniform(0, 200)};
    double best = std::numeric_limits<double>::infinity();
    for (const auto& x : points) best = std::min(best, core::squared_distance(x, q));
    EXPECT_EQ(core::squared_distance(index.point(index.nearest(q)), q), best);

    const double r = rng.uniform(0, 12);
    found.clear();
    index.within(q, r, found);
    std::sort(found.begin(), found.end());
    std::vector<std::uint32_t> expected;
    for (std::uint32_t i = 0; i < points.size(); ++i) {
      if (core::squared_distance(points[i], q) <= r * r) expected.push_back(i);
    }
    EXPECT_EQ(found, expected);
  }
}

TEST(PointIndex, NearestKMatchesBruteForceTiesIncluded) {
  core::Rng rng(2);
  PointIndex index(256, 200);
  std::vector<core::Point2> points;
  std::vector<std::pair<double, std::uint32_t>> found;
  for (int n = 0; n < 3000; ++n) {
    // A cluster, spread points, and repeated points (equal distances: ties go to the smaller id).
    core::Point2 p = n % 4 == 0 ? core::Point2{rng.uniform(0, 256), rng.uniform(0, 200)}
                                : core::Point2{rng.uniform(100, 130), rng.uniform(20, 60)};
    if (n % 13 == 0) p = {120.0, 40.0};
    index.insert(p);
    points.push_back(p);
    if (n % 11 != 0) continue;
    const core::Point2 q = n % 3 == 0 ? core::Point2{120.0, 40.0}
                                      : core::Point2{rng.uniform(0, 256), rng.uniform(0, 200)};
    for (const std::size_t k : {std::size_t{1}, std::size_t{32}, points.size() + 5}) {
      std::vector<std::pair<double, std::uint32_t>> expected;
      for (std::uint32_t i = 0; i < points.size(); ++i) {
        expected.push_back({core::squared_distance(points[i], q), i});
      }
      std::sort(expected.begin(), expected.end());
      expected.resize(std::min(k, expected.size()));
      index.nearest_k(q, k, found);
      ASSERT_EQ(found, expected) << "n " << n << ", k " << k;
    }
  }
  index.nearest_k({5, 5}, 0, found);
  EXPECT_TRUE(found.empty());
}

TEST(PointIndex, ClearEmpties) {
  PointIndex index(10, 10);
  index.insert({1, 1});
  index.clear();
  EXPECT_EQ(index.size(), 0u);
  index.insert({5, 5});
  EXPECT_EQ(index.nearest({0, 0}), 0u);
}

}  // namespace
}  // namespace cganrrt::planner
