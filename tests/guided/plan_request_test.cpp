#include "cganrrt/guided/plan_request.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <string>

#include "cganrrt/core/enum.hpp"
#include "cganrrt/core/error.hpp"
#include "cganrrt/core/rng.hpp"
#include "cganrrt/guided/field_names.hpp"
#include "cganrrt/planner/path_check.hpp"
#include "support/ascii_map.hpp"
#include "support/brute_force.hpp"
#include "support/guided_run_check.hpp"

namespace cganrrt::guided {
namespace {

PlanRequest request_for(const testing::AsciiMap& m, PlannerKind kind) {
  PlanRequest r;
  r.map = "fixture";
  r.planner = kind;
  r.start = {m.start.x, m.start.y};
  r.goal = {m.goal.x, m.goal.y};
  r.iterations = 3000;
  return r;
}

// The message of the InputError that `f` throws, or "" when it throws none.
template <class F>
std::string input_error(F&& f) {
  try {
    f();
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(FieldNames, EachFrontEndNamesAFieldAsItsUserTypesIt) {
  const std::string m =
      "vehicle.turning_radius: 500 px is too large; lower vehicle.robot_radius. Or raise "
      "iterations, time_limit... (try vehicle.motion reeds-shepp)";
  EXPECT_EQ(name_fields(m, FieldNaming::kCommandLine),
            "--turning-radius: 500 px is too large; lower --robot-radius. Or raise --iterations, "
            "--time-limit... (try --vehicle reeds-shepp)");
  EXPECT_EQ(name_fields(m, FieldNaming::kPython),
            "turning_radius: 500 px is too large; lower robot_radius. Or raise iterations, "
            "time_limit... (try vehicle reeds-shepp)");
  EXPECT_EQ(name_fields(m, FieldNaming::kKeyPath), m);
  // A one-word key is a field only where the message opens with it; elsewhere it is prose.
  EXPECT_EQ(name_fields("samples: expected a number >= 1, got 0", FieldNaming::kCommandLine),
            "--samples: expected a number >= 1, got 0");
  EXPECT_EQ(name_fields("the samples of a seed . .. -", FieldNaming::kCommandLine),
            "the samples of a seed . .. -");
  // A field the front end does not offer keeps its key path.
  EXPECT_EQ(name_fields("config.step_size: expected a number > 0", FieldNaming::kCommandLine),
            "config.step_size: expected a number > 0");
  EXPECT_EQ(name_fields("model_view_mode: x", FieldNaming::kPython), "model_view_mode: x");
}

TEST(PlanRequest, ExactPlannerIsTheBruteForceOptimumOnEveryFixture) {
  for (const auto& m : {testing::fixture_empty(), testing::fixture_single_wall(),
                        testing::fixture_narrow_passage(), testing::fixture_bugtrap()}) {
    const PlanReport report = plan(request_for(m, PlannerKind::kExact), m.map);
    ASSERT_TRUE(report.solved());
    EXPECT_NEAR(report.result.length, testing::brute_force_length(m.map, m.start, m.goal), 1e-9);
    EXPECT_TRUE(m.map.path_free(report.result.points()));
    EXPECT_NEAR(core::path_length(report.result.points()), report.result.length, 1e-9);
    EXPECT_TRUE(report.tree_edges.empty());
  }
}

TEST(PlanRequest, ExactPlannerIsTheBruteForceOptimumOnRandomMaps) {
  core::Rng rng(11);
  int tried = 0;
  for (int trial = 0; trial < 300 && tried < 40; ++trial) {
    core::OccupancyGrid map(10, 9);
    for (int y = 0; y < map.height(); ++y) {
      for (int x = 0; x < map.width(); ++x) map.set_occupied(x, y, rng.uniform() < 0.25);
    }
    map.update_clearance();
    const core::Point2 s{0.5 + static_cast<double>(rng.below(10)),
                         0.5 + static_cast<double>(rng.below(9))};
    const core::Point2 g{0.5 + static_cast<double>(rng.below(10)),
                         0.5 + static_cast<double>(rng.below(9))};
    if (!map.point_free(s) || !map.point_free(g) || s == g) continue;
    const double expected = testing::brute_force_length(map, s, g);
    if (!std::isfinite(expected)) continue;
    ++tried;
    PlanRequest r;
    r.map = "random";
    r.planner = PlannerKind::kExact;
    r.start = {s.x, s.y};
    r.goal = {g.x, g.y};
    const PlanReport report = plan(r, map);
    ASSERT_TRUE(report.solved()) << "trial " << trial;
    EXPECT_NEAR(report.result.length, expected, 1e-9) << "trial " << trial;
  }
  EXPECT_GE(tried, 40);
}

TEST(PlanRequest, SameSeedSameTreeAndTheReportHoldsTheRun) {
  const auto m = testing::fixture_single_wall();
  PlanRequest r = request_for(m, PlannerKind::kRrtStar);
  r.seed = 5;
  PlanOutputs outputs;
  outputs.tree_edges = true;
  const PlanReport a = plan(r, m.map, nullptr, outputs);
  const PlanReport b = plan(r, m.map, nullptr, outputs);
  ASSERT_TRUE(a.solved());
  EXPECT_EQ(a.result.path.size(), b.result.path.size());
  EXPECT_EQ(a.result.length, b.result.length);
  EXPECT_EQ(a.result.nodes, a.tree_edges.size() + 1);
  EXPECT_GE(a.result.length, a.optimum.length - 1e-9);
  const nlohmann::json j = nlohmann::json::parse(a.to_json());
  EXPECT_EQ(j["status"], "solved");
  EXPECT_EQ(j["planner"], "rrtstar");
  EXPECT_EQ(j["seed"], 5);
  EXPECT_EQ(j["request"]["iterations"], 3000);
  EXPECT_DOUBLE_EQ(j["optimal_length"].get<double>(), a.optimum.length);
  EXPECT_FALSE(j.contains("guidance"));  // an unguided run has no region keys
}

TEST(PlanRequest, StopWithinStopsAtThePercentage) {
  const auto m = testing::fixture_single_wall();
  PlanRequest r = request_for(m, PlannerKind::kRrtStar);
  r.iterations = 200000;
  r.stop_within = 5.0;
  const PlanReport report = plan(r, m.map);
  ASSERT_TRUE(report.solved());
  EXPECT_LE(report.result.length, 1.05 * report.optimum.length + 1e-9);
  EXPECT_LT(report.result.iterations, 200000u);
}

TEST(PlanRequest, TheLibraryOwnsEveryRangeAndItsWords) {
  const auto m = testing::fixture_single_wall();
  const auto message = [&](auto&& edit) {
    PlanRequest r = request_for(m, PlannerKind::kRrtStar);
    edit(r);
    return input_error([&] { plan(r, m.map); });
  };
  EXPECT_EQ(message([](PlanRequest& r) { r.iterations = 0; }),
            "iterations: expected a number >= 1, got 0");
  EXPECT_EQ(message([](PlanRequest& r) { r.time_limit = -1; }),
            "time_limit: expected a number > 0, got -1");
  EXPECT_EQ(message([](PlanRequest& r) { r.guidance.share = 1.5; }),
            "guidance_share: expected a number in [0, 1], got 1.5");
  EXPECT_EQ(message([](PlanRequest& r) { r.stop_within = -2; }),
            "stop_within: expected a number >= 0, got -2");
  EXPECT_EQ(message([](PlanRequest& r) { r.guidance.region_threshold = 1.0; }),
            "region_threshold: expected a number in [0.01, 0.99], got 1");
  EXPECT_EQ(message([](PlanRequest& r) { r.tree.step_size = 0; }),
            "config.step_size: expected a number > 0, got 0");
  EXPECT_NE(message([](PlanRequest& r) {
              r.start = {1, NAN};
            }).find("start: expected x,y"),
            std::string::npos);
  EXPECT_NE(message([](PlanRequest& r) {
              r.goal = {1, 2, 3, 4};
            }).find("goal: expected x,y"),
            std::string::npos);
  EXPECT_NE(message([](PlanRequest& r) {
              r.start = {100, 1};
            }).find("outside the 16x8 map"),
            std::string::npos);
  EXPECT_NE(message([](PlanRequest& r) { r.goal = r.start; }).find("the same point"),
            std::string::npos);
  EXPECT_NE(message([](PlanRequest& r) {
              r.frame = Frame::kWorld;
            }).find("the world frame needs a ROS map_server YAML"),
            std::string::npos);
  EXPECT_NE(message([](PlanRequest& r) {
              r.planner = PlannerKind::kCganRrtStar;
              r.guidance.file = "region.png";
            }).find("two guidance sources"),
            std::string::npos);
  EXPECT_NE(message([](PlanRequest& r) {
              r.guidance.samples = 1;
              r.guidance.mirrored_samples = true;
            }).find("mirrored_samples: needs samples > 1"),
            std::string::npos);
}

TEST(PlanRequest, AWalledInGoalNamesBothPoints) {
  const auto m = testing::fixture_enclosed_goal();
  const std::string e = input_error([&] { plan(request_for(m, PlannerKind::kRrt), m.map); });
  EXPECT_NE(e.find("cannot be reached from the start"), std::string::npos) << e;
  EXPECT_NE(e.find("the goal " + std::to_string(static_cast<int>(m.goal.x))), std::string::npos)
      << e;
}

TEST(PlanRequest, ExactPlannerOverItsBudgetIsATimeoutWithAWarning) {
  const auto m = testing::fixture_bugtrap();
  PlanRequest r = request_for(m, PlannerKind::kExact);
  r.optimum_time_limit = 1e-12;
  const PlanReport report = plan(r, m.map);
  EXPECT_EQ(report.result.status, planner::PlanStatus::kTimeout);
  ASSERT_EQ(report.warnings.size(), 1u);
  EXPECT_NE(report.warnings[0].find("optimum_time_limit"), std::string::npos);
}

}  // namespace
}  // namespace cganrrt::guided

namespace cganrrt::guided {
namespace {

PlanRequest car_request(PlannerKind kind) {
  PlanRequest r;
  r.map = "two rooms";
  r.planner = kind;
  r.vehicle.kind = planner::VehicleKind::kReedsShepp;
  r.vehicle.turning_radius = 8;
  r.vehicle.robot_radius = 1.5;
  r.start = {10.5, 50.5, 0};
  r.goal = {60.5, 10.5, 90};
  r.iterations = 3000;
  return r;
}

core::OccupancyGrid two_rooms() {
  core::OccupancyGrid map(80, 60);
  map.fill_rect(30, 0, 34, 40, true);
  map.update_clearance();
  return map;
}

std::string check_car_report(const PlanReport& report, const core::OccupancyGrid& map) {
  const planner::Vehicle& v = report.request.vehicle;
  const planner::ClearanceField clearance(map);
  return planner::check_car_path(report.dense_path(0.05), clearance, v, report.problem.start,
                                 report.problem.goal, 0.05 + 1e-9);
}

TEST(PlanRequest, ACarGuidedByItsHeadingAwareCorridorSamplesInsideIt) {
  const core::OccupancyGrid map = two_rooms();
  PlanRequest r = car_request(PlannerKind::kCorridorSe2RrtStar);
  const PlanReport report = plan(r, map);
  ASSERT_TRUE(report.region.has_value());
  // The guidance really happened: a region with headings, sampled from the first iteration,
  // holding most of the planned path; with an empty region in its place the check fails.
  EXPECT_EQ(report.region->heading_bins, 72);
  EXPECT_GT(report.region_px(), 50u);
  EXPECT_TRUE(testing::guided_along_its_path(report, map, 0.7));
  testing::EmptySource empty;
  EXPECT_FALSE(testing::guided_along_its_path(plan(r, map, &empty), map, 0.7));
  // The point robot has no heading-aware corridor.
  r.vehicle.kind = planner::VehicleKind::kHolonomic;
  r.start.pop_back();
  r.goal.pop_back();
  EXPECT_NE(input_error([&] { plan(r, map); }).find("the heading-aware corridor needs a car"),
            std::string::npos);
}

TEST(PlanRequest, AHybridAStarPlanIsOneValidPathWithItsSearchReported) {
  const core::OccupancyGrid map = two_rooms();
  const PlanReport report = plan(car_request(PlannerKind::kHybridAStar), map);
  ASSERT_TRUE(report.solved());
  EXPECT_EQ(check_car_report(report, map), "");
  ASSERT_TRUE(report.result.search.has_value());
  EXPECT_EQ(report.result.search->expansions, report.result.iterations);
  EXPECT_TRUE(report.result.improvements.empty());
  EXPECT_FALSE(report.region.has_value());
  const nlohmann::json j = nlohmann::json::parse(report.to_json());
  EXPECT_EQ(j["planner"], "hybrid-astar");
  EXPECT_EQ(j["search"]["expansions"], report.result.iterations);
  EXPECT_GT(j["search"]["primitive_length"].get<double>(), 0.0);
}

TEST(PlanRequest, HybridAStarRrtStarStartsAtTheSearchsPathAndImprovesIt) {
  const core::OccupancyGrid map = two_rooms();
  const PlanReport search = plan(car_request(PlannerKind::kHybridAStar), map);
  PlanRequest r = car_request(PlannerKind::kHybridAStarRrtStar);
  r.iterations = 20000;
  const PlanReport anytime = plan(r, map);
  ASSERT_TRUE(search.solved());
  ASSERT_TRUE(anytime.solved());
  EXPECT_EQ(check_car_report(anytime, map), "");
  // The trace starts at the search's path, after the search's time, and only falls.
  ASSERT_TRUE(anytime.result.first_solution.has_value());
  EXPECT_NEAR(anytime.result.first_solution->length, search.result.length, 1e-9);
  EXPECT_GE(anytime.result.first_solution->time_s, anytime.result.search->search_s);
  double last = anytime.result.first_solution->length;
  for (const planner::Milestone& m : anytime.result.improvements) {
    EXPECT_LT(m.length, last);
    last = m.length;
  }
  EXPECT_NEAR(anytime.result.length, last, 1e-9);
  EXPECT_LT(anytime.result.length, search.result.length);  // RRT* found a shorter way
  EXPECT_EQ(anytime.result.search->expansions, search.result.search->expansions);
}

TEST(PlanRequest, HybridAStarNeedsACar) {
  const core::OccupancyGrid map = two_rooms();
  PlanRequest r = car_request(PlannerKind::kHybridAStarRrtStar);
  r.vehicle.kind = planner::VehicleKind::kHolonomic;
  r.start.pop_back();
  r.goal.pop_back();
  EXPECT_NE(input_error([&] { plan(r, map); }).find("the Hybrid-A* search plans for a car"),
            std::string::npos);
}

TEST(PlanRequest, ACarTurnsOnTheSpotButTheSamePoseIsNothingToPlan) {
  const core::OccupancyGrid map = two_rooms();
  for (const PlannerKind kind :
       {PlannerKind::kHybridAStar, PlannerKind::kHybridAStarRrtStar, PlannerKind::kRrtStar}) {
    PlanRequest r = car_request(kind);
    r.goal = {r.start[0], r.start[1], 180};
    const PlanReport report = plan(r, map);
    ASSERT_TRUE(report.solved()) << core::enum_name(kind);
    EXPECT_EQ(check_car_report(report, map), "") << core::enum_name(kind);
    EXPECT_GT(report.result.length, 8.0);  // a turn round needs room, not nothing
    r.goal[2] = r.start[2] + 360;
    EXPECT_NE(input_error([&] { plan(r, map); }).find("start and goal are the same pose"),
              std::string::npos);
  }
}

TEST(PlanRequest, AGapNarrowerThanTheFootprintIsRefusedBeforePlanning) {
  core::OccupancyGrid map(80, 60);
  map.fill_rect(30, 0, 34, 60, true);
  map.fill_rect(30, 28, 34, 30, false);  // 2 px: a point passes, a disc of radius 1.5 does not
  map.update_clearance();
  for (const PlannerKind kind :
       {PlannerKind::kHybridAStar, PlannerKind::kHybridAStarRrtStar, PlannerKind::kRrtStar}) {
    EXPECT_NE(input_error([&] {
                plan(car_request(kind), map);
              }).find("no way as wide as the car's footprint (a disc of radius 1.5 px)"),
              std::string::npos)
        << core::enum_name(kind);
  }
  // A 4 px gap lets it through.
  map.fill_rect(30, 27, 34, 31, false);
  map.update_clearance();
  EXPECT_TRUE(plan(car_request(PlannerKind::kHybridAStar), map).solved());
}

}  // namespace
}  // namespace cganrrt::guided
