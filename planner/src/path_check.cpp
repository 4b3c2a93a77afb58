#include "cganrrt/planner/path_check.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace cganrrt::planner {
namespace {

constexpr double kHeadingTolerance = 1e-7;  // radians

}  // namespace

std::string check_car_path(const std::vector<DensePose>& path, const ClearanceField& clearance,
                           const Vehicle& vehicle, const Pose2& start, const Pose2& goal,
                           double max_step) {
  std::ostringstream why;
  if (path.size() < 2) return "fewer than two poses";
  const auto gap = [](const Pose2& a, const Pose2& b) {
    return std::hypot(a.x - b.x, a.y - b.y) + std::fabs(wrap_angle(a.yaw - b.yaw));
  };
  if (gap(path.front().pose, start) > 1e-6) return "does not start at the start pose";
  if (gap(path.back().pose, goal) > 1e-6) return "does not end at the goal pose";
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Pose2& p = path[i].pose;
    if (!(clearance.at(p.point()) > vehicle.robot_radius)) {
      why << "pose " << i << " (" << p.x << "," << p.y << ") has clearance "
          << clearance.at(p.point()) << " <= the robot radius " << vehicle.robot_radius;
      return why.str();
    }
    if (i == 0) continue;
    const Pose2& q = path[i - 1].pose;
    const double chord = std::hypot(p.x - q.x, p.y - q.y);
    const double turn = std::fabs(wrap_angle(p.yaw - q.yaw));
    if (chord > max_step + 1e-9) {
      why << "step " << i << " is " << chord << " px long";
      return why.str();
    }
    if (chord < 1e-9) continue;
    // An arc of the turning radius R with this chord turns by 2 asin(chord / 2R); a step may turn
    // no more, give or take kHeadingTolerance: the rounding of a heading, which over a short
    // step would otherwise read as a radius below R.
    const double most = 2 * std::asin(std::min(1.0, chord / (2 * vehicle.turning_radius)));
    if (turn > most + kHeadingTolerance) {
      why.precision(9);
      why << "step " << i << " turns on a radius of " << chord / (2 * std::sin(turn / 2)) << " (by "
          << turn << " rad over " << chord << " px, at most " << most << ")";
      return why.str();
    }
    // A circular arc's chord points along the mean heading: forward or backward.
    const double mean = q.yaw + wrap_angle(p.yaw - q.yaw) / 2;
    const double along = ((p.x - q.x) * std::cos(mean) + (p.y - q.y) * std::sin(mean)) / chord;
    if (std::fabs(std::fabs(along) - 1) > 1e-6) {
      why << "step " << i << " moves sideways (cosine to the heading " << along << ")";
      return why.str();
    }
    const int gear = along > 0 ? 1 : -1;
    if (gear != path[i].gear) {
      why << "step " << i << " says gear " << path[i].gear << " but moves " << gear;
      return why.str();
    }
    if (gear < 0 && vehicle.kind == VehicleKind::kDubins) {
      why << "step " << i << " reverses, but the car drives forward only";
      return why.str();
    }
  }
  return "";
}

}  // namespace cganrrt::planner
