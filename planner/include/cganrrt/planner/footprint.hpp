#pragma once

// The validity check of a car: a disc footprint against the map, along whole steering curves.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "cganrrt/core/geometry.hpp"
#include "cganrrt/core/occupancy.hpp"
#include "cganrrt/planner/steering.hpp"

namespace cganrrt::planner {

// The exact Euclidean distance from any point to the obstacle set of a map (its occupied pixel
// squares and everything outside it): 0 on and inside an obstacle.
//
// Built once: the squared distance transform of the lattice vertices (W + 1) x (H + 1) to the
// vertices that touch an obstacle square (Felzenszwalb and Huttenlocher's two separable passes).
// That is exact at every vertex: the closest point of a closed lattice square to a lattice vertex
// is itself a lattice vertex (the clamp of integers to integers). Elsewhere the distance is
// 1-Lipschitz, so the four corners of the point's pixel give a lower bound, within about 1.4 px;
// at() refines it to the exact value by a scan of the obstacle squares no farther than the
// corners' upper bound.
class ClearanceField {
 public:
  explicit ClearanceField(const core::OccupancyGrid& map);

  int width() const { return width_; }
  int height() const { return height_; }
  // The map it was built from (which must outlive it).
  const core::OccupancyGrid& map() const { return map_; }
  // A lower bound of at(p), cheap (four lookups); <= 0 near or in an obstacle.
  double lower_bound(core::Point2 p) const;
  // The exact distance.
  double at(core::Point2 p) const;
  // The exact distance at a lattice vertex.
  double at_vertex(int vx, int vy) const;

 private:
  const core::OccupancyGrid& map_;
  int width_;
  int height_;
  std::vector<float> vertex_distance_;  // (W + 1) x (H + 1), exact
};

// `field` when given (it must have been built from `map` itself), else a new field of `map`.
std::shared_ptr<const ClearanceField> clearance_of(const core::OccupancyGrid& map,
                                                   std::shared_ptr<const ClearanceField> field);

// A disc robot of radius `robot_radius` whose centre drives along steering curves.
//
// A pose is free when the disc stays off every obstacle square and inside the map: the clearance
// of its centre exceeds the radius (by at least kSkin, which bounds the work near an obstacle).
// A curve is checked by stepping along it: at a point with clearance c > r every point within
// arc length c - r has clearance > r as well, since the clearance is 1-Lipschitz and an arc is no
// shorter than the chord it spans. So each step of c - r along the curve cannot skip an obstacle,
// and the walk either proves the whole curve free or stops at a pose closer than r + kSkin.
class FootprintChecker {
 public:
  static constexpr double kSkin = 1e-3;  // px

  // Builds the map's clearance field (a distance transform of the whole map: about a second at
  // 4096 x 4096 px).
  FootprintChecker(const core::OccupancyGrid& map, double robot_radius);
  // Uses one already built, shared by the checkers of one map (the plan request's start and goal
  // checks, the planner and the lattice).
  FootprintChecker(std::shared_ptr<const ClearanceField> field, double robot_radius);

  double robot_radius() const { return radius_; }
  const ClearanceField& clearance() const { return *field_; }
  bool pose_free(const Pose2& p) const { return point_free(p.point()); }
  bool point_free(core::Point2 p) const;
  // The curve from `from` over arc lengths [0, length] (length <= curve.length).
  bool curve_free(const CarSteering& steering, const Pose2& from, const Curve& curve,
                  double length) const;
  // The margin a free point has: at(p) - radius (a step it may take along any curve).
  double margin(core::Point2 p) const;

 private:
  std::shared_ptr<const ClearanceField> field_;
  double radius_;
};

// The cells of `side` x `side` pixels where the centre of a disc of `robot_radius` may lie: a
// cell is open unless the clearance field proves that no point of its pixels clears the radius.
// Never closed where some point does, so no footprint-sized way crosses a closed cell.
struct FootprintCells {
  int side = 1;
  int width = 0;                   // cells
  int height = 0;                  // cells
  std::vector<std::uint8_t> open;  // row-major, 1 = open
};
FootprintCells footprint_cells(const ClearanceField& field, double robot_radius, int side = 1);

// False when no way of open cells joins the cells of a and b (8-connected, a diagonal step where
// a cell beside it is open): a proof that no footprint-sized way joins them. True does not prove
// that one does.
bool footprint_may_join(const FootprintCells& cells, core::Point2 a, core::Point2 b);

}  // namespace cganrrt::planner
