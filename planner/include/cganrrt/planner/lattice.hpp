#pragma once

// A heading-aware lattice for a car: states (pixel x, pixel y, heading bin k of K) and motions of
// one heading bin's arc (or straight) forward, and backward for a car that reverses. Two Dijkstra
// searches over it, from the start and toward the goal, give the heading-aware corridor: the
// states through which a lattice path is within a slack of the best, projected to pixels with a
// heading histogram each. It is the classical baseline for learned guidance of a car, and its best
// path's length is a reference cost.
//
// A motion from the centre of pixel p with heading bin k drives an arc of length s = R * 2 pi / K
// (one bin's turn at the turning radius R), or a straight line of the same length, and lands in
// the pixel holding its end, with the end's heading bin. Ends snap to pixel centres, so lattice
// paths are approximate: a corridor to sample from and a reference, not a path to drive.
#include <cstdint>
#include <memory>
#include <vector>

#include "cganrrt/core/grid.hpp"
#include "cganrrt/core/occupancy.hpp"
#include "cganrrt/planner/tree_planner.hpp"

namespace cganrrt::planner {

struct LatticeCorridor {
  core::Grid<float> weight;      // 1 on pixels of the corridor, else 0
  int headings = 0;              // K
  std::vector<float> histogram;  // per pixel, K weights (pixel-major): the corridor's headings
  double best_cost = 0;          // the lattice's shortest start-to-goal path (px); +inf if none
};

class CarLattice {
 public:
  // 5-degree heading bins: the reference's and the heading-aware corridor's default.
  static constexpr int kDefaultHeadings = 72;

  // Throws core::Error for a non-car vehicle or headings outside [8, 360]. `clearance` as for
  // TreePlanner: the map's own field, shared, or none (one is built).
  CarLattice(const core::OccupancyGrid& map, const Vehicle& vehicle,
             int headings = kDefaultHeadings,
             std::shared_ptr<const ClearanceField> clearance = nullptr);

  int headings() const { return headings_; }
  double step() const { return step_; }
  std::size_t states() const { return static_cast<std::size_t>(width_) * height_ * headings_; }
  // The state of a pose: its pixel and nearest heading bin.
  std::uint32_t state_of(const Pose2& p) const;
  bool free(std::uint32_t state) const { return free_[state / headings_] != 0; }

  // Shortest lattice distances from `start` (forward search) or to `goal` (over the motions
  // reversed), per state, starting or ending within a pixel and a heading bin of the pose; +inf
  // where unreachable.
  std::vector<float> costs_from(const Pose2& start) const;
  std::vector<float> costs_to(const Pose2& goal) const;

  // The states whose best path through them is within (1 + slack) of the best, projected.
  LatticeCorridor corridor(const Pose2& start, const Pose2& goal, double slack) const;

 private:
  struct Move {
    int dx, dy, dk;  // pixel offset and heading-bin change, per start bin
    float cost;
  };
  // The free states within a pixel and a heading bin of a pose: where a search starts or ends,
  // since the lattice's snapped motions need not meet one state exactly.
  std::vector<std::uint32_t> states_near(const Pose2& p) const;
  std::vector<float> search(const std::vector<std::uint32_t>& sources, bool reversed) const;

  int width_;
  int height_;
  int headings_;
  double step_;
  std::vector<std::uint8_t> free_;        // per pixel: the footprint fits at its centre
  std::vector<std::vector<Move>> moves_;  // per start heading bin
};

}  // namespace cganrrt::planner
