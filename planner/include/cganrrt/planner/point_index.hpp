#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "cganrrt/core/geometry.hpp"

namespace cganrrt::planner {

// Dynamic nearest-neighbour and radius index for 2-D points inside a known box, built for RRT
// trees: points arrive one at a time and are never removed. Uniform buckets whose size halves as
// the point count grows; nearest is an exact ring search, radius a scan of the covered buckets.
// Most points live in one array sorted by bucket (row-major), so the buckets of a row that a
// query covers are one contiguous run of memory; points inserted since the last compaction wait
// in small per-bucket arrays, and a compaction (when they reach a quarter of the sorted ones)
// merges them in: amortised O(1) per insertion. Exact: tested against brute force.
class PointIndex {
 public:
  // Box [0, width] x [0, height]; buckets never get smaller than min_cell.
  PointIndex(double width, double height, double min_cell = 2.0);

  void clear();
  // Returns the new point's id (ids count up from 0).
  std::uint32_t insert(core::Point2 p);
  std::size_t size() const { return points_.size(); }
  core::Point2 point(std::uint32_t id) const { return points_[id]; }

  // Id of a closest point to q; the index must not be empty.
  std::uint32_t nearest(core::Point2 q) const;
  // The k points nearest to q (all of them when there are fewer), as (squared distance, id)
  // pairs in `out` (replaced), ascending: the k least pairs in that order, so ties go to the
  // smaller id. An exact ring search, like nearest.
  void nearest_k(core::Point2 q, std::size_t k,
                 std::vector<std::pair<double, std::uint32_t>>& out) const;
  // Appends to `out` the ids of all points within distance r of q (inclusive).
  void within(core::Point2 q, double r, std::vector<std::uint32_t>& out) const {
    for_each_within(q, r, [&](std::uint32_t id, double) { out.push_back(id); });
  }
  // Calls visit(id, squared distance) for every point within distance r of q (inclusive).
  template <class Visit>
  void for_each_within(core::Point2 q, double r, Visit&& visit) const {
    const double r2 = r * r;
    const int c_lo = col(q.x - r);
    const int c_hi = col(q.x + r);
    const int r_lo = row(q.y - r);
    const int r_hi = row(q.y + r);
    const auto test = [&](const Slot& s) {
      const double d2 = core::squared_distance(s.p, q);
      if (d2 <= r2) visit(s.id, d2);
    };
    for (int rr = r_lo; rr <= r_hi; ++rr) {
      const std::size_t b0 = static_cast<std::size_t>(rr) * cols_ + c_lo;
      const std::size_t b1 = static_cast<std::size_t>(rr) * cols_ + c_hi;
      const Slot* const end = packed_.data() + start_[b1 + 1];
      for (const Slot* s = packed_.data() + start_[b0]; s != end; ++s) test(*s);
      for (std::size_t b = b0; b <= b1; ++b) {
        for (const Slot& s : recent_[b]) test(s);
      }
    }
  }

 private:
  struct Slot {
    core::Point2 p;
    std::uint32_t id;
  };

  void rebuild(double cell);
  void compact();
  int col(double x) const {
    const int c = static_cast<int>(x * inv_cell_);
    return c < 0 ? 0 : (c >= cols_ ? cols_ - 1 : c);
  }
  int row(double y) const {
    const int r = static_cast<int>(y * inv_cell_);
    return r < 0 ? 0 : (r >= rows_ ? rows_ - 1 : r);
  }
  std::size_t bucket_of(core::Point2 p) const {
    return static_cast<std::size_t>(row(p.y)) * cols_ + col(p.x);
  }
  // Visits the points bucket ring by bucket ring around q's bucket; after each ring, stops when
  // done(gap) says so, gap being a distance from q that every point not yet visited lies beyond
  // (<= 0 while the rings have not left the box on any side).
  template <class Visit, class Done>
  void for_each_ring(core::Point2 q, Visit&& visit, Done&& done) const;
  template <class Visit>
  void for_each_in_bucket(std::size_t b, Visit&& visit) const {
    for (std::uint32_t i = start_[b]; i < start_[b + 1]; ++i) visit(packed_[i]);
    for (const Slot& s : recent_[b]) visit(s);
  }

  double width_;
  double height_;
  double min_cell_;
  double cell_ = 0.0;
  double inv_cell_ = 0.0;
  int cols_ = 0;
  int rows_ = 0;
  std::vector<core::Point2> points_;       // by id
  std::vector<Slot> packed_;               // points up to the last compaction, by bucket
  std::vector<std::uint32_t> start_;       // bucket b's packed points: [start_[b], start_[b+1])
  std::vector<std::vector<Slot>> recent_;  // per bucket, points since the last compaction
  std::size_t recent_count_ = 0;
};

}  // namespace cganrrt::planner
