#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <string>
#include <thread>

#include "cganrrt/core/error.hpp"
#include "cganrrt/guided/guided_planner.hpp"
#include "support/ascii_map.hpp"

namespace cganrrt::guided {
namespace {

// A region source for tests: a fixed box of the map, made in `delay`, recording its threads.
class BoxSource final : public RegionSource {
 public:
  BoxSource(int x0, int y0, int x1, int y1, std::chrono::milliseconds delay = {})
      : x0_(x0), y0_(y0), x1_(x1), y1_(y1), delay_(delay) {}
  Region region(const core::OccupancyGrid& map, const planner::Problem&) override {
    const auto t0 = std::chrono::steady_clock::now();
    std::this_thread::sleep_for(delay_);
    region_thread = std::this_thread::get_id();
    Region r;
    r.weight = core::Grid<float>(map.width(), map.height(), 0.0f);
    for (int y = y0_; y < y1_; ++y) {
      for (int x = x0_; x < x1_; ++x) {
        if (!map.occupied(x, y)) r.weight(x, y) = 1.0f;
      }
    }
    if (heading_bin >= 0) {  // every pixel of the box holds that one heading bin of 8
      r.heading_bins = 8;
      r.heading_weight.assign(r.weight.size() * 8, 0.0f);
      for (std::size_t i = 0; i < r.weight.size(); ++i) {
        if (r.weight.cells()[i] > 0) r.heading_weight[i * 8 + heading_bin] = 1.0f;
      }
    }
    r.guidance_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++calls;
    return r;
  }
  void prepare_thread() override {
    prepared_thread = std::this_thread::get_id();
    ++prepared;
  }
  std::string describe() const override { return "box"; }

  std::atomic<int> calls{0};
  std::atomic<int> prepared{0};
  int heading_bin = -1;  // >= 0: the region's headings are that bin alone
  std::thread::id region_thread;
  std::thread::id prepared_thread;

