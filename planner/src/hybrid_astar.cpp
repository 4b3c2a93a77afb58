#include "cganrrt/planner/hybrid_astar.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <queue>

#include "cganrrt/core/error.hpp"
#include "cganrrt/core/heading_bins.hpp"
#include "cganrrt/planner/loop_state.hpp"

namespace cganrrt::planner {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();
// The most a 16-connected grid path (king and knight moves) exceeds the straight line it
// follows: 1 / cos of half the widest angle between neighbouring moves (26.57 degrees, between
// (1, 0) and (2, 1)).
constexpr double kGridExcess = 1.0274860168;
constexpr double kHalfDiagonal = 0.70710678118654752;
constexpr float kInfF = std::numeric_limits<float>::infinity();
// The side of the heuristic's grid cells in pixels (nav2 Smac downsamples its obstacle heuristic
// by 2 too): a quarter of the cells to search, for a bound looser by about 1.4 px.
constexpr int kHeuristicCell = 2;

// Dijkstra from pixel (x0, y0) over the open pixels of `open` (true = open), 16-connected: king
// moves, a diagonal where one pixel beside it is open, and knight moves where the two pixels
// their segment crosses are open. +inf where unreachable.
std::vector<float> grid_distances_16(const std::vector<std::uint8_t>& open, int w, int h, int x0,
                                     int y0) {
  std::vector<float> dist(open.size(), kInfF);
  const auto is_open = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < w && y < h && open[static_cast<std::size_t>(y) * w + x] != 0;
  };
  if (!is_open(x0, y0)) return dist;
  struct Move {
    int dx, dy;
    float cost;
    int ax, ay, bx, by;  // the pixels the move crosses (king moves: either side of a diagonal)
  };
  std::vector<Move> moves;
  for (const int sx : {-1, 1}) {
    moves.push_back({sx, 0, 1.0f, sx, 0, sx, 0});
    moves.push_back({0, sx, 1.0f, 0, sx, 0, sx});
    for (const int sy : {-1, 1}) {
      moves.push_back({sx, sy, 1.41421356f, sx, 0, 0, sy});
      moves.push_back({2 * sx, sy, 2.23606798f, sx, 0, sx, sy});
      moves.push_back({sx, 2 * sy, 2.23606798f, 0, sy, sx, sy});
    }
  }
  using Entry = std::pair<float, std::uint32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  const std::uint32_t first = static_cast<std::uint32_t>(y0) * w + x0;
  dist[first] = 0;
  queue.push({0.0f, first});
  while (!queue.empty()) {
    const auto [d, i] = queue.top();
    queue.pop();
    if (d > dist[i]) continue;
    const int x = static_cast<int>(i % w);
    const int y = static_cast<int>(i / w);
    for (const Move& m : moves) {
      const int nx = x + m.dx;
      const int ny = y + m.dy;
      if (!is_open(nx, ny)) continue;
      const bool a = is_open(x + m.ax, y + m.ay);
      const bool b = is_open(x + m.bx, y + m.by);
      // A diagonal needs one open side; a knight move both pixels it crosses.
      if (m.dx != 0 && m.dy != 0 && (std::abs(m.dx) + std::abs(m.dy) == 2 ? !(a || b) : !(a && b)))
        continue;
      const std::uint32_t j = static_cast<std::uint32_t>(ny) * w + nx;
      const float nd = d + m.cost;
      if (nd < dist[j]) {
        dist[j] = nd;
        queue.push({nd, j});
      }
    }
  }
  return dist;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Curve one_segment(CurveSegment s) {
  Curve c;
  c.segments[0] = s;
  c.count = 1;
  c.length = std::fabs(s.length);
  return c;
}

// Node ids by cell: open addressing with linear probing (the search's hottest lookup).
class CellTable {
 public:
  CellTable() : keys_(1 << 14, kEmpty), values_(1 << 14) {}
  // The node of `cell`, or nullptr.
  std::uint32_t* find(std::uint64_t cell) {
    for (std::size_t i = slot(cell);; i = (i + 1) & (keys_.size() - 1)) {
      if (keys_[i] == cell) return &values_[i];
      if (keys_[i] == kEmpty) return nullptr;
    }
  }
  void insert(std::uint64_t cell, std::uint32_t node) {
    if (2 * (size_ + 1) > keys_.size()) grow();
    std::size_t i = slot(cell);
    while (keys_[i] != kEmpty) i = (i + 1) & (keys_.size() - 1);
    keys_[i] = cell;
    values_[i] = node;
    ++size_;
  }

