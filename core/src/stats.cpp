#include "cganrrt/core/stats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "cganrrt/core/error.hpp"

namespace cganrrt::core {

double quantile(std::vector<double> values, double q) {
  CGANRRT_CHECK(q >= 0 && q <= 1, "quantile: q must be in [0, 1], got " << q);
  values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return std::isnan(v); }),
               values.end());
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const double pos = q * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const auto hi = static_cast<std::size_t>(std::ceil(pos));
  // Sorted, so an infinity on either side decides it.
  if (values[hi] == std::numeric_limits<double>::infinity()) return values[hi];
  if (values[lo] == -std::numeric_limits<double>::infinity()) return values[lo];
  return values[lo] + (pos - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

double median(std::vector<double> values) { return quantile(std::move(values), 0.5); }

std::optional<TracePoint> first_within(const std::vector<TracePoint>& trace, double reference,
                                       double ratio) {
  if (!std::isfinite(reference)) return std::nullopt;
  const double target = reference * ratio;
  for (const TracePoint& p : trace) {
    if (p.cost <= target) return p;
  }
  return std::nullopt;
}

}  // namespace cganrrt::core
