// CGAN-RRT* from a program of its own: load a map, predict the region with the bundled model (found
// next to the installed libraries), plan, and check the path against the exact optimum.
//   guided_plan MAP START_X,START_Y GOAL_X,GOAL_Y
#include <cstdio>
#include <exception>
#include <string>

#include "cganrrt/core/enum.hpp"
#include "cganrrt/core/map_io.hpp"
#include "cganrrt/core/rng.hpp"
#include "cganrrt/guided/sources.hpp"
#include "cganrrt/planner/optimum.hpp"

namespace {

cganrrt::core::Point2 parse_point(const std::string& text) {
  double x = 0.0;
  double y = 0.0;
  if (std::sscanf(text.c_str(), "%lf,%lf", &x, &y) != 2) {
    throw std::invalid_argument("expected X,Y, got '" + text + "'");
  }
  return {x, y};
}

}  // namespace

int main(int argc, char** argv) {
  using namespace cganrrt;
  if (argc != 4) {
    std::fprintf(stderr, "usage: %s MAP START_X,START_Y GOAL_X,GOAL_Y\n", argv[0]);
    return 2;
  }
  try {
    const core::OccupancyGrid map = core::load_map(argv[1]);
    const planner::Problem problem{parse_point(argv[2]), parse_point(argv[3])};

    guided::SourceOptions source_options;
    source_options.kind = guided::GuidanceKind::kCgan;  // the bundled model
    auto source = guided::make_region_source(source_options);

    guided::GuidedConfig config;
    config.planner.connection = planner::Connection::kRrtStar;
    config.shaping.connect = true;
    guided::GuidedPlanner guided_planner(config, source.get());

    const planner::OptimalPath optimum =
        planner::shortest_path(map, problem.start.point(), problem.goal.point());
    core::Rng rng(1);
    const guided::GuidedRun run = guided_planner.plan(
        map, problem, planner::iterations(100000) | planner::cost_below(1.01 * optimum.length),
        30.0, rng);

    const bool path_free = !run.result.path.empty() && map.path_free(run.result.points());
    std::printf(
        "model %s\nstatus %s length %.3f optimum %.3f nodes %zu region_empty %d path_free %d\n",
        source->describe().c_str(), std::string(core::enum_name(run.result.status)).c_str(),
        run.result.length, optimum.length, run.result.nodes, run.region_empty ? 1 : 0,
        path_free ? 1 : 0);
    const bool ok = run.result.status == planner::PlanStatus::kSolved && path_free &&
                    !run.region_empty && run.result.length <= 1.01 * optimum.length + 1e-9;
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "[error] %s\n", e.what());
    return 1;
  }
}