 private:
  int x0_, y0_, x1_, y1_;
  std::chrono::milliseconds delay_;
};

GuidedConfig config_with(double share, InferenceMode mode, double step = 6.0) {
  GuidedConfig c;
  c.planner.connection = planner::Connection::kRrt;
  c.planner.step_size = step;
  c.sampling.heatmap_share = share;
  c.inference = mode;
  return c;
}

// On an empty map with a step longer than the map every sample becomes a node where it was
// drawn, so the share of nodes inside the box measures the share of samples drawn there.
TEST(GuidedPlanner, TheGuidedShareOfSamplesLandsInTheRegion) {
  const core::OccupancyGrid map(100, 100);
  const planner::Problem problem{{5.5, 5.5}, {94.5, 94.5}};
  for (const double share : {0.0, 0.3, 0.5, 0.9}) {
    BoxSource box(60, 0, 80, 20);  // 4% of the map, away from start and goal
    GuidedPlanner guided(config_with(share, InferenceMode::kBefore, 1000.0), &box);
    core::Rng rng(7);
    const GuidedRun run = guided.plan(map, problem, planner::iterations(20000), 30.0, rng);
    ASSERT_TRUE(run.region);
    EXPECT_FALSE(run.region_empty);
    EXPECT_EQ(run.guided_from_iteration, 1u);
    std::size_t inside = 0;
    const planner::Tree& tree = guided.last_planner().tree();
    for (std::size_t i = 1; i < tree.size(); ++i) {  // node 0 is the start
      const core::Point2 p = tree.point(static_cast<planner::NodeId>(i));
      inside += p.x >= 60 && p.x < 80 && p.y < 20;
    }
    const double n = static_cast<double>(tree.size() - 1);
    const double expected = share + (1 - share) * 0.04;
    const double sigma = std::sqrt(expected * (1 - expected) / n);
    EXPECT_NEAR(static_cast<double>(inside) / n, expected, 4 * sigma + 1e-3) << "share " << share;
  }
}

TEST(GuidedPlanner, PredictFirstAddsTheRegionTimeToEveryTime) {
  const auto f = testing::fixture_single_wall();
  BoxSource box(0, 0, 16, 8, std::chrono::milliseconds(40));
  GuidedPlanner guided(config_with(0.5, InferenceMode::kBefore), &box);
  core::Rng rng(3);
  const GuidedRun run = guided.plan(f.map, {f.start, f.goal}, planner::iterations(3000), 30.0, rng);
  ASSERT_EQ(run.result.status, planner::PlanStatus::kSolved);
  const double g = run.region->guidance_s;
  EXPECT_GE(g, 0.04);
  EXPECT_GE(run.result.time_s, g);
  EXPECT_GE(run.result.first_solution->time_s, g);
  for (const auto& m : run.result.improvements) EXPECT_GE(m.time_s, g);
  EXPECT_EQ(run.guided_from_iteration, 1u);
  EXPECT_EQ(box.region_thread, std::this_thread::get_id());
  EXPECT_EQ(box.prepared.load(), 0);
}

TEST(GuidedPlanner, PredictFirstIsRepeatable) {
  const auto f = testing::fixture_bugtrap();
  BoxSource box(0, 0, 18, 8);
  GuidedPlanner guided(config_with(0.5, InferenceMode::kBefore), &box);
  core::Rng a(11);
  core::Rng b(11);
  const GuidedRun r1 = guided.plan(f.map, {f.start, f.goal}, planner::iterations(2000), 30.0, a);
  const GuidedRun r2 = guided.plan(f.map, {f.start, f.goal}, planner::iterations(2000), 30.0, b);
  EXPECT_EQ(r1.result.path, r2.result.path);
  EXPECT_EQ(r1.result.nodes, r2.result.nodes);
}

TEST(GuidedPlanner, OverlappedRunsStartUnguidedAndSwitchOnTheWorker) {
  const core::OccupancyGrid map(200, 200);
  const planner::Problem problem{{5.5, 5.5}, {194.5, 194.5}};
  BoxSource box(0, 0, 200, 200, std::chrono::milliseconds(30));
  GuidedPlanner guided(config_with(0.5, InferenceMode::kOverlap), &box);
  EXPECT_EQ(box.prepared.load(), 1);  // once, when the worker is made
  for (int run_index = 0; run_index < 2; ++run_index) {
    core::Rng rng(5);
    const GuidedRun run = guided.plan(map, problem, planner::seconds(0.3), 30.0, rng);
    ASSERT_TRUE(run.region);
    EXPECT_GT(run.guided_from_iteration, 1u);  // the planner ran before the region was ready
    EXPECT_LT(run.guided_from_iteration, run.result.iterations);
    EXPECT_NE(box.region_thread, std::this_thread::get_id());
    EXPECT_EQ(box.region_thread, box.prepared_thread);
  }
  EXPECT_EQ(box.prepared.load(), 1);
  EXPECT_EQ(box.calls.load(), 2);
}

TEST(GuidedPlanner, ACarTakesTheRegionsHeadingsPredictingFirstAndOverlapped) {
  const core::OccupancyGrid map(200, 200);
  const planner::Problem problem{{20.5, 20.5, 0.0}, {180.5, 180.5, 1.5}};
  for (const InferenceMode mode : {InferenceMode::kBefore, InferenceMode::kOverlap}) {
    BoxSource box(0, 0, 200, 200, std::chrono::milliseconds(30));
    GuidedConfig config = config_with(0.5, mode);
    config.vehicle.kind = planner::VehicleKind::kReedsShepp;
    GuidedPlanner guided(config, &box);
    core::Rng rng(4);
    const GuidedRun run = guided.plan(map, problem, planner::seconds(0.3), 30.0, rng);
    ASSERT_TRUE(run.region);
    EXPECT_TRUE(run.region_headings) << static_cast<int>(mode);
    if (mode == InferenceMode::kOverlap) {
      EXPECT_GT(run.guided_from_iteration, 1u);  // the car started on uniform draws
    }
    // The point robot has no headings to take.
    GuidedPlanner point(config_with(0.5, mode), &box);
    EXPECT_FALSE(point.plan(map, problem, planner::seconds(0.1), 30.0, rng).region_headings);
  }
}

// The search alone takes the region first (its heuristic weighed up outside it, the car bench's
// cgan-hybrid-astar) and counts the region's time in the run's; without a source it is the plain
// search.
TEST(GuidedPlanner, TheSearchAloneTakesTheRegionFirstAndItsTime) {
  const core::OccupancyGrid map(120, 80);
  const planner::Problem problem{{15.5, 40.5, 0.0}, {105.5, 40.5, 0.0}};
  BoxSource box(0, 0, 120, 80, std::chrono::milliseconds(30));
  GuidedConfig config = guided_config(PlannerKind::kCganHybridAStar);
  config.vehicle.kind = planner::VehicleKind::kReedsShepp;
  config.inference = InferenceMode::kOverlap;  // the search has nothing to overlap with
  GuidedPlanner guided(config, &box);
  core::Rng rng(1);
  const GuidedRun run = guided.plan(map, problem, planner::seconds(5.0), 30.0, rng);
  ASSERT_TRUE(run.region);
  EXPECT_EQ(box.calls, 1);
  EXPECT_EQ(run.guided_from_iteration, 1u);
  ASSERT_EQ(run.result.status, planner::PlanStatus::kSolved);
  ASSERT_TRUE(run.result.search);
  EXPECT_GE(run.result.time_s, run.region->guidance_s + run.result.search->search_s);
  EXPECT_GE(run.region->guidance_s, 0.03);
  EXPECT_FALSE(guided.grew_tree());
  GuidedPlanner plain(config, nullptr);
  const GuidedRun unguided = plain.plan(map, problem, planner::seconds(5.0), 30.0, rng);
  EXPECT_FALSE(unguided.region);
  EXPECT_EQ(unguided.result.status, planner::PlanStatus::kSolved);
  EXPECT_LT(unguided.result.time_s, run.result.time_s);
}

// A region with headings weighs the search's heuristic by them too with --region-headings own,
// and not with flow.
TEST(GuidedPlanner, TheSearchTakesTheRegionsOwnHeadings) {
  const core::OccupancyGrid map(120, 80);
  const planner::Problem problem{{15.5, 40.5, 0.0}, {105.5, 40.5, 0.0}};
  BoxSource box(0, 0, 120, 80);
  box.heading_bin = 0;
  for (const RegionHeadings headings : {RegionHeadings::kOwn, RegionHeadings::kFlow}) {
    GuidedConfig config = guided_config(PlannerKind::kCganHybridAStar);
    config.vehicle.kind = planner::VehicleKind::kReedsShepp;
    config.headings = headings;
    GuidedPlanner guided(config, &box);
    core::Rng rng(1);
    const GuidedRun run = guided.plan(map, problem, planner::seconds(5.0), 30.0, rng);
    ASSERT_EQ(run.result.status, planner::PlanStatus::kSolved);
    EXPECT_EQ(run.region_headings, headings == RegionHeadings::kOwn);
  }
}

TEST(GuidedPlanner, AnEmptyRegionFallsBackToUniformSampling) {
  const auto f = testing::fixture_single_wall();
  BoxSource nothing(0, 0, 0, 0);
  GuidedPlanner guided(config_with(0.5, InferenceMode::kBefore), &nothing);
  core::Rng rng(2);
  const GuidedRun run = guided.plan(f.map, {f.start, f.goal}, planner::iterations(3000), 30.0, rng);
  EXPECT_TRUE(run.region_empty);
  EXPECT_EQ(run.guided_from_iteration, 0u);
  EXPECT_EQ(run.result.status, planner::PlanStatus::kSolved);
}

TEST(GuidedPlanner, WithoutASourceItIsThePlainPlanner) {
  const auto f = testing::fixture_narrow_passage();
  GuidedPlanner guided(config_with(0.5, InferenceMode::kOverlap), nullptr);
  core::Rng a(9);
  const GuidedRun run = guided.plan(f.map, {f.start, f.goal}, planner::iterations(3000), 30.0, a);
  EXPECT_FALSE(run.region);
  planner::TreePlanner plain(f.map, config_with(0.5, InferenceMode::kBefore).planner);
  planner::UniformSampler uniform(f.map);
  core::Rng b(9);
  const planner::PlanResult direct = plain.solve(
      {f.start, f.goal}, uniform, b, planner::iterations(3000) | planner::seconds(30.0));
  EXPECT_EQ(run.result.path, direct.path);
}

// Each planner's spec says what its name says, and every name parses back to its planner.
TEST(PlannerSpecs, ReadAsTheirNames) {
  for (const PlannerEntry& e : kPlanners) {
    const std::string name(e.name);
    const auto has = [&](const char* part) { return name.find(part) != std::string::npos; };
    const PlannerSpec& s = e.spec;
    EXPECT_EQ(parse_planner_kind(name), e.kind);
    EXPECT_EQ(&spec_of(e.kind), &e.spec);
    EXPECT_EQ(s.exact, name == "exact") << name;
    EXPECT_EQ(s.informed, has("informed")) << name;
    const bool search = has("hybrid-astar");
    EXPECT_EQ(s.search, !search          ? SearchStage::kNone
                        : has("rrtstar") ? SearchStage::kThenRefine
                                         : SearchStage::kOnly)
        << name;
    EXPECT_EQ(s.guidance, has("corridor-se2") ? GuidanceKind::kCorridorSe2
                          : has("corridor")   ? GuidanceKind::kCorridor
                          : has("cgan")       ? GuidanceKind::kCgan
                                              : GuidanceKind::kNone)
        << name;
    if (!s.exact && s.search != SearchStage::kOnly) {
      const bool rrt = name.size() >= 3 && name.compare(name.size() - 3, 3, "rrt") == 0;
      EXPECT_EQ(s.connection, rrt ? planner::Connection::kRrt : planner::Connection::kRrtStar)
          << name;
    }
  }
  EXPECT_THROW(parse_planner_kind("informed-rrt"), core::InputError);
}

}  // namespace
}  // namespace cganrrt::guided