 private:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};
  std::size_t slot(std::uint64_t cell) const {
    return static_cast<std::size_t>((cell * 0x9E3779B97F4A7C15ull) >> 20) & (keys_.size() - 1);
  }
  void grow() {
    std::vector<std::uint64_t> keys(keys_.size() * 2, kEmpty);
    std::vector<std::uint32_t> values(keys.size());
    keys.swap(keys_);
    values.swap(values_);
    size_ = 0;
    for (std::size_t i = 0; i < keys.size(); ++i) {
      if (keys[i] != kEmpty) insert(keys[i], values[i]);
    }
  }
  std::vector<std::uint64_t> keys_;
  std::vector<std::uint32_t> values_;
  std::size_t size_ = 0;
};

}  // namespace

double default_primitive_length(double turning_radius, int heading_bins) {
  const double bin_arc = turning_radius * 2 * kPi / heading_bins;
  return bin_arc * std::max(1.0, std::ceil(2 * kHalfDiagonal / bin_arc - 1e-9));
}

SearchConfig reference_search(const Vehicle& vehicle) {
  SearchConfig c;
  c.heading_bins = 2 * SearchConfig{}.heading_bins;
  c.primitive_length =
      default_primitive_length(vehicle.turning_radius, SearchConfig{}.heading_bins) / 2;
  c.goal = SearchGoal::kOptimal;
  c.heuristic_weight = 1.0;
  return c;
}

HybridAStar::HybridAStar(const core::OccupancyGrid& map, const Vehicle& vehicle,
                         const SearchConfig& config,
                         std::shared_ptr<const ClearanceField> clearance)
    : map_(map),
      vehicle_(vehicle),
      config_(config),
      space_(CarSteering(vehicle.motion(), vehicle.turning_radius)),
      checker_(space_.steering(),
               FootprintChecker(clearance_of(map, std::move(clearance)), vehicle.robot_radius)) {
  CGANRRT_CHECK(vehicle.is_car(), "HybridAStar needs a car, got the holonomic robot");
  CGANRRT_CHECK(config.heading_bins >= 8 && config.heading_bins <= 720,
                "heading_bins must be in [8, 720], got " << config.heading_bins);
  CGANRRT_CHECK(config.reverse_penalty >= 1 && std::isfinite(config.reverse_penalty),
                "reverse_penalty must be a finite number >= 1, got " << config.reverse_penalty);
  CGANRRT_CHECK(
      config.gear_change_penalty >= 0 && std::isfinite(config.gear_change_penalty),
      "gear_change_penalty must be a finite number >= 0, got " << config.gear_change_penalty);
  CGANRRT_CHECK(config.heuristic_weight >= 0 && std::isfinite(config.heuristic_weight),
                "heuristic_weight must be a finite number >= 0, got " << config.heuristic_weight);
  CGANRRT_CHECK(config.region_weight >= 0 && std::isfinite(config.region_weight),
                "region_weight must be a finite number >= 0, got " << config.region_weight);
  CGANRRT_CHECK(config.max_expansions >= 1,
                "max_expansions must be at least 1, got " << config.max_expansions);
  CGANRRT_CHECK(config.primitive_length >= 0 && std::isfinite(config.primitive_length),
                "primitive_length must be a finite number >= 0, got " << config.primitive_length);
  primitive_ = config.primitive_length > 0
                   ? config.primitive_length
                   : default_primitive_length(vehicle.turning_radius, config.heading_bins);
  stats_.primitive_length = primitive_;
  // The most a shortest curve exceeds its chord, in turning radii, rounded up from the largest
  // excess over 2 million random pose pairs (poses up to 100 radii apart):
  // 3.14 for Reeds-Shepp, 7.29 for Dubins.
  max_curve_excess_ =
      vehicle.turning_radius * (vehicle.kind == VehicleKind::kReedsShepp ? 3.2 : 7.3);
  const std::vector<int> gears =
      vehicle.kind == VehicleKind::kReedsShepp ? std::vector<int>{1, -1} : std::vector<int>{1};
  for (const int gear : gears) {
    for (const auto kind : {CurveSegment::kLeft, CurveSegment::kStraight, CurveSegment::kRight}) {
      primitives_.push_back({kind, gear * primitive_});
    }
  }
}

