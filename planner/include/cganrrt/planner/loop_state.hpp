#pragma once

#include <chrono>
#include <cstddef>

#include "cganrrt/core/error.hpp"
#include "cganrrt/planner/sampler.hpp"
#include "cganrrt/planner/termination.hpp"
#include "cganrrt/planner/tree_planner.hpp"

namespace cganrrt::planner {

// The bookkeeping every tree-planner loop shares, for the point robot and the car alike: the
// clock, the stop rule, the sampler's context and the milestones of the best cost.
class LoopState {
 public:
  // Throws core::Error when `stop` has no iteration or time budget.
  LoopState(const Termination& stop, core::Point2 start, core::Point2 goal)
      : stop_(stop), t0_(Clock::now()), context_{start, goal, 0, progress_.best_cost} {
    CGANRRT_CHECK(stop.bounded(),
                  "the termination " << stop.describe() << " has no iteration or time budget");
  }

  // Starts the next iteration with `nodes` in the tree; false once the stop rule says stop. The
  // clock is read every 8th iteration.
  bool next(std::size_t nodes) {
    progress_.nodes = nodes;
    if ((progress_.iterations & 7) == 0) progress_.seconds = elapsed();
    if (stop_.should_stop(progress_)) return false;
    ++progress_.iterations;
    context_.iteration = progress_.iterations;
    context_.best_cost = progress_.best_cost;
    return true;
  }
  const SampleContext& context() const { return context_; }

  // A solution of `cost` with `nodes` in the tree: recorded as the first solution or an
  // improvement when it beats the best so far.
  void offer(double cost, std::size_t nodes, PlanResult& result) {
    if (!(cost < progress_.best_cost)) return;
    progress_.best_cost = cost;
    const Milestone m{elapsed(), progress_.iterations, nodes, cost};
    if (result.first_solution) {
      result.improvements.push_back(m);
    } else {
      result.first_solution = m;
    }
  }

  // The run's totals into `result`.
  void finish(std::size_t nodes, PlanResult& result) const {
    result.iterations = progress_.iterations;
    result.nodes = nodes;
    result.time_s = elapsed();
  }

  double elapsed() const { return std::chrono::duration<double>(Clock::now() - t0_).count(); }

 private:
  using Clock = std::chrono::steady_clock;
  const Termination& stop_;
  Clock::time_point t0_;
  Progress progress_;
  SampleContext context_;
};

}  // namespace cganrrt::planner
