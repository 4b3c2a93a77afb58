#pragma once

#include <array>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <utility>

#include "cganrrt/guided/region.hpp"
#include "cganrrt/planner/hybrid_astar.hpp"
#include "cganrrt/planner/sampler.hpp"
#include "cganrrt/planner/termination.hpp"
#include "cganrrt/planner/tree_planner.hpp"

namespace cganrrt::guided {

// Where a planner's guidance comes from (kNone: uniform, or a region the caller brings).
enum class GuidanceKind { kNone, kCgan, kCorridor, kCorridorSe2 };
constexpr std::array<std::pair<GuidanceKind, std::string_view>, 4> enum_names(GuidanceKind) {
  return {{{GuidanceKind::kNone, "none"},
           {GuidanceKind::kCgan, "cgan"},
           {GuidanceKind::kCorridor, "corridor"},
           {GuidanceKind::kCorridorSe2, "corridor-se2"}}};
}
// Whether a car's run starts with the Hybrid-A* search: not at all, the search alone, or the
// search's path as the tree's first solution, which the car's RRT* then improves.
enum class SearchStage { kNone, kOnly, kThenRefine };
constexpr std::array<std::pair<SearchStage, std::string_view>, 3> enum_names(SearchStage) {
  return {{{SearchStage::kNone, "none"},
           {SearchStage::kOnly, "only"},
           {SearchStage::kThenRefine, "then-refine"}}};
}

// What a planner is: the tree's connection, an informed sampler or not, where its guidance comes
// from and a car's search stage; or the exact any-angle optimum (planner::shortest_path), which
// grows no tree.
struct PlannerSpec {
  planner::Connection connection = planner::Connection::kRrtStar;
  bool informed = false;
  GuidanceKind guidance = GuidanceKind::kNone;
  SearchStage search = SearchStage::kNone;
  bool exact = false;
};

// The planners by name (PlannerKind is the name), each with its spec: kPlanners is the one table.
enum class PlannerKind {
  kRrt,
  kRrtStar,
  kInformedRrtStar,
  kCganRrt,
  kCganRrtStar,
  kCganInformedRrtStar,
  kCorridorRrt,
  kCorridorRrtStar,
  kCorridorInformedRrtStar,
  kCorridorSe2Rrt,  // a car's heading-aware corridor (CorridorSe2Source)
  kCorridorSe2RrtStar,
  kCorridorSe2InformedRrtStar,
  kExact,                // the exact any-angle optimum itself, no tree
  kHybridAStar,          // a car's Hybrid-A* search (planner::HybridAStar), no tree
  kHybridAStarRrtStar,   // the search's path, then the car's RRT* improving it (anytime)
  kCganHybridAStar,      // the search, its heuristic weighed up outside the CGAN's region
  kCorridorHybridAStar,  // the same with the 2-D corridor's region
};
struct PlannerEntry {
  PlannerKind kind;
  std::string_view name;
  PlannerSpec spec;
};
namespace detail {
constexpr PlannerSpec tree(planner::Connection c, bool informed, GuidanceKind g) {
  return {c, informed, g, SearchStage::kNone, false};
}
constexpr auto kRrt = planner::Connection::kRrt;
constexpr auto kStar = planner::Connection::kRrtStar;
}  // namespace detail
inline constexpr std::array<PlannerEntry, 17> kPlanners{{
    {PlannerKind::kRrt, "rrt", detail::tree(detail::kRrt, false, GuidanceKind::kNone)},
    {PlannerKind::kRrtStar, "rrtstar", detail::tree(detail::kStar, false, GuidanceKind::kNone)},
    {PlannerKind::kInformedRrtStar, "informed-rrtstar",
     detail::tree(detail::kStar, true, GuidanceKind::kNone)},
    {PlannerKind::kCganRrt, "cgan-rrt", detail::tree(detail::kRrt, false, GuidanceKind::kCgan)},
    {PlannerKind::kCganRrtStar, "cgan-rrtstar",
     detail::tree(detail::kStar, false, GuidanceKind::kCgan)},
    {PlannerKind::kCganInformedRrtStar, "cgan-informed-rrtstar",
     detail::tree(detail::kStar, true, GuidanceKind::kCgan)},
    {PlannerKind::kCorridorRrt, "corridor-rrt",
     detail::tree(detail::kRrt, false, GuidanceKind::kCorridor)},
    {PlannerKind::kCorridorRrtStar, "corridor-rrtstar",
     detail::tree(detail::kStar, false, GuidanceKind::kCorridor)},
    {PlannerKind::kCorridorInformedRrtStar, "corridor-informed-rrtstar",
     detail::tree(detail::kStar, true, GuidanceKind::kCorridor)},
    {PlannerKind::kCorridorSe2Rrt, "corridor-se2-rrt",
     detail::tree(detail::kRrt, false, GuidanceKind::kCorridorSe2)},
    {PlannerKind::kCorridorSe2RrtStar, "corridor-se2-rrtstar",
     detail::tree(detail::kStar, false, GuidanceKind::kCorridorSe2)},
    {PlannerKind::kCorridorSe2InformedRrtStar, "corridor-se2-informed-rrtstar",
     detail::tree(detail::kStar, true, GuidanceKind::kCorridorSe2)},
    {PlannerKind::kExact,
     "exact",
     {detail::kStar, false, GuidanceKind::kNone, SearchStage::kNone, true}},
    {PlannerKind::kHybridAStar,
     "hybrid-astar",
     {detail::kStar, false, GuidanceKind::kNone, SearchStage::kOnly, false}},
    {PlannerKind::kHybridAStarRrtStar,
     "hybrid-astar-rrtstar",
     {detail::kStar, false, GuidanceKind::kNone, SearchStage::kThenRefine, false}},
    {PlannerKind::kCganHybridAStar,
     "cgan-hybrid-astar",
     {detail::kStar, false, GuidanceKind::kCgan, SearchStage::kOnly, false}},
    {PlannerKind::kCorridorHybridAStar,
     "corridor-hybrid-astar",
     {detail::kStar, false, GuidanceKind::kCorridor, SearchStage::kOnly, false}},
}};
namespace detail {
template <std::size_t... I>
constexpr std::array<std::pair<PlannerKind, std::string_view>, sizeof...(I)> planner_names(
    std::index_sequence<I...>) {
  return {{{kPlanners[I].kind, kPlanners[I].name}...}};
}
}  // namespace detail
constexpr std::array<std::pair<PlannerKind, std::string_view>, kPlanners.size()> enum_names(
    PlannerKind) {
  return detail::planner_names(std::make_index_sequence<kPlanners.size()>{});
}
// The spec of a planner name.
constexpr const PlannerSpec& spec_of(PlannerKind kind) {
  return kPlanners[static_cast<std::size_t>(kind)].spec;
}
static_assert(
    [] {
      for (std::size_t i = 0; i < kPlanners.size(); ++i) {
        if (static_cast<std::size_t>(kPlanners[i].kind) != i) return false;
      }
      return true;
    }(),
    "kPlanners lists the planners in PlannerKind's order");
// Throws core::InputError listing the choices.
PlannerKind parse_planner_kind(const std::string& text);

// The uniform part of every sampler: over the free space (the default), or over the map's whole
// box, obstacles included, as OMPL samples (a draw in an obstacle still steers the tree toward it).
enum class UniformKind { kFree, kBox };
constexpr std::array<std::pair<UniformKind, std::string_view>, 2> enum_names(UniformKind) {
  return {{{UniformKind::kFree, "free"}, {UniformKind::kBox, "box"}}};
}

// How a guided run spends the time its region takes.
enum class InferenceMode {
  kBefore,   // make the region, then plan (the paper): the run's times include the region's time
  kOverlap,  // make the region on a worker thread while the planner starts with unguided
             // samples; guided samples from the moment it is ready. Less wall time on two or
             // more cores; not repeatable run to run (the switch moment depends on timing).
};
constexpr std::array<std::pair<InferenceMode, std::string_view>, 2> enum_names(InferenceMode) {
  return {{{InferenceMode::kBefore, "before"}, {InferenceMode::kOverlap, "overlap"}}};
}

// One long-lived thread that makes regions while planning goes on. The thread is made and
// prepared (RegionSource::prepare_thread) once, in the constructor: LibTorch sets itself up per
// thread, and a fresh thread's first prediction costs ~100 ms.
class InferenceThread {
 public:
  explicit InferenceThread(RegionSource& source);
  ~InferenceThread();  // runs the queued jobs, then joins
  InferenceThread(const InferenceThread&) = delete;
  InferenceThread& operator=(const InferenceThread&) = delete;
  // The future rethrows what the job threw.
  std::future<void> submit(std::function<void()> job);

