#pragma once

// An independent check of a car path, from its dense poses alone: what a user would verify before
// driving it. Each step is short, turns no faster than the turning radius allows (headings to
// 1e-7 rad), moves along the heading (forward, or backward in reverse gear; never reverse for a
// forward-only car), keeps the footprint clear of every obstacle square, and the path starts and
// ends at the requested poses.
// It uses none of the planners' code: only the clearance field and plane geometry.
#include <string>
#include <vector>

#include "cganrrt/planner/tree_planner.hpp"

namespace cganrrt::planner {

// "" when the path passes, otherwise what failed first. `max_step`: the longest chord allowed
// between consecutive poses (the spacing the path was made dense at, say).
std::string check_car_path(const std::vector<DensePose>& path, const ClearanceField& clearance,
                           const Vehicle& vehicle, const Pose2& start, const Pose2& goal,
                           double max_step);

}  // namespace cganrrt::planner
