#pragma once

#include <string>

#include "cganrrt/core/occupancy.hpp"
#include "cganrrt/guided/plan_request.hpp"

namespace cganrrt::apps {

// `cganrrt plan --image`: the map (the region over it), the tree, the path and the problem, every
// map pixel `scale` x `scale` picture pixels. The point robot's picture adds the exact optimum; a
// car's draws its footprint along the path, forward and reverse in their own colours, a mark at
// every change of gear, arrows for the start and goal headings, and a legend.
void write_plan_picture(const std::string& file, const core::OccupancyGrid& map,
                        const guided::PlanReport& report, int scale);

}  // namespace cganrrt::apps
