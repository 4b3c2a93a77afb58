#include "cganrrt/planner/state_space.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "cganrrt/core/error.hpp"
#include "cganrrt/planner/tree_planner.hpp"

namespace cganrrt::planner {
namespace {

constexpr double kPi = 3.14159265358979323846;

void check_car_path(const PlanResult& path) {
  CGANRRT_CHECK(path.curves.size() + 1 == path.path.size(),
                "a car's path needs a curve between each two of its poses");
}

}  // namespace

PointSpace::State PointSpace::path_state(const PlanResult& path, std::size_t i) {
  return path.path.at(i).point();
}

PointSpace::Edge PointSpace::path_edge(const PlanResult& path, std::size_t i) {
  return edge(path.path.at(i - 1).point(), path.path.at(i).point());
}

void PointSpace::append(PlanResult& path, State s, const Edge* /*edge*/) {
  path.path.push_back(Pose2{s.x, s.y, 0.0});
}

Curve CarSpace::prefix(const State& /*from*/, const Edge& e, double s) const {
  Curve piece;
  double left = s;
  for (std::size_t i = 0; i < e.count && left > 0; ++i) {
    const double part = std::min(std::fabs(e.segments[i].length), left);
    piece.segments[piece.count++] = {e.segments[i].kind, e.segments[i].length < 0 ? -part : part};
    left -= part;
  }
  piece.length = s;
  return piece;
}

double CarSpace::measure(double free_area) const {
  return free_area * 2 * kPi * steering_.turning_radius();
}

CarSpace::State CarSpace::path_state(const PlanResult& path, std::size_t i) {
  check_car_path(path);
  return path.path.at(i);
}

CarSpace::Edge CarSpace::path_edge(const PlanResult& path, std::size_t i) {
  check_car_path(path);
  return path.curves.at(i - 1);
}

void CarSpace::append(PlanResult& path, const State& s, const Edge* edge) {
  path.path.push_back(s);
  if (edge != nullptr) path.curves.push_back(*edge);
}

std::vector<DensePose> dense_path(const CarSteering& steering, const PlanResult& result,
                                  double spacing) {
  std::vector<DensePose> out;
  if (result.path.empty()) return out;
  CGANRRT_CHECK(result.curves.size() + 1 == result.path.size(),
                "dense_path needs a car result (a curve between each two poses)");
  out.push_back({result.path[0], 1});
  for (std::size_t i = 0; i < result.curves.size(); ++i) {
    const Curve& c = result.curves[i];
    // Each segment on its own, so that every cusp (a change of gear) is a pose of the path.
    double s0 = 0.0;
    for (std::size_t k = 0; k < c.count; ++k) {
      const double len = std::fabs(c.segments[k].length);
      const int pieces = std::max(1, static_cast<int>(std::ceil(len / spacing)));
      for (int j = 1; j <= pieces; ++j) {
        DensePose d;
        d.pose = steering.pose_at(result.path[i], c, s0 + len * j / pieces);
        d.gear = c.segments[k].length < 0 ? -1 : 1;
        out.push_back(d);
      }
      s0 += len;
    }
    out.back().pose = result.path[i + 1];  // the waypoint itself, free of rounding
  }
  if (!out.empty() && out.size() > 1) out.front().gear = out[1].gear;
  return out;
}

std::vector<GearRun> gear_runs(const std::vector<DensePose>& dense, double shortest) {
  std::vector<GearRun> runs;
  for (std::size_t i = 0; i < dense.size(); ++i) {
    const DensePose& d = dense[i];
    if (runs.empty() || d.gear != runs.back().gear) {
      GearRun run;
      run.gear = d.gear;
      if (i > 0) run.points.push_back(dense[i - 1].pose.point());
      runs.push_back(std::move(run));
    }
    GearRun& run = runs.back();
    if (!run.points.empty()) run.length += core::distance(run.points.back(), d.pose.point());
    run.points.push_back(d.pose.point());
  }
  std::vector<GearRun> joined;
  for (GearRun& run : runs) {
    if (!joined.empty() && (run.length < shortest || run.gear == joined.back().gear)) {
      GearRun& last = joined.back();
      last.points.insert(last.points.end(), run.points.begin() + 1, run.points.end());
      last.length += run.length;
    } else {
      joined.push_back(std::move(run));
    }
  }
  if (joined.size() > 1 && joined.front().length < shortest) {
    GearRun& next = joined[1];
    next.points.erase(next.points.begin());  // the cusp, the first run's last point
    next.points.insert(next.points.begin(), joined.front().points.begin(),
                       joined.front().points.end());
    next.length += joined.front().length;
    joined.erase(joined.begin());
  }
  return joined;
}

}  // namespace cganrrt::planner
