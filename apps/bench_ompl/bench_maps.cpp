#include "bench_maps.hpp"

#include <cstdio>
#include <map>

#include "cganrrt/core/error.hpp"
#include "cganrrt/core/rng.hpp"
#include "cganrrt/datagen/dataset_reader.hpp"
#include "cganrrt/datagen/families.hpp"
#include "cganrrt/datagen/problem.hpp"
#include "cganrrt/planner/optimum.hpp"

namespace cganrrt::bench {

std::vector<Group> make_maps() {
  std::vector<BenchMap> maps;
  datagen::FamiliesConfig families;
  families.rectangles.count_min = families.rectangles.count_max = 20;
  families.maze.cells = 8;
  families.maze.wall = 4;
  families.maze.extra_openings = 0.0;
  {
    core::Rng rng(2024);
    BenchMap m{"rectangles (20 random)",
               datagen::generate_map(datagen::Family::kRectangles, families, 256, rng),
               {},
               {}};
    datagen::ProblemConfig pc;
    pc.min_distance = 200;
    const auto problem = datagen::sample_problem(m.map, pc, rng);
    CGANRRT_CHECK(problem.has_value(), "no problem on the rectangles map");
    m.start = problem->problem.start.point();
    m.goal = problem->problem.goal.point();
    maps.push_back(std::move(m));
  }
  {
    BenchMap m{"narrow gap (8 px)", OccupancyGrid(256, 256), {20.5, 128.5}, {235.5, 128.5}};
    m.map.fill_rect(124, 0, 132, 256, true);
    m.map.fill_rect(124, 180, 132, 188, false);
    m.map.update_clearance();
    maps.push_back(std::move(m));
  }
  {
    core::Rng rng(7);
    BenchMap m{"maze (8x8, 28 px corridors)",
               datagen::generate_map(datagen::Family::kMaze, families, 256, rng),
               {16.5, 16.5},
               {239.5, 239.5}};
    maps.push_back(std::move(m));
  }
  std::vector<Group> groups;
  for (auto& m : maps) {
    const auto opt = planner::shortest_path(m.map, m.start, m.goal);
    CGANRRT_CHECK(opt.exists, "benchmark map " << m.name << " has no path");
    m.optimum = opt.length;
    char title[160];
    std::snprintf(title, sizeof title, "%s: start (%.1f, %.1f), goal (%.1f, %.1f), optimum %.2f px",
                  m.name.c_str(), m.start.x, m.start.y, m.goal.x, m.goal.y, m.optimum);
    groups.push_back({title, {}});
    groups.back().maps.push_back(std::move(m));
  }
  return groups;
}

std::vector<Group> dataset_groups(const std::string& dir, const std::vector<std::string>& splits,
                                  int problems, double scale) {
  std::map<std::string, Group> by_family;
  for (const auto& e : datagen::read_dataset(dir, splits, 0)) {
    Group& g = by_family[e.family];
    if (static_cast<int>(g.maps.size()) >= problems) continue;
    const datagen::DatasetSample s = datagen::load_sample(e);
    datagen::ScaledProblem p = datagen::scale_problem(s.map, e.problem, e.optimal_length, scale);
    g.maps.push_back({e.family, std::move(p.map), p.problem.start.point(), p.problem.goal.point(),
                      p.optimal_length});
  }
  std::vector<Group> groups;
  for (auto& [family, g] : by_family) {
    g.title = family + ": " + std::to_string(g.maps.size()) + " problems of " + dir;
    if (scale != 1.0) {
      g.title += " scaled x" + std::to_string(static_cast<int>(scale)) + " (" +
                 std::to_string(g.maps.front().map.width()) + " px)";
    }
    groups.push_back(std::move(g));
  }
  return groups;
}

}  // namespace cganrrt::bench
