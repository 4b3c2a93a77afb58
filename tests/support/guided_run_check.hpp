#pragma once

// Checks that a guided car run really was guided: what a test of guidance asserts so that its
// subject cannot silently not happen, and a region source whose region is empty to prove that the
// check fails without guidance.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cganrrt/guided/plan_request.hpp"

namespace cganrrt::testing {

// Whether a car run was guided by a region of its own: a region of some pixels but less than half
// the free space, sampled from the first iteration, that holds at least `share` of the car's
// dense path (poses every 0.5 px of arc).
inline ::testing::AssertionResult guided_along_its_path(const guided::PlanReport& report,
                                                        const core::OccupancyGrid& map,
                                                        double share) {
  if (!report.solved()) return ::testing::AssertionFailure() << "the car found no path";
  if (!report.region || report.region_empty) {
    return ::testing::AssertionFailure() << "no region: the run sampled uniformly";
  }
  const std::size_t free = map.free_cell_count();
  if (report.region_px() == 0 || report.region_px() * 2 > free) {
    return ::testing::AssertionFailure()
           << "a region of " << report.region_px() << " px of " << free << " free px";
  }
  if (report.guided_from_iteration != 1) {
    return ::testing::AssertionFailure()
           << "guided from iteration " << report.guided_from_iteration;
  }
  const std::vector<planner::DensePose> dense = report.dense_path(0.5);
  std::size_t inside = 0;
  for (const planner::DensePose& d : dense) {
    inside += report.region->weight(static_cast<int>(d.pose.x), static_cast<int>(d.pose.y)) > 0;
  }
  if (static_cast<double>(inside) < share * static_cast<double>(dense.size())) {
    return ::testing::AssertionFailure()
           << inside << " of the path's " << dense.size() << " poses in the region";
  }
  return ::testing::AssertionSuccess();
}

// A source whose region is empty: what the check above must catch.
class EmptySource final : public guided::RegionSource {
 public:
  guided::Region region(const core::OccupancyGrid& map, const planner::Problem&) override {
    guided::Region r;
    r.weight = core::Grid<float>(map.width(), map.height(), 0.0f);
    return r;
  }
  std::string describe() const override { return "empty"; }
};

}  // namespace cganrrt::testing
