#pragma once

// Hybrid-A* for a car-like robot, in the design of Dolgov, Thrun, Montemerlo and Diebel (2010) and
// of nav2's Smac planner: an A* search over cells of (x, y, heading bin) whose nodes keep
// continuous poses, expanded by motion primitives of the minimum turning radius, with an analytic
// expansion (the exact Dubins or Reeds-Shepp curve to the goal pose) tried more often as the search
// nears the goal. Every primitive and every analytic curve is checked along its whole length by
// the same FootprintChecker the car's RRT* uses, so a path it returns is as valid as one of RRT*'s
// and ends exactly at the goal pose.
//
// The heuristic is max(h2d, steering distance to the goal without obstacles), both lower bounds of
// a path's length:
// - h2d is a Dijkstra grid distance to the goal over 2 x 2 px cells that the footprint's centre
//   may occupy (a pixel is open unless the clearance field proves that no point of its square
//   clears the robot radius; a cell where one of its pixels is), 16-connected (king and knight
//   moves), divided by the most such a grid path exceeds a straight line (1.0275) and less the
//   offsets of the two ends from their cells' centres. Where it is infinite, no footprint-sized
//   way joins the pose to the goal: a proof, found before searching.
// - The steering distance is CarSteering's exact curve length.
// Costs are arc lengths, reverse arcs times reverse_penalty, plus gear_change_penalty at every
// change of gear; penalties >= 1 and >= 0 keep the heuristic admissible. The search weighs it by
// SearchConfig::heuristic_weight (1.3 unless set; 1 for A*'s shortest path of its model).
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string_view>
#include <utility>
#include <vector>

#include "cganrrt/core/config.hpp"
#include "cganrrt/core/occupancy.hpp"
#include "cganrrt/planner/footprint.hpp"
#include "cganrrt/planner/state_space.hpp"
#include "cganrrt/planner/steering.hpp"
#include "cganrrt/planner/termination.hpp"
#include "cganrrt/planner/tree_planner.hpp"

namespace cganrrt::planner {

// What a search stops at: the first path (Smac's), or the cheapest in its model (every open node's
// f at least the best path's cost), an exact reference of its discretisation.
enum class SearchGoal { kFirst, kOptimal };
constexpr std::array<std::pair<SearchGoal, std::string_view>, 2> enum_names(SearchGoal) {
  return {{{SearchGoal::kFirst, "first"}, {SearchGoal::kOptimal, "optimal"}}};
}

struct SearchConfig {
  int heading_bins = 72;
  // Arc length of one primitive (px); 0: the shortest that turns by a whole number of heading
  // bins and is at least a cell's diagonal, so that a primitive leaves its cell.
  double primitive_length = 0.0;
  double reverse_penalty = 1.0;      // cost per px of reverse arc, >= 1
  double gear_change_penalty = 0.0;  // px of cost at every change of gear
  // An analytic expansion is tried after max(ratio, h / ratio) expansions (h: the best heuristic
  // so far, px): every fourth near the goal, rarer far from it (Smac's rule).
  double analytic_ratio = 3.5;
  SearchGoal goal = SearchGoal::kFirst;
  // f = g + weight h: 1 is A*; above 1 weighted A* (fewer expansions, paths up to weight times
  // the search's best); 0 a uniform-cost search, which with kOptimal is exhaustive. 1.3 was
  // chosen on validation problems (experiments/search_weight_sweep.sh): a first path in a few
  // milliseconds, 0.5-1.6% longer than A*'s, which takes tens of milliseconds.
  double heuristic_weight = 1.3;
  // With a guidance region (solve's `region`): the weight of the heuristic at nodes outside it,
  // so that the search expands the region's nodes first and leaves it where the region has no
  // way; paths stay within this weight times the search's best.
  double region_weight = 2.0;
  std::int64_t max_expansions = 2'000'000;  // the search's budget, beside its stop rule's

