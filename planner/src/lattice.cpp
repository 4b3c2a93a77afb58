#include "cganrrt/planner/lattice.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <utility>

#include "cganrrt/core/error.hpp"

namespace cganrrt::planner {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr float kFar = std::numeric_limits<float>::infinity();
// The shortest motion, in pixels: shorter ones would mostly stay in their pixel.
constexpr double kMinStep = 1.5;

}  // namespace

CarLattice::CarLattice(const core::OccupancyGrid& map, const Vehicle& vehicle, int headings,
                       std::shared_ptr<const ClearanceField> clearance)
    : width_(map.width()), height_(map.height()), headings_(headings) {
  CGANRRT_CHECK(vehicle.is_car(), "CarLattice needs a car, got the holonomic robot");
  CGANRRT_CHECK(headings >= 8 && headings <= 360, "headings must be 8 to 360, got " << headings);
  const FootprintChecker checker(clearance_of(map, std::move(clearance)), vehicle.robot_radius);
  free_.resize(static_cast<std::size_t>(width_) * height_);
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      free_[static_cast<std::size_t>(y) * width_ + x] = checker.point_free({x + 0.5, y + 0.5});
    }
  }
  const double bin = 2 * kPi / headings_;
  const double radius = vehicle.turning_radius;
  // Each motion turns `turn` bins at the turning radius (or drives straight as far).
  const int turn = std::max(1, static_cast<int>(std::ceil(kMinStep / (radius * bin))));
  step_ = radius * bin * turn;
  const bool reverse = vehicle.kind == VehicleKind::kReedsShepp;
  moves_.resize(headings_);
  for (int k = 0; k < headings_; ++k) {
    const double theta = k * bin;
    for (const double gear : {1.0, -1.0}) {
      if (gear < 0 && !reverse) continue;
      for (const int side : {-1, 0, 1}) {
        double dx = 0;
        double dy = 0;
        if (side == 0) {
          dx = gear * step_ * std::cos(theta);
          dy = gear * step_ * std::sin(theta);
        } else {
          // A left (side +1) or right (-1) arc of signed arc length gear * step.
          const double dt = side * gear * turn * bin;
          dx = side * radius * (std::sin(theta + dt) - std::sin(theta));
          dy = side * radius * (-std::cos(theta + dt) + std::cos(theta));
        }
        const int dk = static_cast<int>(side * gear) * turn;
        const Move m{static_cast<int>(std::lround(dx)), static_cast<int>(std::lround(dy)), dk,
                     static_cast<float>(step_)};
        if (m.dx == 0 && m.dy == 0 && m.dk == 0) continue;
        moves_[k].push_back(m);
      }
    }
  }
}

std::uint32_t CarLattice::state_of(const Pose2& p) const {
  const int x = std::clamp(static_cast<int>(std::floor(p.x)), 0, width_ - 1);
  const int y = std::clamp(static_cast<int>(std::floor(p.y)), 0, height_ - 1);
  const double bin = 2 * kPi / headings_;
  double yaw = std::fmod(p.yaw, 2 * kPi);
  if (yaw < 0) yaw += 2 * kPi;
  const int k = static_cast<int>(std::lround(yaw / bin)) % headings_;
  return static_cast<std::uint32_t>((static_cast<std::size_t>(y) * width_ + x) * headings_ + k);
}

std::vector<std::uint32_t> CarLattice::states_near(const Pose2& p) const {
  const std::uint32_t centre = state_of(p);
  const int k0 = static_cast<int>(centre % headings_);
  const int x0 = static_cast<int>((centre / headings_) % width_);
  const int y0 = static_cast<int>((centre / headings_) / width_);
  std::vector<std::uint32_t> out;
  for (int y = std::max(0, y0 - 1); y <= std::min(height_ - 1, y0 + 1); ++y) {
    for (int x = std::max(0, x0 - 1); x <= std::min(width_ - 1, x0 + 1); ++x) {
      for (int dk = -1; dk <= 1; ++dk) {
        const int k = ((k0 + dk) % headings_ + headings_) % headings_;
        const auto s =
            static_cast<std::uint32_t>((static_cast<std::size_t>(y) * width_ + x) * headings_ + k);
        if (free(s)) out.push_back(s);
      }
    }
  }
  return out;
}

