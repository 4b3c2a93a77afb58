#include "ompl_runs.hpp"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "cganrrt/ompl_adaptor/ompl_adaptor.hpp"
#include "cganrrt/planner/sampler.hpp"
#include "cganrrt/planner/tree_planner.hpp"

namespace cganrrt::bench {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using ompl_adaptor::to_point;

namespace {

// OMPL's goal state with its goal radius, remembering every tree state it accepted: OMPL's RRT*
// reports an improved solution without its last node (see the callback in run_ompl), which is then
// found among these.
class RecordingGoal : public ob::GoalState {
 public:
  using ob::GoalState::GoalState;
  bool isSatisfied(const ob::State* st, double* distance) const override {
    const bool inside = ob::GoalState::isSatisfied(st, distance);
    if (inside) accepted.push_back(to_point(st));
    return inside;
  }
  mutable std::vector<Point2> accepted;
};

// The cost to the exact goal of the solution OMPL's RRT* reports to its intermediate-solution
// callback. That path holds neither the start nor the solution's goal-region node g ("do not
// include goal state", RRTstar.cpp), and `cost` is g's exact cost; g is the accepted state at
// distance cost - cost(last) from the path's last node. NaN if no accepted state fits.
double rrt_star_cost_to_goal(const std::vector<Point2>& middle, double cost, const BenchMap& m,
                             const std::vector<Point2>& accepted) {
  cganrrt::core::Path to_last{m.start};
  to_last.insert(to_last.end(), middle.begin(), middle.end());
  const Point2 last = to_last.back();
  const double hop = cost - cganrrt::core::path_length(to_last);  // |last - g|
  double best_gap = 1e-6 * std::max(1.0, cost);
  double result = std::numeric_limits<double>::quiet_NaN();
  for (const Point2& g : accepted) {
    const double gap = std::abs(cganrrt::core::distance(last, g) - hop);
    if (gap > best_gap) continue;
    if (!m.map.segment_free(g, m.goal)) continue;
    best_gap = gap;
    result = cost + cganrrt::core::distance(g, m.goal);
  }
  return result;
}

}  // namespace

bool uses_region(OmplPlanner p) {
  return p == OmplPlanner::kInformedRrtStarRegion || p == OmplPlanner::kBitStarRegion;
}

std::string name_of(OmplPlanner p) {
  switch (p) {
    case OmplPlanner::kRrtStarKNearest:
      return "OMPL RRT* (k-nearest, default)";
    case OmplPlanner::kRrtStarRDisc:
      return "OMPL RRT* (r-disc)";
    case OmplPlanner::kRrtStarRDiscDiscrete:
      return "OMPL RRT* (r-disc, OMPL's 1-px discrete motion checks)";
    case OmplPlanner::kInformedRrtStar:
      return "OMPL Informed RRT*";
    case OmplPlanner::kBitStar:
      return "OMPL BIT*";
    case OmplPlanner::kInformedRrtStarRegion:
      return "OMPL Informed RRT* + CGAN region";
    case OmplPlanner::kBitStarRegion:
      return "OMPL BIT* + CGAN region";
  }
  return "?";
}

Run run_ompl(const BenchMap& m, OmplPlanner which, unsigned seed, double seconds,
             const cganrrt::guided::Region* region, double guidance_share) {
  ompl::RNG::setSeed(seed);
  const ob::SpaceInformationPtr si = cganrrt::ompl_adaptor::make_space_information(
      m.map, which == OmplPlanner::kRrtStarRDiscDiscrete ? 1.0 : 0.0);
  const ob::StateSpacePtr& space = si->getStateSpace();

  ob::ScopedState<> start(space);
  ob::ScopedState<> goal(space);
  start[0] = m.start.x;
  start[1] = m.start.y;
  goal[0] = m.goal.x;
  goal[1] = m.goal.y;
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->addStartState(start);
  auto recording_goal = std::make_shared<RecordingGoal>(si);
  recording_goal->setState(goal);
  recording_goal->setThreshold(kGoalRadius);
  pdef->setGoal(recording_goal);
  std::shared_ptr<ob::PathLengthOptimizationObjective> objective;
  if (region != nullptr) {
    objective = std::make_shared<cganrrt::ompl_adaptor::RegionObjective>(si, region->weight,
                                                                         guidance_share);
  } else {
    objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  }
  const double region_s = region != nullptr ? region->guidance_s : 0.0;
  // Stop once within 1% measured to the exact goal: OMPL stops on the cost of its goal-region
  // node, at most the goal radius short of that.
  objective->setCostThreshold(ob::Cost(m.optimum * 1.01 - kGoalRadius));
  pdef->setOptimizationObjective(objective);

  Run run;
  using Clock = std::chrono::steady_clock;
  Clock::time_point t0;
  og::RRTstar* rrt_star = nullptr;
  og::BITstar* bit_star = nullptr;
  pdef->setIntermediateSolutionCallback([&](const ob::Planner*,
                                            const std::vector<const ob::State*>& states,
                                            const ob::Cost& reported) {
    // Costs are measured to the exact goal point, as for our planner.
    std::vector<Point2> pts;
    for (auto it = states.rbegin(); it != states.rend(); ++it) pts.push_back(to_point(*it));
    double cost = kInf;
    if (rrt_star != nullptr) {
      // RRT* and Informed RRT*: the path without its ends, goal side first (reversed above).
      cost = rrt_star_cost_to_goal(pts, reported.value(), m, recording_goal->accepted);
      if (std::isnan(cost)) {
        ++run.unmatched;
        return;
      }
    } else {
      // BIT*: the whole path, from the goal (its exact point) to the start.
      if (pts.empty()) return;
      if (pts.front() == m.goal) std::reverse(pts.begin(), pts.end());
      cost = cganrrt::core::path_length(pts);
      if (pts.back() != m.goal) {
        if (!m.map.segment_free(pts.back(), m.goal)) return;
        cost += cganrrt::core::distance(pts.back(), m.goal);
      }
    }
    // Every reported solution is traced, even a dearer one: OMPL ranks its goal-region nodes by
    // their own cost, so a new best can be longer to the exact goal than the one before.
    const double t = std::chrono::duration<double>(Clock::now() - t0).count() + region_s;
    double count = std::numeric_limits<double>::quiet_NaN();
    if (rrt_star != nullptr) {
      count = static_cast<double>(rrt_star->numIterations());
    } else if (bit_star != nullptr) {
      // BIT*'s samples: a batch of samples per batch, drawn in the informed set.
      count = static_cast<double>(bit_star->numBatches()) * bit_star->getSamplesPerBatch();
    }
    run.trace.push_back({t, cost, count});
  });

  std::shared_ptr<ob::Planner> planner;
  switch (which) {
    case OmplPlanner::kRrtStarKNearest:
    case OmplPlanner::kRrtStarRDisc:
    case OmplPlanner::kRrtStarRDiscDiscrete: {
      auto p = std::make_shared<og::RRTstar>(si);
      p->setRange(kRange);
      p->setGoalBias(kGoalBias);
      p->setKNearest(which == OmplPlanner::kRrtStarKNearest);
      rrt_star = p.get();
      planner = p;
      break;
    }
    case OmplPlanner::kInformedRrtStar:
    case OmplPlanner::kInformedRrtStarRegion: {
      auto p = std::make_shared<og::InformedRRTstar>(si);
      p->setRange(kRange);
      p->setGoalBias(kGoalBias);
      rrt_star = p.get();
      planner = p;
      break;
    }
    case OmplPlanner::kBitStar:
    case OmplPlanner::kBitStarRegion: {
      auto p = std::make_shared<og::BITstar>(si);
      bit_star = p.get();
      planner = p;
      break;
    }
  }
  planner->setProblemDefinition(pdef);
  planner->setup();
  t0 = Clock::now();
  planner->solve(ob::timedPlannerTerminationCondition(seconds));
  const double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
  if (rrt_star != nullptr) {
    run.iterations = rrt_star->numIterations();
    run.iterations_per_s = static_cast<double>(run.iterations) / (elapsed + region_s);
  }
  // Self-check of the callback's measurement: the final solution path is complete (start to goal
  // or goal-region node), and its cost to the exact goal is the last traced cost.
  if (pdef->hasExactSolution() && !run.trace.empty()) {
    const auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
    std::vector<Point2> pts;
    for (unsigned i = 0; i < path->getStateCount(); ++i) pts.push_back(to_point(path->getState(i)));
    const double cost =
        cganrrt::core::path_length(pts) + cganrrt::core::distance(pts.back(), m.goal);
    if (pts.front() != m.start || std::abs(cost - run.trace.back().cost) > 1e-6 * cost)
      ++run.unmatched;
  }
  return run;
}

Run run_ours(const BenchMap& m, std::uint64_t seed, double seconds, bool whole_box) {
  cganrrt::planner::PlannerConfig config;
  config.step_size = kRange;
  config.goal_radius = kGoalRadius;
  cganrrt::planner::TreePlanner planner(m.map, config);
  cganrrt::planner::Guidance guidance;
  guidance.goal_bias = kGoalBias;
  guidance.whole_box = whole_box;
  const auto sampler = cganrrt::planner::make_sampler(m.map, guidance);
  cganrrt::core::Rng rng(seed);
  const auto r = planner.solve(
      {m.start, m.goal}, *sampler, rng,
      cganrrt::planner::seconds(seconds) | cganrrt::planner::cost_below(m.optimum * 1.01));
  Run run;
  run.iterations = r.iterations;
  run.iterations_per_s = static_cast<double>(r.iterations) / r.time_s;
  run.trace = cganrrt::planner::trace_of(r, cganrrt::planner::TraceCount::kIterations);
  return run;
}

}  // namespace cganrrt::bench
