#pragma once

// One benchmark run of one planner on one map: ours, or one of OMPL's on the same space, start,
// goal, range and motion check, with the cost (to the exact goal) traced over time.
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cganrrt/core/geometry.hpp"
#include "cganrrt/core/occupancy.hpp"
#include "cganrrt/core/stats.hpp"
#include "cganrrt/guided/region.hpp"

namespace cganrrt::bench {

using core::OccupancyGrid;
using core::Point2;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kRange = 6.0;
constexpr double kGoalRadius = 3.0;
constexpr double kGoalBias = 0.05;  // OMPL RRT*'s default, set on both sides

struct BenchMap {
  std::string name;
  OccupancyGrid map;
  Point2 start;
  Point2 goal;
  double optimum = kInf;
};

// Maps whose runs are pooled into one table (one map, or the problems of one family).
struct Group {
  std::string title;
  std::vector<BenchMap> maps;
};

// One run of one planner: the cost (to the exact goal) over time.
struct Run {
  double optimum = kInf;           // of the run's map, to normalise costs
  double iterations_per_s = kInf;  // over the whole run; kInf when the planner has no count
  std::size_t iterations = 0;      // at the run's end; 0 when the planner has no count
  // Each new solution: seconds, cost, and iterations (RRT*; BIT*'s samples; NaN for others).
  std::vector<core::TracePoint> trace;
  // OMPL solutions not measured to the goal, or measured unlike the final path (a bench bug)
  int unmatched = 0;
  double first_time() const { return trace.empty() ? kInf : trace.front().time_s; }
  double first_cost() const { return trace.empty() ? kInf : trace.front().cost; }
  // The first solution within `ratio` of the optimum.
  std::optional<core::TracePoint> within(double ratio) const {
    return core::first_within(trace, optimum, ratio);
  }
};

enum class OmplPlanner {
  kRrtStarKNearest,
  kRrtStarRDisc,
  kRrtStarRDiscDiscrete,  // r-disc with OMPL's own discrete motion checks at 1 px
  kInformedRrtStar,
  kBitStar,
  kInformedRrtStarRegion,  // drawing from the CGAN region with the guidance share
  kBitStarRegion
};

bool uses_region(OmplPlanner p);
std::string name_of(OmplPlanner p);

// `region`: the shaped region of a region row (its time is added to every traced time), else null.
Run run_ompl(const BenchMap& m, OmplPlanner which, unsigned seed, double seconds,
             const guided::Region* region, double guidance_share);

// Our RRT* with its default sampler (uniform over the free space) and with OMPL's (uniform over
// the whole box, obstacles included: the same sampling distribution as the OMPL planners).
inline const std::string kOurs = "cganrrt RRT*";
inline const std::string kOursBox = "cganrrt RRT* (whole-box sampling, as OMPL)";
Run run_ours(const BenchMap& m, std::uint64_t seed, double seconds, bool whole_box);

}  // namespace cganrrt::bench
