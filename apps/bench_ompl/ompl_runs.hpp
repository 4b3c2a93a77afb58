#pragma once

// One benchmark run of one planner on one map: ours, or one of OMPL's on the same space, start,
// goal, range and motion check, with the cost (to the exact goal) traced over time.
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "cganrrt/core/geometry.hpp"
#include "cganrrt/core/occupancy.hpp"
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
  std::vector<std::pair<double, double>> trace;  // (seconds, cost) of each new solution
  std::vector<double> trace_iterations;          // iterations at each trace entry (RRT* only)
  // OMPL solutions not measured to the goal, or measured unlike the final path (a bench bug)
  int unmatched = 0;
  double first_time() const { return trace.empty() ? kInf : trace.front().first; }
  double first_cost() const { return trace.empty() ? kInf : trace.front().second; }
  double time_within(double target) const {
    for (const auto& [t, c] : trace) {
      if (c <= target) return t;
    }
    return kInf;
  }
  double iterations_within(double target) const {
    for (std::size_t i = 0; i < trace.size() && i < trace_iterations.size(); ++i) {
      if (trace[i].second <= target) return trace_iterations[i];
    }
    return kInf;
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
