#include "cganrrt/planner/car_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "cganrrt/core/distances.hpp"
#include "cganrrt/core/error.hpp"
#include "cganrrt/planner/loop_state.hpp"

namespace cganrrt::planner {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr float kInfF = std::numeric_limits<float>::infinity();

}  // namespace

double UniformHeading::sample(core::Point2 /*at*/, const SampleContext& /*ctx*/, core::Rng& rng) {
  return (2 * rng.uniform() - 1) * kPi;
}

double HandoverHeading::sample(core::Point2 at, const SampleContext& ctx, core::Rng& rng) {
  HeadingSampler* const next = next_.get();
  if (next == nullptr) return first_.sample(at, ctx, rng);
  served_ = true;
  return next->sample(at, ctx, rng);
}

HistogramHeading::HistogramHeading(int width, int height, int bins,
                                   const std::vector<float>& weight, double share)
    : width_(width), height_(height), bins_(bins), weight_(weight), share_(share) {
  CGANRRT_CHECK(bins > 0 && weight.size() == static_cast<std::size_t>(width) * height * bins,
                "HistogramHeading: " << weight.size() << " weights for a " << width << "x" << height
                                     << " map of " << bins << " bins");
  CGANRRT_CHECK(share >= 0 && share <= 1,
                "HistogramHeading: share must be in [0, 1], got " << share);
}

double HistogramHeading::sample(core::Point2 at, const SampleContext& ctx, core::Rng& rng) {
  if (rng.uniform() >= share_) return uniform_.sample(at, ctx, rng);
  const int x = std::clamp(static_cast<int>(at.x), 0, width_ - 1);
  const int y = std::clamp(static_cast<int>(at.y), 0, height_ - 1);
  const float* w = weight_.data() + (static_cast<std::size_t>(y) * width_ + x) * bins_;
  double total = 0;
  for (int k = 0; k < bins_; ++k) total += w[k];
  if (!(total > 0)) return uniform_.sample(at, ctx, rng);
  double pick = rng.uniform() * total;
  int k = 0;
  while (k < bins_ - 1 && pick >= w[k]) pick -= w[k++];
  const double bin = 2 * kPi / bins_;
  return wrap_angle((k + rng.uniform() - 0.5) * bin);
}

FlowHeading::FlowHeading(const core::OccupancyGrid& region, core::Point2 goal,
                         FlowHeadingOptions options)
    : width_(region.width()), height_(region.height()), options_(options) {
  CGANRRT_CHECK(options.share >= 0 && options.share <= 1,
                "FlowHeading: share must be in [0, 1], got " << options.share);
  CGANRRT_CHECK(options.jitter >= 0 && options.jitter <= kPi,
                "FlowHeading: jitter must be in [0, pi], got " << options.jitter);
  distance_ = core::grid_distances(region, static_cast<int>(std::floor(goal.x)),
                                   static_cast<int>(std::floor(goal.y)));
}

std::optional<double> FlowHeading::way(int x, int y) const {
  const auto distance = [this](int px, int py) {
    if (px < 0 || py < 0 || px >= width_ || py >= height_) return kInfF;
    return distance_[static_cast<std::size_t>(py) * width_ + px];
  };
  const float here = distance(x, y);
  if (!std::isfinite(here)) return std::nullopt;
  // One component of the distance's gradient: central where both neighbours reach the goal,
  // one-sided where one does, 0 where neither does (a corridor one pixel wide).
  const auto slope = [here](float before, float after) -> double {
    const bool b = std::isfinite(before);
    const bool a = std::isfinite(after);
    if (b && a) return 0.5 * (static_cast<double>(after) - before);
    if (a) return static_cast<double>(after) - here;
    if (b) return static_cast<double>(here) - before;
    return 0.0;
  };
  const double gx = slope(distance(x - 1, y), distance(x + 1, y));
  const double gy = slope(distance(x, y - 1), distance(x, y + 1));
  if (gx == 0 && gy == 0) return std::nullopt;  // the goal's pixel
  return std::atan2(-gy, -gx);
}