  template <class A>
  void serialize(A& a) {
    a.visit("heading_bins", heading_bins, core::between(8, 720));
    a.visit("primitive_length", primitive_length, core::between(0, 1000));
    a.visit("reverse_penalty", reverse_penalty, core::between(1, 1000));
    a.visit("gear_change_penalty", gear_change_penalty, core::between(0, 1e6));
    a.visit("analytic_ratio", analytic_ratio, core::between(1, 1000));
    a.visit("goal", goal);
    a.visit("heuristic_weight", heuristic_weight, core::between(0, 100));
    a.visit("region_weight", region_weight, core::between(0, 100));
    a.visit("max_expansions", max_expansions, core::at_least(1));
  }
};

// The shortest primitive that turns by a whole number of heading bins and is at least a 1 px
// cell's diagonal long, so that it leaves its cell (px of arc).
double default_primitive_length(double turning_radius, int heading_bins);

// A car's reference search: twice the default headings, primitives half the default length, A*
// to the optimum of its model. Its path is drivable, so its length bounds the optimum from above.
SearchConfig reference_search(const Vehicle& vehicle);

// What guides the search: a region of the map's size (weights > 0 inside) and, where it has them,
// its headings per pixel (`heading_bins` weights each, pixel-major, bin k centred on
// k 2 pi / heading_bins; guided::Region's heading histogram). Not owned.
struct SearchGuidance {
  // A pose's heading is the region's where its bin holds at least this share of its pixel's
  // largest heading weight.
  static constexpr double kHeadingInside = 0.5;
  const core::Grid<float>* region = nullptr;
  int heading_bins = 0;
  const std::vector<float>* heading_weight = nullptr;
};

class HybridAStar {
 public:
  // Throws core::Error for a non-car vehicle or a bad config. `clearance` as for TreePlanner.
  HybridAStar(const core::OccupancyGrid& map, const Vehicle& vehicle, const SearchConfig& config,
              std::shared_ptr<const ClearanceField> clearance = nullptr);
  HybridAStar(const HybridAStar&) = delete;
  HybridAStar& operator=(const HybridAStar&) = delete;

  // Searches until a path is found (or, for SearchGoal::kOptimal, proven cheapest), or `stop`
  // or max_expansions says so; the stop rule's iterations count expansions. Statuses: kSolved;
  // kInvalidStart / kInvalidGoal for a footprint in collision; kUnreachable when no footprint-sized
  // way joins start and goal at all (h2d is infinite, found before any expansion); kExhausted when
  // every state the primitives reach was expanded; kTimeout for the budget. The result is a car's
  // result as TreePlanner gives it: waypoints, their headings and the curve from each to the next
  // (one primitive each, then the analytic curve); length is the arc length, whatever the
  // penalties. Its `search` holds the search's statistics. A `region` of the map's size (a
  // guidance region's weights; > 0 inside) weighs the heuristic of the nodes outside it by
  // region_weight.
  PlanResult solve(const Pose2& start, const Pose2& goal, const Termination& stop,
                   const core::Grid<float>* region = nullptr);
  // The same with a guidance region that may carry headings: with them, a node is also outside
  // where its heading's bin holds less than SearchGuidance::kHeadingInside of its pixel's
  // largest heading weight (a pixel without heading weights takes any heading).
  PlanResult solve(const Pose2& start, const Pose2& goal, const Termination& stop,
                   const SearchGuidance& guidance);

  // The statistics of the last solve (its result's `search`).
  const SearchStats& stats() const { return stats_; }
  // The heuristic of pose p toward the goal of the last solve (px; +inf where h2d is).
  double heuristic(const Pose2& p) const;
  // The cost of driving `curve` from a node last driven in gear `gear` (0: none yet).
  double curve_cost(const Curve& curve, int gear) const;
  const CarSteering& steering() const { return space_.steering(); }
  const FootprintChecker& checker() const { return checker_.footprint(); }
  // The primitives' arc length (px), as resolved from the config.
  double primitive_length() const { return primitive_; }

 private:
  struct Node {
    Pose2 pose;
    std::uint32_t parent;
    double g;
    double h;
    std::int8_t gear;  // of the primitive that reached it; 0 at the start
    bool closed;
    CurveSegment primitive;  // from the parent
  };
  std::uint64_t cell_of(const Pose2& p) const;
  void build_field(const Pose2& goal);
  double h2d(const Pose2& p) const;

  const core::OccupancyGrid& map_;
  Vehicle vehicle_;
  SearchConfig config_;
  // The car's state space and motion checker, as the tree planner's (state_space.hpp).
  CarSpace space_;
  CurveChecker checker_;
  double primitive_;         // px of arc
  double max_curve_excess_;  // px: a bound of a shortest curve's length less its chord
  std::vector<CurveSegment> primitives_;
  std::vector<float> field_;  // grid distance to the goal over open cells (kHeuristicCell px)
  int field_width_ = 0;
  Pose2 goal_;
  SearchStats stats_;
};

}  // namespace cganrrt::planner