 private:
  void loop();
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::packaged_task<void()>> jobs_;
  bool stop_ = false;
  std::thread thread_;
};

// Everything a guided planning run is configured by.
struct GuidedConfig {
  planner::PlannerConfig planner;
  // The sampler stack: share of guided draws, informed, goal bias, the uniform part. Its
  // `heatmap` is ignored: the region is the heatmap.
  planner::Guidance sampling;
  RegionShaping shaping;
  InferenceMode inference = InferenceMode::kBefore;
  // The robot, planned for by planner::TreePlanner. The region guides a car's (x, y), and its
  // headings as region_headings() says (overlapped runs: uniform until the region is handed over,
  // then the region's).
  planner::Vehicle vehicle;
  RegionHeadings headings = RegionHeadings::kOwn;
  // A car's search stage and the search's own options. The search runs within the run's time
  // budget and its own expansion budget; a refining tree gets the time left.
  SearchStage search = SearchStage::kNone;
  planner::SearchConfig search_config;
};

// The shaping chosen on validation maps (docs/lab/experiments.md) for a kind of guidance: the
// generator's regions grow kValidatedGrowPx model pixels, other regions do not grow; every region
// is bridged when it does not join start and goal (maze nodes to 1%: 20,728 -> 17,590).
RegionShaping validated_shaping(GuidanceKind kind);
// The configuration a planner kind names: its spec's connection, informed or not and search
// stage, `guidance_share` of the samples drawn from the region, and validated_shaping for its
// guidance.
GuidedConfig guided_config(PlannerKind kind, double guidance_share = 0.5);

struct GuidedRun {
  planner::PlanResult result;  // times include the region's time (or the head start it cost)
  std::optional<Region> region;
  bool region_empty = false;              // the region had no mass: the run sampled uniformly
  std::size_t guided_from_iteration = 0;  // first iteration with guided samples; 0 = none
  // A car drew headings from the region (region_headings()), or the search weighed its headings.
  bool region_headings = false;
};

// Guided planning, the method itself: a region source, the region shaped into a sampler, and the
// tree planner, predicting first or overlapped. Reusable across maps and problems (the worker
// thread of overlapped runs is made once).
class GuidedPlanner {
 public:
  // `source` null: plain (unguided) planning. The source is not owned and must outlive this.
  GuidedPlanner(GuidedConfig config, RegionSource* source);
  ~GuidedPlanner();
  GuidedPlanner(const GuidedPlanner&) = delete;
  GuidedPlanner& operator=(const GuidedPlanner&) = delete;

