#include "cganrrt/planner/space_tree.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cganrrt::planner {
namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

CarTree::CarTree(const CarSpace& space, int width, int height)
    : space_(space), tree_(width, height) {
  for (int b = 0; b < kHeadingBins; ++b) bins_.push_back({PointIndex(width, height), {}});
}

int CarTree::bin_of(double yaw) {
  const int b = static_cast<int>(std::floor((wrap_angle(yaw) + kPi) / (2 * kPi) * kHeadingBins));
  return std::clamp(b, 0, kHeadingBins - 1);
}

double CarTree::bin_bound(double yaw, int b) const {
  const double width = 2 * kPi / kHeadingBins;
  const double centre = -kPi + (b + 0.5) * width;
  const double turn = std::max(0.0, std::fabs(wrap_angle(yaw - centre)) - width / 2);
  return space_.steering().turning_radius() * turn;
}

void CarTree::reset(const State& root) {
  tree_.reset(root.point());
  yaw_.assign(1, root.yaw);
  curve_.assign(1, Curve{});
  for (Bin& bin : bins_) {
    bin.index.clear();
    bin.nodes.clear();
  }
  Bin& bin = bins_[bin_of(root.yaw)];
  bin.index.insert(root.point());
  bin.nodes.push_back(0);
}

NodeId CarTree::add(const State& s, NodeId parent, double cost, const Edge& edge) {
  const NodeId id = tree_.add(s.point(), parent, cost);
  yaw_.push_back(s.yaw);
  curve_.push_back(edge);
  Bin& bin = bins_[bin_of(s.yaw)];
  bin.index.insert(s.point());
  bin.nodes.push_back(id);
  return id;
}

NodeId CarTree::nearest(const State& q, Edge& to_q) const {
  tree_.nearest_k(q.point(), kNearestCandidates, bounded_);
  for (auto& [key, v] : bounded_) key = space_.bound(state(v), q);
  // The shortest curve among them, in the order of their bounds until a bound reaches the best
  // found.
  std::sort(bounded_.begin(), bounded_.end());
  NodeId best = kNoNode;
  double best_length = std::numeric_limits<double>::infinity();
  for (const auto& [lower, v] : bounded_) {
    if (lower >= best_length) break;
    const Curve c = space_.edge(state(v), q);
    if (c.length < best_length) {
      best_length = c.length;
      best = v;
      to_q = c;
    }
  }
  return best;
}

}  // namespace cganrrt::planner
