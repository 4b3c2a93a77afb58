#pragma once

#include <cstddef>
#include <limits>
#include <string>

namespace cganrrt::planner {

// What the loop knows when it asks whether to stop.
struct Progress {
  std::size_t iterations = 0;
  double seconds = 0.0;
  double best_cost = std::numeric_limits<double>::infinity();
};

// A small combinable stop condition: iterations(n) | seconds(t) | cost_below(c) stops at whichever
// comes first.
class Termination {
 public:
  friend Termination operator|(const Termination& a, const Termination& b);
  bool should_stop(const Progress& p) const {
    return p.iterations >= max_iterations_ || p.seconds >= max_seconds_ ||
           p.best_cost <= cost_target_ || (first_solution_ && p.best_cost < kInf);
  }
  // True when an iteration or time budget guarantees the loop ends.
  bool bounded() const { return max_iterations_ < kNoLimit || max_seconds_ < kInf; }
  std::string describe() const;

  std::size_t max_iterations() const { return max_iterations_; }
  double max_seconds() const { return max_seconds_; }
  double cost_target() const { return cost_target_; }

 private:
  static constexpr std::size_t kNoLimit = std::numeric_limits<std::size_t>::max();
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  friend Termination iterations(std::size_t n);
  friend Termination seconds(double t);
  friend Termination cost_below(double c);
  friend Termination first_solution();

  std::size_t max_iterations_ = kNoLimit;
  double max_seconds_ = kInf;
  double cost_target_ = -kInf;
  bool first_solution_ = false;
};

Termination iterations(std::size_t n);
Termination seconds(double t);
// Stops once the best path costs at most c.
Termination cost_below(double c);
Termination first_solution();

}  // namespace cganrrt::planner
