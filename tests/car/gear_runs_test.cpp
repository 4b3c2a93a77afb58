// A dense car path split at its changes of gear: every pose in exactly one run, in order, the
// cusps shared, and jogs shorter than the threshold joined to a neighbour.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "cganrrt/planner/state_space.hpp"

namespace cganrrt::planner {
namespace {

// Along +x from x = 0, each piece (length px, gear) in steps of at most 0.5 px; a reverse piece
// drives back along the line.
std::vector<DensePose> line(const std::vector<std::pair<double, int>>& pieces) {
  std::vector<DensePose> out{{{0.0, 0.0, 0.0}, pieces.front().second}};
  double x = 0.0;
  for (const auto& [length, gear] : pieces) {
    const int steps = static_cast<int>(std::ceil(length / 0.5));
    for (int k = 1; k <= steps; ++k) out.push_back({{x + gear * length * k / steps, 0.0}, gear});
    x += gear * length;
  }
  return out;
}

// The runs' points without the shared cusps: the dense path's points, in order.
core::Path rejoined(const std::vector<GearRun>& runs) {
  core::Path out;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    out.insert(out.end(), runs[i].points.begin() + (i > 0 ? 1 : 0), runs[i].points.end());
  }
  return out;
}

core::Path points_of(const std::vector<DensePose>& dense) {
  core::Path out;
  for (const DensePose& d : dense) out.push_back(d.pose.point());
  return out;
}

std::vector<int> gears(const std::vector<GearRun>& runs) {
  std::vector<int> out;
  for (const GearRun& r : runs) out.push_back(r.gear);
  return out;
}

TEST(GearRuns, SplitAtEveryChangeOfGearWithTheCuspsShared) {
  const std::vector<DensePose> dense = line({{10, 1}, {0.3, -1}, {5, 1}, {4, -1}});
  const std::vector<GearRun> runs = gear_runs(dense);
  EXPECT_EQ(gears(runs), (std::vector<int>{1, -1, 1, -1}));
  EXPECT_EQ(rejoined(runs), points_of(dense));
  const double lengths[] = {10, 0.3, 5, 4};
  for (std::size_t i = 0; i < runs.size(); ++i) {
    EXPECT_NEAR(runs[i].length, lengths[i], 1e-9) << "run " << i;
    if (i > 0) EXPECT_EQ(runs[i].points.front(), runs[i - 1].points.back()) << "cusp " << i;
  }
}

TEST(GearRuns, AJogShorterThanTheThresholdJoinsItsNeighbours) {
  const std::vector<DensePose> dense = line({{10, 1}, {0.3, -1}, {5, 1}, {4, -1}});
  const std::vector<GearRun> runs = gear_runs(dense, 0.5);
  // The 0.3 px reverse joins the forward run before it, and the forward run after it joins too.
  EXPECT_EQ(gears(runs), (std::vector<int>{1, -1}));
  EXPECT_NEAR(runs[0].length, 15.3, 1e-9);
  EXPECT_NEAR(runs[1].length, 4, 1e-9);
  EXPECT_EQ(rejoined(runs), points_of(dense));
}

TEST(GearRuns, AShortFirstRunJoinsTheNext) {
  const std::vector<DensePose> dense = line({{0.2, -1}, {10, 1}});
  ASSERT_EQ(gear_runs(dense).size(), 2u);
  const std::vector<GearRun> runs = gear_runs(dense, 0.5);
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].gear, 1);
  EXPECT_NEAR(runs[0].length, 10.2, 1e-9);
  EXPECT_EQ(rejoined(runs), points_of(dense));
}

TEST(GearRuns, OneGearIsOneRunAndNoPathNone) {
  EXPECT_EQ(gear_runs(line({{6, 1}}), 0.5).size(), 1u);
  EXPECT_TRUE(gear_runs({}).empty());
}

}  // namespace
}  // namespace cganrrt::planner
