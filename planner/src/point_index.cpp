#include "cganrrt/planner/point_index.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cganrrt/core/error.hpp"

namespace cganrrt::planner {
namespace {
constexpr double kInitialCell = 32.0;
constexpr std::size_t kMaxMeanPerBucket = 2;
constexpr std::size_t kRecentShare = 4;  // compact when recent points exceed packed / 4
constexpr std::size_t kMinRecent = 64;
}  // namespace

PointIndex::PointIndex(double width, double height, double min_cell)
    : width_(width), height_(height), min_cell_(min_cell) {
  CGANRRT_CHECK(width > 0 && height > 0 && min_cell > 0,
                "bad index box " << width << "x" << height << ", min cell " << min_cell);
  clear();
}

void PointIndex::clear() {
  points_.clear();
  rebuild(std::max(min_cell_, std::min(kInitialCell, std::max(width_, height_))));
}

void PointIndex::rebuild(double cell) {
  cell_ = cell;
  inv_cell_ = 1.0 / cell;
  cols_ = std::max(1, static_cast<int>(std::ceil(width_ / cell)));
  rows_ = std::max(1, static_cast<int>(std::ceil(height_ / cell)));
  recent_.assign(static_cast<std::size_t>(cols_) * static_cast<std::size_t>(rows_), {});
  compact();
}

void PointIndex::compact() {
  // Counting sort of all points by bucket; ids ascend within a bucket.
  const std::size_t buckets = recent_.size();
  start_.assign(buckets + 1, 0);
  for (const core::Point2& p : points_) ++start_[bucket_of(p) + 1];
  for (std::size_t b = 0; b < buckets; ++b) start_[b + 1] += start_[b];
  packed_.resize(points_.size());
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < points_.size(); ++i) {
    packed_[fill[bucket_of(points_[i])]++] = {points_[i], static_cast<std::uint32_t>(i)};
  }
  for (auto& r : recent_) r.clear();
  recent_count_ = 0;
}

std::uint32_t PointIndex::insert(core::Point2 p) {
  const auto id = static_cast<std::uint32_t>(points_.size());
  points_.push_back(p);
  recent_[bucket_of(p)].push_back({p, id});
  ++recent_count_;
  if (points_.size() > kMaxMeanPerBucket * recent_.size() && cell_ * 0.5 >= min_cell_) {
    rebuild(cell_ * 0.5);
  } else if (recent_count_ > kMinRecent && recent_count_ * kRecentShare > packed_.size()) {
    compact();
  }
  return id;
}

template <class Visit, class Done>
void PointIndex::for_each_ring(core::Point2 q, Visit&& visit, Done&& done) const {
  const int c0 = col(q.x);
  const int r0 = row(q.y);
  const auto scan = [&](int c, int r) {
    for_each_in_bucket(static_cast<std::size_t>(r) * cols_ + c, visit);
  };
  const int max_ring = std::max({c0, cols_ - 1 - c0, r0, rows_ - 1 - r0});
  for (int k = 0; k <= max_ring; ++k) {
    const int r_lo = r0 - k;
    const int r_hi = r0 + k;
    const int c_lo = std::max(c0 - k, 0);
    const int c_hi = std::min(c0 + k, cols_ - 1);
    if (r_lo >= 0) {
      for (int c = c_lo; c <= c_hi; ++c) scan(c, r_lo);
    }
    if (r_hi < rows_ && k > 0) {
      for (int c = c_lo; c <= c_hi; ++c) scan(c, r_hi);
    }
    const int rr_lo = std::max(r_lo + 1, 0);
    const int rr_hi = std::min(r_hi - 1, rows_ - 1);
    if (c0 - k >= 0 && k > 0) {
      for (int r = rr_lo; r <= rr_hi; ++r) scan(c0 - k, r);
    }
    if (c0 + k < cols_ && k > 0) {
      for (int r = rr_lo; r <= rr_hi; ++r) scan(c0 + k, r);
    }
    // Every point outside rings 0..k lies beyond the block's border.
    const double gap = std::min({q.x - (c0 - k) * cell_, (c0 + k + 1) * cell_ - q.x,
                                 q.y - (r0 - k) * cell_, (r0 + k + 1) * cell_ - q.y});
    if (done(gap)) return;
  }
}

std::uint32_t PointIndex::nearest(core::Point2 q) const {
  CGANRRT_CHECK(!points_.empty(), "nearest() on an empty index");
  double best = std::numeric_limits<double>::infinity();
  std::int64_t best_id = -1;
  for_each_ring(
      q,
      [&](const Slot& s) {
        const double d = core::squared_distance(s.p, q);
        if (d < best || (d == best && s.id < best_id)) {
          best = d;
          best_id = s.id;
        }
      },
      [&](double gap) { return best_id >= 0 && gap > 0 && best <= gap * gap; });
  return static_cast<std::uint32_t>(best_id);
}

void PointIndex::nearest_k(core::Point2 q, std::size_t k,
                           std::vector<std::pair<double, std::uint32_t>>& out) const {
  // A max-heap of the k least pairs seen.
  out.clear();
  if (k == 0) return;
  for_each_ring(
      q,
      [&](const Slot& s) {
        const std::pair<double, std::uint32_t> e{core::squared_distance(s.p, q), s.id};
        if (out.size() < k) {
          out.push_back(e);
          std::push_heap(out.begin(), out.end());
        } else if (e < out.front()) {
          std::pop_heap(out.begin(), out.end());
          out.back() = e;
          std::push_heap(out.begin(), out.end());
        }
      },
      // Strictly inside the gap: a point beyond it at the same distance could have a smaller id.
      [&](double gap) { return out.size() == k && gap > 0 && out.front().first < gap * gap; });
  std::sort_heap(out.begin(), out.end());
}

}  // namespace cganrrt::planner