std::uint64_t HybridAStar::cell_of(const Pose2& p) const {
  const int k = config_.heading_bins;
  const int x = std::clamp(static_cast<int>(std::floor(p.x)), 0, map_.width() - 1);
  const int y = std::clamp(static_cast<int>(std::floor(p.y)), 0, map_.height() - 1);
  const int b =
      std::clamp(static_cast<int>(std::floor((wrap_angle(p.yaw) + kPi) / (2 * kPi) * k)), 0, k - 1);
  return (static_cast<std::uint64_t>(y) * map_.width() + x) * k + b;
}

void HybridAStar::build_field(const Pose2& goal) {
  const FootprintCells cells =
      footprint_cells(checker_.footprint().clearance(), vehicle_.robot_radius, kHeuristicCell);
  field_width_ = cells.width;
  field_ = grid_distances_16(cells.open, cells.width, cells.height,
                             static_cast<int>(std::floor(goal.x)) / kHeuristicCell,
                             static_cast<int>(std::floor(goal.y)) / kHeuristicCell);
}

double HybridAStar::h2d(const Pose2& p) const {
  const int x = std::clamp(static_cast<int>(std::floor(p.x)), 0, map_.width() - 1);
  const int y = std::clamp(static_cast<int>(std::floor(p.y)), 0, map_.height() - 1);
  const double d =
      field_[static_cast<std::size_t>(y / kHeuristicCell) * field_width_ + x / kHeuristicCell];
  if (!std::isfinite(d)) return kInf;
  // Each end lies within half a cell's diagonal of its cell's centre.
  return std::max(0.0, kHeuristicCell * (d / kGridExcess - 2 * kHalfDiagonal));
}

double HybridAStar::heuristic(const Pose2& p) const {
  const double h = h2d(p);
  if (!std::isfinite(h)) return kInf;
  // A curve is at most the chord plus a few turning radii longer (below), so where h2d exceeds
  // that, the curve's length cannot raise the maximum and is not computed. Leaving it out can
  // only lower the heuristic, never make it inadmissible.
  const double chord = std::hypot(p.x - goal_.x, p.y - goal_.y);
  if (h >= chord + max_curve_excess_) return h;
  return std::max(h, space_.steering().distance(p, goal_));
}

double HybridAStar::curve_cost(const Curve& curve, int gear) const {
  double cost = 0.0;
  for (std::size_t i = 0; i < curve.count; ++i) {
    const double s = curve.segments[i].length;
    if (s == 0) continue;
    const int g = s < 0 ? -1 : 1;
    cost += std::fabs(s) * (g < 0 ? config_.reverse_penalty : 1.0);
    if (gear != 0 && g != gear) cost += config_.gear_change_penalty;
    gear = g;
  }
  return cost;
}

PlanResult HybridAStar::solve(const Pose2& start, const Pose2& goal, const Termination& stop,
                              const core::Grid<float>* region) {
  SearchGuidance guidance;
  guidance.region = region;
  return solve(start, goal, stop, guidance);
}

