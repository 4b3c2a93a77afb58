#pragma once

#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <string>

namespace cganrrt::planner {

// What the loop knows when it asks whether to stop.
struct Progress {
  std::size_t iterations = 0;
  double seconds = 0.0;
  double best_cost = std::numeric_limits<double>::infinity();
  std::size_t nodes = 0;  // in the tree (a search: the nodes it has made)
};

// A small combinable stop condition: iterations(n) | seconds(t) | cost_below(c) stops at whichever
// comes first.
class Termination {
 public:
  friend Termination operator|(const Termination& a, const Termination& b);
  bool should_stop(const Progress& p) const {
    return p.iterations >= max_iterations_ || p.seconds >= max_seconds_ ||
           p.best_cost <= cost_target_ || (first_solution_ && p.best_cost < kInf) ||
           (poller_ && poller_->stops(p));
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
  friend Termination polled(std::function<bool(const Progress&)> poll, double every_s);

  // A polled() check; shared by the copies of a Termination, as is whether it has said stop.
  struct Poller {
    std::function<bool(const Progress&)> poll;
    double every_s = 0.0;
    double next_s = 0.0;
    bool stopped = false;
    bool stops(const Progress& p) {
      if (!stopped && p.seconds >= next_s) {
        next_s = p.seconds + every_s;
        stopped = poll(p);
      }
      return stopped;
    }
  };

  std::size_t max_iterations_ = kNoLimit;
  double max_seconds_ = kInf;
  double cost_target_ = -kInf;
  bool first_solution_ = false;
  std::shared_ptr<Poller> poller_;
};

Termination iterations(std::size_t n);
Termination seconds(double t);
// Stops once the best path costs at most c.
Termination cost_below(double c);
Termination first_solution();
// Calls `poll` with the loop's progress when the loop reads its clock, at most once every
// `every_s` seconds (first at 0 s), and stops once it returns true: how a front end prints
// progress and ends a run on Ctrl-C. Not a budget: a rule needs iterations() or seconds() too.
Termination polled(std::function<bool(const Progress&)> poll, double every_s);

}  // namespace cganrrt::planner
