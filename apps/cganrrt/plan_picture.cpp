#include "plan_picture.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "cganrrt/core/render.hpp"

namespace cganrrt::apps {
namespace {

// The point robot's exact optimum, under its planned path.
constexpr core::Rgb kOptimum{255, 140, 0};
// A car's picture: colours of their own, so that none reads as the 2-D picture's optimum or path.
constexpr core::Rgb kCarTree{215, 215, 215};
constexpr core::Rgb kForward{0, 128, 140};
constexpr core::Rgb kReverse{190, 120, 20};
constexpr core::Rgb kForwardFootprint{190, 220, 232};
constexpr core::Rgb kReverseFootprint{240, 218, 180};
constexpr core::Rgb kCusp{0, 0, 0};
constexpr core::Rgb kLegendBorder{150, 150, 150};
// A run in one gear shorter than this (map px of arc) is drawn as part of the run before it: a
// jog of a fraction of a pixel would otherwise show as a dot of the other colour.
constexpr double kShortestRunPx = 0.5;

core::Path scaled(const core::Path& path, double s) {
  core::Path out;
  out.reserve(path.size());
  for (const auto& p : path) out.push_back(s * p);
  return out;
}

// An arrow from p along heading yaw.
void draw_arrow(core::RgbImage& image, core::Point2 p, double yaw, double length, core::Rgb color,
                int thickness) {
  const core::Point2 tip = p + length * core::Point2{std::cos(yaw), std::sin(yaw)};
  const double head = 0.35 * length;
  const core::Point2 left = tip + head * core::Point2{std::cos(yaw + 2.6), std::sin(yaw + 2.6)};
  const core::Point2 right = tip + head * core::Point2{std::cos(yaw - 2.6), std::sin(yaw - 2.6)};
  core::draw_polyline(image, {p, tip}, color, thickness, true);
  core::draw_polyline(image, {left, tip, right}, color, thickness, true);
}

void fill_box(core::RgbImage& image, int x0, int y0, int x1, int y1, core::Rgb color) {
  for (int y = std::max(0, y0); y < std::min(image.height, y1); ++y) {
    for (int x = std::max(0, x0); x < std::min(image.width, x1); ++x) image.set(x, y, color);
  }
}

// A legend in the picture's lower-left corner: each entry's swatch (a line, a dot or a disc) and
// its name.
struct LegendEntry {
  enum Kind { kLine, kDot, kDisc } kind;
  core::Rgb color;
  const char* name;
};

void draw_legend(core::RgbImage& image, const std::vector<LegendEntry>& entries, double s) {
  const double k = std::max(1.0, s / 2);  // text and swatch size, with the picture's scale
  const int row = static_cast<int>(std::lround(14 * k));
  const int swatch = static_cast<int>(std::lround(18 * k));
  const int width = swatch + static_cast<int>(std::lround(112 * k));
  const int height = row * static_cast<int>(entries.size()) + row / 2;
  const int x0 = 4;
  const int y0 = image.height - 4 - height;
  fill_box(image, x0, y0, x0 + width, y0 + height, core::colors::kFree);
  const core::Point2 a{static_cast<double>(x0), static_cast<double>(y0)};
  const core::Point2 b{static_cast<double>(x0 + width), static_cast<double>(y0 + height)};
  core::draw_polyline(image, {a, {b.x, a.y}, b, {a.x, b.y}, a}, kLegendBorder, 1);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const LegendEntry& e = entries[i];
    const double mid = y0 + row * (static_cast<double>(i) + 0.75);
    const core::Point2 left{x0 + 0.25 * swatch, mid};
    const core::Point2 right{x0 + 0.9 * swatch, mid};
    switch (e.kind) {
      case LegendEntry::kLine:
        core::draw_polyline(image, {left, right}, e.color, std::max(2, static_cast<int>(k)), true);
        break;
      case LegendEntry::kDot:
        core::draw_disc(image, 0.5 * (left + right), 2 * k, e.color);
        break;
      case LegendEntry::kDisc:
        core::draw_disc(image, 0.5 * (left + right), 4.5 * k, e.color);
        break;
    }
    core::draw_text(image, e.name, {x0 + 1.1 * swatch, mid + 4 * k}, k, {40, 40, 40});
  }
}

// A car's path, footprint, changes of gear, start and goal arrows and legend.
void draw_car(core::RgbImage& image, const guided::PlanReport& report, double s, int scale) {
  const planner::Vehicle& vehicle = report.request.vehicle;
  const planner::Problem& problem = report.problem;
  const std::vector<planner::DensePose> dense = report.dense_path(0.5);
  // The footprint every robot diameter along the path.
  const double every = std::max(2.0, 2 * vehicle.robot_radius);
  double since = every;
  bool reverses = false;
  for (std::size_t i = 0; i < dense.size(); ++i) {
    const planner::DensePose& d = dense[i];
    if (i > 0) since += core::distance(dense[i - 1].pose.point(), d.pose.point());
    if (since >= every && vehicle.robot_radius > 0) {
      core::draw_disc(image, s * d.pose.point(), s * vehicle.robot_radius,
                      d.gear > 0 ? kForwardFootprint : kReverseFootprint);
      since = 0;
    }
  }
  const std::vector<planner::GearRun> runs = planner::gear_runs(dense, kShortestRunPx);
  const int thickness = std::max(2, scale / 2);
  for (const planner::GearRun& run : runs) {
    reverses = reverses || run.gear < 0;
    core::draw_polyline(image, scaled(run.points, s), run.gear > 0 ? kForward : kReverse, thickness,
                        true);
  }
  for (std::size_t i = 1; i < runs.size(); ++i) {
    core::draw_disc(image, s * runs[i].points.front(), 1.2 * thickness, kCusp);
  }
  const double arrow = s * std::max(6.0, 3 * vehicle.robot_radius);
  draw_arrow(image, s * problem.start.point(), problem.start.yaw, arrow, core::colors::kStart,
             thickness);
  draw_arrow(image, s * problem.goal.point(), problem.goal.yaw, arrow, core::colors::kGoal,
             thickness);
  std::vector<LegendEntry> legend{{LegendEntry::kLine, kForward, "forward"}};
  if (reverses) legend.push_back({LegendEntry::kLine, kReverse, "reverse"});
  if (runs.size() > 1) legend.push_back({LegendEntry::kDot, kCusp, "change of gear"});
  if (vehicle.robot_radius > 0) {
    legend.push_back({LegendEntry::kDisc, kForwardFootprint, "footprint"});
  }
  legend.push_back({LegendEntry::kLine, core::colors::kStart, "start"});
  legend.push_back({LegendEntry::kLine, core::colors::kGoal, "goal"});
  if (!report.tree_edges.empty()) legend.push_back({LegendEntry::kLine, kCarTree, "tree"});
  draw_legend(image, legend, s);
}

}  // namespace