double FlowHeading::sample(core::Point2 at, const SampleContext& ctx, core::Rng& rng) {
  if (rng.uniform() >= options_.share) return uniform_.sample(at, ctx, rng);
  const std::optional<double> w =
      way(static_cast<int>(std::floor(at.x)), static_cast<int>(std::floor(at.y)));
  if (!w) return uniform_.sample(at, ctx, rng);
  return wrap_angle(*w + (2 * rng.uniform() - 1) * options_.jitter);
}

CarPlanner::CarPlanner(const core::OccupancyGrid& map, const Vehicle& vehicle,
                       const PlannerConfig& config, std::shared_ptr<const ClearanceField> clearance)
    : map_(map),
      vehicle_(vehicle),
      config_(config),
      steering_(vehicle.motion(), vehicle.turning_radius),
      checker_(clearance_of(map, std::move(clearance)), vehicle.robot_radius),
      tree_(map.width(), map.height()) {
  for (int b = 0; b < kHeadingBins; ++b)
    bins_.push_back({PointIndex(map.width(), map.height()), {}});
  CGANRRT_CHECK(vehicle.is_car(), "CarPlanner needs a car, got the holonomic robot");
  CGANRRT_CHECK(config.step_size > 0, "step_size must be positive, got " << config.step_size);
  // gamma* = 2 (1 + 1/d)^(1/d) (mu / zeta_d)^(1/d), d = 3, mu = free area x 2 pi R (the heading in
  // arc length at the turning radius), zeta_3 = 4/3 pi.
  const double mu = static_cast<double>(map.free_cell_count()) * 2 * kPi * vehicle.turning_radius;
  gamma_ = config.rewire_factor * 2 * std::cbrt(4.0 / 3.0) * std::cbrt(mu / (4.0 / 3.0 * kPi));
}

int CarPlanner::bin_of(double yaw) const {
  const int b = static_cast<int>(std::floor((wrap_angle(yaw) + kPi) / (2 * kPi) * kHeadingBins));
  return std::clamp(b, 0, kHeadingBins - 1);
}

double CarPlanner::heading_bound(double a, double b) const {
  return vehicle_.turning_radius * std::fabs(wrap_angle(a - b));
}

double CarPlanner::curve_lower_bound(const Pose2& a, const Pose2& b) const {
  return std::max(core::distance(a.point(), b.point()), heading_bound(a.yaw, b.yaw));
}

NodeId CarPlanner::add(const Pose2& p, NodeId parent, double cost, const Curve& curve) {
  const NodeId id = tree_.add(p.point(), parent, cost);
  yaw_.push_back(p.yaw);
  curve_.push_back(curve);
  Bin& bin = bins_[bin_of(p.yaw)];
  bin.index.insert(p.point());
  bin.nodes.push_back(id);
  return id;
}

void CarPlanner::seed(PlanResult path) { seed_ = std::move(path); }

template <class Visit>
void CarPlanner::for_each_near(const Pose2& q, double radius, Visit&& visit) const {
  // The bins by their heading bound: the smallest turn from q's heading into the bin's range.
  const double width = 2 * kPi / kHeadingBins;
  std::array<std::pair<double, int>, kHeadingBins> order;
  for (int b = 0; b < kHeadingBins; ++b) {
    const double centre = -kPi + (b + 0.5) * width;
    const double turn = std::max(0.0, std::fabs(wrap_angle(q.yaw - centre)) - width / 2);
    order[b] = {vehicle_.turning_radius * turn, b};
  }
  std::sort(order.begin(), order.end());
  for (const auto& [bin_bound, b] : order) {
    if (bin_bound > radius) break;
    const Bin& bin = bins_[b];
    bin.index.for_each_within(q.point(), radius, [&](std::uint32_t local, double d2) {
      const NodeId v = bin.nodes[local];
      const double lower = std::max(std::sqrt(d2), heading_bound(yaw_[v], q.yaw));
      if (lower <= radius) visit(v, lower);
    });
  }
}