  // One run. `stop` is the termination without a time budget; `time_limit` (seconds) bounds the
  // whole run, the region's time included. A region without mass falls back to uniform sampling
  // (GuidedRun::region_empty). Throws what the source throws (core::InputError for a map it
  // cannot take); "no path" is a status, as in planner::TreePlanner.
  GuidedRun plan(const core::OccupancyGrid& map, const planner::Problem& problem,
                 const planner::Termination& stop, double time_limit, core::Rng& rng);

  // The shaped region a run samples from (what plan() makes first), without planning. Needs a
  // source.
  Region region(const core::OccupancyGrid& map, const planner::Problem& problem);
  // A car's headings in `r`, a region of this planner on `map` (region_headings with the config's
  // headings and guidance share); their making counts in r.guidance_s. Null for the point robot.
  std::unique_ptr<planner::HeadingSampler> headings(const core::OccupancyGrid& map,
                                                    const planner::Problem& problem,
                                                    Region& r) const;
  // The tree planner of the last run (its map must still be alive), e.g. for drawing.
  const planner::TreePlanner& last_planner() const;
  // Whether the last run grew a tree (a search alone does not).
  bool grew_tree() const { return tree_planner_ != nullptr; }
  const GuidedConfig& config() const { return config_; }
  // The robot of the runs that follow (a dataset of cars has one per map).
  void set_vehicle(const planner::Vehicle& vehicle) { config_.vehicle = vehicle; }
  // A car's clearance field for runs on the map it was built from (others build their own).
  void share_clearance(std::shared_ptr<const planner::ClearanceField> field) {
    clearance_ = std::move(field);
  }

 private:
  GuidedConfig config_;
  RegionSource* source_;
  std::unique_ptr<InferenceThread> worker_;
  // Runs the search (when there is one), then the tree planner on `sampler`.
  // `headings`: where a car's headings come from (uniform when null).
  planner::PlanResult solve(const planner::Problem& problem, planner::Sampler& sampler,
                            core::Rng& rng, const planner::Termination& stop,
                            planner::HeadingSampler* headings);
  std::unique_ptr<planner::TreePlanner> tree_planner_;
  std::unique_ptr<planner::HybridAStar> search_;
  std::shared_ptr<const planner::ClearanceField> clearance_;
};

// Adds a region's time to a run's times (total, first solution, improvements): a user of a
// guided planner waits for both.
void add_guidance_time(planner::PlanResult& result, double seconds);

}  // namespace cganrrt::guided