void write_plan_picture(const std::string& file, const core::OccupancyGrid& map,
                        const guided::PlanReport& report, int scale) {
  const double s = scale;
  core::RgbImage image = core::render_map(map);
  if (report.region) core::overlay_mask(image, report.region->weight, core::colors::kRegion);
  if (scale > 1) {
    core::RgbImage big(map.width() * scale, map.height() * scale);
    for (int y = 0; y < big.height; ++y) {
      for (int x = 0; x < big.width; ++x) big.set(x, y, image.at(x / scale, y / scale));
    }
    image = std::move(big);
  }
  std::vector<core::Segment> edges = report.tree_edges;
  for (auto& [a, b] : edges) {
    a = s * a;
    b = s * b;
  }
  const planner::Problem& problem = report.problem;
  if (report.request.vehicle.is_car()) {
    core::draw_segments(image, edges, kCarTree, 1, true);
    draw_car(image, report, s, scale);
    core::save_png(file, image);
    return;
  }
  core::draw_segments(image, edges, core::colors::kTree, 1, true);
  if (!report.optimum.path.empty()) {
    core::draw_polyline(image, scaled(report.optimum.path, s), kOptimum, std::max(1, scale / 2),
                        true);
  }
  core::draw_polyline(image, scaled(report.result.points(), s), core::colors::kOptimal,
                      std::max(2, scale), true);
  core::draw_disc(image, s * problem.start.point(), 5 * s / 2, core::colors::kStart);
  core::draw_disc(image, s * problem.goal.point(), 5 * s / 2, core::colors::kGoal);
  core::save_png(file, image);
}

}  // namespace cganrrt::apps