NodeId CarPlanner::nearest(const Pose2& q, Curve& curve) const {
  // The candidates: the kNearestCandidates nodes nearest to q in the plane.
  tree_.nearest_k(q.point(), kNearestCandidates, bounded_);
  for (auto& [key, v] : bounded_) key = curve_lower_bound(pose(v), q);
  // The shortest curve among them, in the order of their lower bounds until a bound reaches the
  // best found.
  std::sort(bounded_.begin(), bounded_.end());
  NodeId best = kNoNode;
  double best_length = kInf;
  for (const auto& [lower, v] : bounded_) {
    if (lower >= best_length) break;
    const Curve c = steering_.shortest(pose(v), q);
    if (c.length < best_length) {
      best_length = c.length;
      best = v;
      curve = c;
    }
  }
  return best;
}

PlanResult CarPlanner::solve(const Pose2& start, const Pose2& goal_pose, Sampler& sampler,
                             HeadingSampler& headings, core::Rng& rng, const Termination& stop) {
  LoopState loop(stop, start.point(), goal_pose.point());
  PlanResult result;
  tree_.reset(start.point());
  yaw_.assign(1, start.yaw);
  curve_.assign(1, Curve{});
  for (Bin& bin : bins_) {
    bin.index.clear();
    bin.nodes.clear();
  }
  bins_[bin_of(start.yaw)].index.insert(start.point());
  bins_[bin_of(start.yaw)].nodes.push_back(0);
  if (!checker_.pose_free(start)) {
    result.status = PlanStatus::kInvalidStart;
    result.nodes = 1;
    return result;
  }
  if (!checker_.pose_free(goal_pose)) {
    result.status = PlanStatus::kInvalidGoal;
    result.nodes = 1;
    return result;
  }

  const double step = config_.step_size;
  const double goal_reach = std::max(config_.goal_radius, 2 * step);
  NodeId goal = kNoNode;

  // A node near the goal joins the goal pose to the tree by the exact curve, or re-parents it.
  const auto try_goal = [&](NodeId v) {
    if (v == goal || core::distance(tree_.point(v), goal_pose.point()) > goal_reach) return;
    const Curve c = steering_.shortest(pose(v), goal_pose);
    const double cost = tree_.cost(v) + c.length;
    if (goal != kNoNode && cost >= tree_.cost(goal)) return;
    if (!checker_.curve_free(steering_, pose(v), c, c.length)) return;
    if (goal == kNoNode) {
      goal = add(goal_pose, v, cost, c);
    } else {
      tree_.reparent(goal, v, cost);
      curve_[goal] = c;
    }
  };
  // The nodes inside the goal set (goal_radius and goal_yaw_tolerance); rewiring lowers their
  // costs, so the cheapest of them and the goal node is looked up when it is needed.
  const double yaw_tolerance = config_.goal_yaw_tolerance * kPi / 180;
  std::vector<NodeId> arrived;
  const auto arrive = [&](NodeId v) {
    if (yaw_tolerance > 0 && v != goal &&
        core::distance(tree_.point(v), goal_pose.point()) <= config_.goal_radius &&
        std::fabs(wrap_angle(yaw_[v] - goal_pose.yaw)) <= yaw_tolerance) {
      arrived.push_back(v);
    }
  };
  const auto solution = [&] {
    NodeId best = goal;
    for (const NodeId v : arrived) {
      if (best == kNoNode || tree_.cost(v) < tree_.cost(best)) best = v;
    }
    return best;
  };
  const auto record = [&] {
    if (const NodeId s = solution(); s != kNoNode) loop.offer(tree_.cost(s), tree_.size(), result);
  };

  struct Candidate {
    NodeId node;
    double cost;  // cost-to-come of the new pose through this node
    Curve curve;
    bool checked;
  };
  std::vector<Candidate> candidates;
  struct Near {
    double key;    // cost-to-come through the node, by the lower bound
    double lower;  // the lower bound of the curve length between the node and the new pose
    NodeId node;
  };
  std::vector<Near> near;

  if (seed_) {
    const PlanResult& seed = *seed_;
    CGANRRT_CHECK(seed.path.size() >= 2 && seed.headings.size() == seed.path.size() &&
                      seed.curves.size() + 1 == seed.path.size(),
                  "CarPlanner::seed needs a solved car path");
    CGANRRT_CHECK(seed.path.front() == start.point() && seed.path.back() == goal_pose.point(),
                  "CarPlanner::seed: the path does not join this start and goal");
    NodeId prev = 0;
    for (std::size_t i = 1; i < seed.path.size(); ++i) {
      const Pose2 p{seed.path[i].x, seed.path[i].y, seed.headings[i]};
      const Curve& c = seed.curves[i - 1];
      if (i + 1 == seed.path.size()) {
        goal = add(goal_pose, prev, tree_.cost(prev) + c.length, c);
      } else {
        prev = add(p, prev, tree_.cost(prev) + c.length, c);
      }
    }
    seed_.reset();
  }
  try_goal(0);
  record();
  while (loop.next(tree_.size())) {
    const SampleContext& ctx = loop.context();
    const core::Point2 x = sampler.sample(ctx, rng);
    const double yaw = x == goal_pose.point() ? goal_pose.yaw : headings.sample(x, ctx, rng);
    const Pose2 q{x.x, x.y, yaw};
    Curve to_q;
    const NodeId from = nearest(q, to_q);
    const double length = std::min(step, to_q.length);
    if (!(length > 0) || !checker_.curve_free(steering_, pose(from), to_q, length)) continue;
    const Pose2 p = steering_.pose_at(pose(from), to_q, length);
    // The steered piece as a curve of its own: the first `length` of to_q (a prefix of a
    // shortest curve is a shortest curve).
    Curve piece;
    double left = length;
    for (std::size_t i = 0; i < to_q.count && left > 0; ++i) {
      const double part = std::min(std::fabs(to_q.segments[i].length), left);
      piece.segments[piece.count++] = {to_q.segments[i].kind,
                                       to_q.segments[i].length < 0 ? -part : part};
      left -= part;
    }
    piece.length = length;

    NodeId id = kNoNode;
    if (config_.connection == Connection::kRrt) {
      id = add(p, from, tree_.cost(from) + length, piece);
    } else {
      const double count = static_cast<double>(tree_.size() + 1);
      const double radius = std::min(gamma_ * std::cbrt(std::log(count) / count), 2 * step);
      // The neighbours with a lower bound of their curve to p, cheapest bound first. Exact curves
      // are computed only where the bound could still win: a parent must beat the steered-from
      // node (free already), a rewired neighbour its own cost.
      near.clear();
      for_each_near(p, radius, [&](NodeId v, double lower) {
        if (v != from) near.push_back({tree_.cost(v) + lower, lower, v});
      });
      std::sort(near.begin(), near.end(),
                [](const Near& a, const Near& b) { return a.key < b.key; });
      const double ceiling = tree_.cost(from) + length;
      candidates.clear();
      candidates.push_back({from, ceiling, piece, true});
      for (const Near& n : near) {
        if (n.key >= ceiling) break;
        const Curve c = steering_.shortest(pose(n.node), p);
        const double cost = tree_.cost(n.node) + c.length;
        if (c.length <= radius && cost < ceiling) candidates.push_back({n.node, cost, c, false});
      }
      std::sort(candidates.begin(), candidates.end(),
                [](const Candidate& a, const Candidate& b) { return a.cost < b.cost; });
      const Candidate* parent = nullptr;
      for (Candidate& c : candidates) {
        if (c.checked || checker_.curve_free(steering_, pose(c.node), c.curve, c.curve.length)) {
          parent = &c;
          break;
        }
      }
      id = add(p, parent->node, parent->cost, parent->curve);
      // Rewire: a neighbour reached more cheaply through the new node moves under it.
      const double cost_p = tree_.cost(id);
      for (const Near& n : near) {
        if (n.node == parent->node || cost_p + n.lower >= tree_.cost(n.node)) continue;
        const Curve c = steering_.shortest(p, pose(n.node));
        const double cost = cost_p + c.length;
        if (c.length > radius || cost >= tree_.cost(n.node)) continue;
        if (!checker_.curve_free(steering_, p, c, c.length)) continue;
        tree_.reparent(n.node, id, cost);
        curve_[n.node] = c;
      }
    }
    try_goal(id);
    arrive(id);
    record();
  }

  loop.finish(tree_.size(), result);
  const NodeId end = solution();
  if (end == kNoNode) {
    result.status = PlanStatus::kTimeout;
    return result;
  }
  result.status = PlanStatus::kSolved;
  result.length = tree_.cost(end);
  std::vector<NodeId> chain;
  for (NodeId v = end; v != kNoNode; v = tree_.parent(v)) chain.push_back(v);
  std::reverse(chain.begin(), chain.end());
  for (std::size_t i = 0; i < chain.size(); ++i) {
    result.path.push_back(tree_.point(chain[i]));
    result.headings.push_back(yaw_[chain[i]]);
    if (i > 0) result.curves.push_back(curve_[chain[i]]);
  }
  return result;
}

