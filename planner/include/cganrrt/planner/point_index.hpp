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
  void within(core::Point2 q, double r, std::vector<std::uint32_t>& out) const;

 private:
  void rebuild(double cell);
  int col(double x) const;
  int row(double y) const;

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
