#pragma once

#include <cstdint>
#include <vector>

#include "cganrrt/core/geometry.hpp"

namespace cganrrt::planner {

// Dynamic nearest-neighbour and radius index for 2-D points inside a known box, built for RRT
// trees: points arrive one at a time and are never removed. Uniform buckets whose size halves as
// the point count grows (amortised O(1) insertion); nearest is an exact ring search, radius a
// scan of the covered buckets. Exact: tested against brute force.
class PointIndex {
 public:
  // Box [0, width] x [0, height]; buckets never get smaller than min_cell.
  PointIndex(double width, double height, double min_cell = 2.0);

  void clear();
  // Returns the new point's id (ids count up from 0).
  std::uint32_t insert(core::Point2 p);
  std::size_t size() const { return entries_.size(); }
  core::Point2 point(std::uint32_t id) const { return entries_[id].p; }

  // Id of a closest point to q; the index must not be empty.
  std::uint32_t nearest(core::Point2 q) const;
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
    for (int rr = r_lo; rr <= r_hi; ++rr) {
      const std::int32_t* heads = &head_[static_cast<std::size_t>(rr) * cols_];
      for (int c = c_lo; c <= c_hi; ++c) {
        for (std::int32_t i = heads[c]; i >= 0; i = entries_[i].next) {
          const double d2 = core::squared_distance(entries_[i].p, q);
          if (d2 <= r2) visit(static_cast<std::uint32_t>(i), d2);
        }
      }
    }
  }

 private:
  void rebuild(double cell);
  int col(double x) const {
    const int c = static_cast<int>(x * inv_cell_);
    return c < 0 ? 0 : (c >= cols_ ? cols_ - 1 : c);
  }
  int row(double y) const {
    const int r = static_cast<int>(y * inv_cell_);
    return r < 0 ? 0 : (r >= rows_ ? rows_ - 1 : r);
  }

  double width_;
  double height_;
  double min_cell_;
  double cell_ = 0.0;
  double inv_cell_ = 0.0;
  int cols_ = 0;
  int rows_ = 0;
  struct Entry {
    core::Point2 p;
    std::int32_t next;  // next point in the same bucket, -1 ends
  };
  std::vector<Entry> entries_;      // by id; point and link share a cache line
  std::vector<std::int32_t> head_;  // first point of each bucket, -1 if empty
};

}  // namespace cganrrt::planner