std::vector<core::Path> CarPlanner::tree_curves(double spacing) const {
  std::vector<core::Path> out;
  out.reserve(tree_.size());
  for (NodeId v = 1; v < tree_.size(); ++v) {
    const Pose2 from = pose(tree_.parent(v));
    const Curve& c = curve_[v];
    core::Path line{from.point()};
    const int pieces = std::max(1, static_cast<int>(std::ceil(c.length / spacing)));
    for (int k = 1; k <= pieces; ++k) {
      line.push_back(steering_.pose_at(from, c, c.length * k / pieces).point());
    }
    out.push_back(std::move(line));
  }
  return out;
}

std::vector<DensePose> dense_path(const CarSteering& steering, const PlanResult& result,
                                  double spacing) {
  std::vector<DensePose> out;
  if (result.path.empty()) return out;
  CGANRRT_CHECK(result.headings.size() == result.path.size() &&
                    result.curves.size() + 1 == result.path.size(),
                "dense_path needs a car result (headings and curves for every point)");
  const auto pose = [&](std::size_t i) {
    return Pose2{result.path[i].x, result.path[i].y, result.headings[i]};
  };
  out.push_back({pose(0), 1});
  for (std::size_t i = 0; i < result.curves.size(); ++i) {
    const Curve& c = result.curves[i];
    // Each segment on its own, so that every cusp (a change of gear) is a pose of the path.
    double s0 = 0.0;
    for (std::size_t k = 0; k < c.count; ++k) {
      const double len = std::fabs(c.segments[k].length);
      const int pieces = std::max(1, static_cast<int>(std::ceil(len / spacing)));
      for (int j = 1; j <= pieces; ++j) {
        DensePose d;
        d.pose = steering.pose_at(pose(i), c, s0 + len * j / pieces);
        d.gear = c.segments[k].length < 0 ? -1 : 1;
        out.push_back(d);
      }
      s0 += len;
    }
    out.back().pose = pose(i + 1);  // the waypoint itself, free of rounding
  }
  if (!out.empty() && out.size() > 1) out.front().gear = out[1].gear;
  return out;
}

}  // namespace cganrrt::planner