PlanResult HybridAStar::solve(const Pose2& start, const Pose2& goal, const Termination& stop,
                              const SearchGuidance& guidance) {
  const core::Grid<float>* region = guidance.region;
  CGANRRT_CHECK(
      region == nullptr || (region->width() == map_.width() && region->height() == map_.height()),
      "HybridAStar: a " << region->width() << "x" << region->height() << " region for a "
                        << map_.width() << "x" << map_.height() << " map");
  const int bins = region != nullptr ? guidance.heading_bins : 0;
  CGANRRT_CHECK(bins == 0 || (guidance.heading_weight != nullptr &&
                              guidance.heading_weight->size() == region->size() * bins),
                "HybridAStar: the region's headings must hold " << bins << " weights a pixel");
  const auto t0 = std::chrono::steady_clock::now();
  // LoopState keeps a reference: the combined rule must outlive it.
  const Termination budget = stop | iterations(static_cast<std::size_t>(config_.max_expansions));
  LoopState loop(budget, start.point(), goal.point());
  PlanResult result;
  result.nodes = 1;
  goal_ = goal;
  stats_ = SearchStats{};
  stats_.primitive_length = primitive_;
  if (!checker_.state_free(start)) {
    result.status = PlanStatus::kInvalidStart;
    return result;
  }
  if (!checker_.state_free(goal)) {
    result.status = PlanStatus::kInvalidGoal;
    return result;
  }
  build_field(goal);
  stats_.heuristic_s = seconds_since(t0);

  std::vector<Node> nodes;
  CellTable cells;
  nodes.reserve(1 << 14);
  struct Entry {
    double f;  // g + weight h
    std::uint32_t node;
    bool operator>(const Entry& o) const { return f > o.f; }
  };
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  const double h0 = heuristic(start);
  if (!std::isfinite(h0)) {
    result.status = PlanStatus::kUnreachable;
    loop.finish(1, result);
    stats_.search_s = result.time_s - stats_.heuristic_s;
    result.search = stats_;
    return result;
  }
  // Whether a pose's heading is one of the region's at its pixel (any, where it has none).
  const auto heading_inside = [&](const Pose2& p, int x, int y) {
    if (bins == 0) return true;
    const float* h =
        guidance.heading_weight->data() +
        (static_cast<std::size_t>(y) * map_.width() + x) * static_cast<std::size_t>(bins);
    const float top = *std::max_element(h, h + bins);
    return top <= 0 || h[core::heading_bin(p.yaw, bins)] >= SearchGuidance::kHeadingInside * top;
  };
  // The heuristic's weight at a pose: region_weight outside the region.
  const auto weight = [&](const Pose2& p) {
    if (region == nullptr) return config_.heuristic_weight;
    const int x = std::clamp(static_cast<int>(std::floor(p.x)), 0, map_.width() - 1);
    const int y = std::clamp(static_cast<int>(std::floor(p.y)), 0, map_.height() - 1);
    return (*region)(x, y) > 0 && heading_inside(p, x, y) ? config_.heuristic_weight
                                                          : config_.region_weight;
  };
  const auto key = [&](const Node& n) { return n.g + weight(n.pose) * n.h; };
  const double w = std::max(config_.heuristic_weight, region ? config_.region_weight : 0.0);
  nodes.push_back({start, 0, 0.0, h0, 0, false, {}});
  cells.insert(cell_of(start), 0);
  open.push({key(nodes.back()), 0});

  double best_cost = kInf;
  std::uint32_t best_node = 0;
  Curve best_curve;
  double best_h = h0;
  std::size_t since_analytic = 0;
  bool done = false;
  const auto finish_length = [&](std::uint32_t v, const Curve& last) {
    double length = last.length;
    for (; v != 0; v = nodes[v].parent) length += std::fabs(nodes[v].primitive.length);
    return length;
  };

  bool over_budget = false;
  while (!done && !open.empty()) {
    if (!loop.next(nodes.size())) {
      over_budget = true;
      break;
    }
    const Entry top = open.top();
    open.pop();
    Node& n = nodes[top.node];
    if (n.closed || top.f != key(n)) continue;
    if (top.f >= best_cost) {  // nothing open can beat the best path
      stats_.proven = config_.goal == SearchGoal::kOptimal && w <= 1.0;
      break;
    }
    n.closed = true;
    const std::uint32_t id = top.node;
    const Pose2 here = n.pose;
    const double g = n.g;
    const int gear = n.gear;
    best_h = std::min(best_h, n.h);

    const bool optimal = config_.goal == SearchGoal::kOptimal;
    const double interval = std::max(config_.analytic_ratio, best_h / config_.analytic_ratio);
    if (optimal || static_cast<double>(++since_analytic) >= interval) {
      since_analytic = 0;
      ++stats_.analytic_tries;
      const Curve c = space_.edge(here, goal);
      const double cost = g + curve_cost(c, gear);
      if (cost < best_cost && checker_.edge_free(here, c)) {
        best_cost = cost;
        best_node = id;
        best_curve = c;
        loop.offer(finish_length(id, c), nodes.size(), result);
        // A shot that no penalty applies to ends the search at once (Smac's rule). A penalised
        // one is kept while the search looks for a cheaper way: the loop ends once no open node
        // can beat it. (The shot is the shortest curve, not the cheapest under penalties.)
        if (!optimal && cost <= g + c.length + 1e-9) done = true;
      }
    }
    if (done) break;

    const std::uint64_t here_cell = cell_of(here);
    // A node with a margin above the primitive length has every primitive free: a point an arc
    // of that length away is no farther (FootprintChecker's step rule, taken once for all).
    const bool all_free =
        checker_.footprint().margin(here.point()) >= primitive_ + FootprintChecker::kSkin;
    for (const CurveSegment& prim : primitives_) {
      const Curve c = one_segment(prim);
      const Pose2 next = space_.interpolate(here, c, c.length);
      const std::uint64_t cell = cell_of(next);
      if (cell == here_cell) continue;
      const int next_gear = prim.length < 0 ? -1 : 1;
      const double next_g = g + curve_cost(c, gear);
      std::uint32_t* const found = cells.find(cell);
      if (found != nullptr) {
        const Node& old = nodes[*found];
        if (old.closed || next_g >= old.g) continue;
      }
      if (!all_free && !checker_.edge_free(here, c)) continue;
      const double h = heuristic(next);
      if (!std::isfinite(h)) continue;
      const Node child{next, id, next_g, h, static_cast<std::int8_t>(next_gear), false, prim};
      std::uint32_t child_id;
      if (found != nullptr) {
        child_id = *found;
        nodes[child_id] = child;  // an open node: it has no children yet
      } else {
        child_id = static_cast<std::uint32_t>(nodes.size());
        nodes.push_back(child);
        cells.insert(cell, child_id);
      }
      open.push({key(child), child_id});
    }
  }

  loop.finish(nodes.size(), result);
  stats_.search_s = result.time_s - stats_.heuristic_s;
  stats_.expansions = result.iterations;
  result.search = stats_;
  if (!std::isfinite(best_cost)) {
    result.status = over_budget ? PlanStatus::kTimeout : PlanStatus::kExhausted;
    return result;
  }
  result.status = PlanStatus::kSolved;
  std::vector<std::uint32_t> chain;
  for (std::uint32_t v = best_node;; v = nodes[v].parent) {
    chain.push_back(v);
    if (v == 0) break;
  }
  std::reverse(chain.begin(), chain.end());
  result.length = best_curve.length;
  for (std::size_t i = 0; i < chain.size(); ++i) {
    const Node& v = nodes[chain[i]];
    result.path.push_back(v.pose);
    if (i > 0) {
      result.curves.push_back(one_segment(v.primitive));
      result.length += std::fabs(v.primitive.length);
    }
  }
  result.path.push_back(goal);
  result.curves.push_back(best_curve);
  return result;
}

}  // namespace cganrrt::planner
