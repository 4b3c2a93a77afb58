#include "cganrrt/planner/termination.hpp"

#include <algorithm>
#include <sstream>

namespace cganrrt::planner {

Termination operator|(const Termination& a, const Termination& b) {
  Termination t;
  t.max_iterations_ = std::min(a.max_iterations_, b.max_iterations_);
  t.max_seconds_ = std::min(a.max_seconds_, b.max_seconds_);
  t.cost_target_ = std::max(a.cost_target_, b.cost_target_);
  t.first_solution_ = a.first_solution_ || b.first_solution_;
  if (a.poller_ && b.poller_) {
    t.poller_ = std::make_shared<Termination::Poller>(
        Termination::Poller{[a = a.poller_, b = b.poller_](const Progress& p) {
                              const bool stop_a = a->stops(p);
                              return b->stops(p) || stop_a;
                            },
                            0.0});
  } else {
    t.poller_ = a.poller_ ? a.poller_ : b.poller_;
  }
  return t;
}

Termination iterations(std::size_t n) {
  Termination t;
  t.max_iterations_ = n;
  return t;
}
Termination seconds(double s) {
  Termination t;
  t.max_seconds_ = s;
  return t;
}
Termination cost_below(double c) {
  Termination t;
  t.cost_target_ = c;
  return t;
}
Termination first_solution() {
  Termination t;
  t.first_solution_ = true;
  return t;
}

Termination polled(std::function<bool(const Progress&)> poll, double every_s) {
  Termination t;
  t.poller_ = std::make_shared<Termination::Poller>(Termination::Poller{std::move(poll), every_s});
  return t;
}

std::string Termination::describe() const {
  std::ostringstream out;
  const auto sep = [&] { return out.tellp() > 0 ? " | " : ""; };
  if (max_iterations_ != kNoLimit) out << sep() << "iterations(" << max_iterations_ << ")";
  if (max_seconds_ != kInf) out << sep() << "seconds(" << max_seconds_ << ")";
  if (cost_target_ != -kInf) out << sep() << "cost_below(" << cost_target_ << ")";
  if (first_solution_) out << sep() << "first_solution()";
  return out.tellp() > 0 ? out.str() : "never";
}

}  // namespace cganrrt::planner
