#pragma once

// The statistics of benchmark runs, computed one way everywhere.
//
// The rule for missing and infinite values: a run that never reached a target counts as +inf
// (it sorts last), so a median is finite only when more than half of the runs got there, and an
// interpolated quantile is +inf wherever either of its two order statistics is. NaN values (no
// measurement at all) are dropped before anything is computed; no values left gives NaN.
#include <optional>
#include <vector>

namespace cganrrt::core {

// The q-quantile (0 <= q <= 1) by linear interpolation between order statistics (Hyndman and
// Fan's type 7, numpy's default).
double quantile(std::vector<double> values, double q);
double median(std::vector<double> values);

// A run's best cost over time: one point per new best, in time order. `count` is what the run
// counts (iterations, nodes or expansions), or NaN when it counts nothing.
struct TracePoint {
  double time_s = 0.0;
  double cost = 0.0;
  double count = 0.0;
};

// The first point whose cost is at most ratio x reference, or nullopt when the run never got
// there (an infinite reference is never reached).
std::optional<TracePoint> first_within(const std::vector<TracePoint>& trace, double reference,
                                       double ratio);

}  // namespace cganrrt::core