std::vector<float> CarLattice::search(const std::vector<std::uint32_t>& sources,
                                      bool reversed) const {
  std::vector<float> cost(states(), kFar);
  // Reversed: from (p, k') back to the states whose motion ends there.
  std::vector<std::vector<Move>> back;
  if (reversed) {
    back.resize(headings_);
    for (int k = 0; k < headings_; ++k) {
      for (const Move& m : moves_[k]) {
        const int end = ((k + m.dk) % headings_ + headings_) % headings_;
        back[end].push_back({-m.dx, -m.dy, -m.dk, m.cost});
      }
    }
  }
  const std::vector<std::vector<Move>>& moves = reversed ? back : moves_;
  using Entry = std::pair<float, std::uint32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  for (const std::uint32_t source : sources) {
    cost[source] = 0;
    open.push({0.0f, source});
  }
  while (!open.empty()) {
    const auto [c, s] = open.top();
    open.pop();
    if (c > cost[s]) continue;
    const int k = static_cast<int>(s % headings_);
    const std::size_t pixel = s / headings_;
    const int x = static_cast<int>(pixel % width_);
    const int y = static_cast<int>(pixel / width_);
    for (const Move& m : moves[k]) {
      const int nx = x + m.dx;
      const int ny = y + m.dy;
      if (nx < 0 || ny < 0 || nx >= width_ || ny >= height_) continue;
      const std::size_t np = static_cast<std::size_t>(ny) * width_ + nx;
      if (!free_[np]) continue;
      // The motion's middle must be free too (its ends are at most a few pixels apart).
      const int mx = x + (m.dx >= 0 ? m.dx / 2 : -((-m.dx) / 2));
      const int my = y + (m.dy >= 0 ? m.dy / 2 : -((-m.dy) / 2));
      if (!free_[static_cast<std::size_t>(my) * width_ + mx]) continue;
      const int nk = ((k + m.dk) % headings_ + headings_) % headings_;
      const auto ns = static_cast<std::uint32_t>(np * headings_ + nk);
      const float nc = c + m.cost;
      if (nc < cost[ns]) {
        cost[ns] = nc;
        open.push({nc, ns});
      }
    }
  }
  return cost;
}

std::vector<float> CarLattice::costs_from(const Pose2& start) const {
  return search(states_near(start), false);
}

std::vector<float> CarLattice::costs_to(const Pose2& goal) const {
  return search(states_near(goal), true);
}

LatticeCorridor CarLattice::corridor(const Pose2& start, const Pose2& goal, double slack) const {
  const std::vector<float> from = costs_from(start);
  const std::vector<float> to = costs_to(goal);
  LatticeCorridor out;
  out.headings = headings_;
  out.weight = core::Grid<float>(width_, height_, 0.0f);
  out.histogram.assign(states(), 0.0f);
  out.best_cost = kFar;
  for (const std::uint32_t s : states_near(goal)) {
    out.best_cost = std::min(out.best_cost, static_cast<double>(from[s]));
  }
  if (!std::isfinite(out.best_cost)) {
    out.best_cost = std::numeric_limits<double>::infinity();
    return out;
  }
  const double limit = out.best_cost * (1 + slack);
  for (std::size_t s = 0; s < from.size(); ++s) {
    if (!(static_cast<double>(from[s]) + to[s] <= limit)) continue;
    const std::size_t pixel = s / headings_;
    out.weight.cells()[pixel] = 1.0f;
    out.histogram[s] += 1.0f;
  }
  return out;
}

}  // namespace cganrrt::planner
