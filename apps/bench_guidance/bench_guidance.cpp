// cganrrt-bench-guidance: what guidance costs as maps grow. One map per family (generated at
// 256 px, its pixels replicated to each size, start and goal scaled), timed side by side:
//   model       the generator's region (model view, forward pass, mapping back), CganSource
//   grow        the growth of that region (--region-grow 2 at the model's scale)
//   bridge      connect_region from the start and goal discs alone (the worst case: a search
//               over the whole free space)
//   corridor    the classical corridor (two Dijkstra searches)
// Medians over --repeats, in milliseconds; --records FILE also writes each repeat as a
// cganrrt.timing/1 record (docs/records.md), the whole file at the end.
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "cganrrt/core/enum.hpp"
#include "cganrrt/core/error.hpp"
#include "cganrrt/core/files.hpp"
#include "cganrrt/core/stats.hpp"
#include "cganrrt/datagen/families.hpp"
#include "cganrrt/datagen/problem.hpp"
#include "cganrrt/guided/cgan_source.hpp"
#include "cganrrt/guided/corridor.hpp"
#include "cganrrt/planner/run_record.hpp"

namespace {
using namespace cganrrt;

core::OccupancyGrid replicated(const core::OccupancyGrid& map, int k) {
  return core::OccupancyGrid(core::resampled(map.to_grid(), k));
}

template <class F>
double time_ms(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

int run(const std::string& model, const std::vector<int>& sizes, int repeats,
        const std::string& records) {
  std::vector<nlohmann::ordered_json> lines;
  guided::CganOptions options;
  options.model = model;
  guided::CganSource cgan(options);
  guided::CorridorSource corridor;
  // Plain columns: the tables of the docs are scripts/report.py's, from --records.
  std::printf("%-10s %5s %10s %8s %10s %12s %10s %12s\n", "family", "size", "model ms", "grow ms",
              "bridge ms", "corridor ms", "model px", "corridor px");
  for (const auto& [family, name] : enum_names(datagen::Family{})) {
    core::Rng rng(1);
    const core::OccupancyGrid base =
        datagen::generate_map(family, datagen::FamiliesConfig{}, 256, rng);
    const auto sampled = datagen::sample_problem(base, datagen::ProblemConfig{}, rng);
    if (!sampled) {
      spdlog::warn("{}: no problem on the map; skipped", name);
      continue;
    }
    for (const int size : sizes) {
      const int k = std::max(1, size / 256);
      const core::OccupancyGrid map = replicated(base, k);
      const planner::Problem problem{
          {k * sampled->problem.start.point(), sampled->problem.start.yaw},
          {k * sampled->problem.goal.point(), sampled->problem.goal.yaw}};
      std::vector<double> model_ms, grow_ms, bridge_ms, corridor_ms;
      std::size_t model_px = 0, corridor_px = 0;
      for (int r = 0; r < repeats; ++r) {
        cgan.seed(static_cast<std::uint64_t>(r));
        guided::Region region;
        model_ms.push_back(time_ms([&] { region = cgan.region(map, problem); }));
        guided::RegionShaping grow;
        grow.grow_px = 2;
        grow_ms.push_back(
            time_ms([&] { guided::shape_region(region, map, problem, grow, planner::Vehicle{}); }));
        model_px = static_cast<std::size_t>(std::count_if(region.weight.cells().begin(),
                                                          region.weight.cells().end(),
                                                          [](float v) { return v > 0; }));
        core::Grid<float> none(map.width(), map.height(), 0.0f);
        bridge_ms.push_back(
            time_ms([&] { guided::connect_region(none, map, problem, region.disc_radius); }));
        guided::Region c;
        corridor_ms.push_back(time_ms([&] { c = corridor.region(map, problem); }));
        corridor_px = static_cast<std::size_t>(std::count_if(
            c.weight.cells().begin(), c.weight.cells().end(), [](float v) { return v > 0; }));
        lines.push_back(
            planner::timing_record("cganrrt-bench-guidance", std::string(name),
                                   {{"family", std::string(name)},
                                    {"size", size},
                                    {"repeat", r},
                                    {"model", cgan.describe()}},
                                   {{"model region", model_ms.back()},
                                    {"grow", grow_ms.back()},
                                    {"bridge (worst case)", bridge_ms.back()},
                                    {"corridor", corridor_ms.back()}},
                                   {{"model region px", model_px}, {"corridor px", corridor_px}}));
      }
      std::printf("%-10s %5d %10.1f %8.1f %10.1f %12.1f %10zu %12zu\n", std::string(name).c_str(),
                  size, core::median(model_ms), core::median(grow_ms), core::median(bridge_ms),
                  core::median(corridor_ms), model_px, corridor_px);
      std::fflush(stdout);
    }
  }
  if (!records.empty()) planner::write_json_lines(records, lines);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Times guidance (model region, growth, bridge, corridor) as maps grow"};
  std::string model;
  std::vector<int> sizes{256, 1024, 4096};
  int repeats = 5;
  app.add_option("--model", model, "gen.pt (default: the bundled model)");
  app.add_option("--sizes", sizes, "Map sides; multiples of 256")->delimiter(',');
  app.add_option("--repeats", repeats, "Runs per measurement (median)")->check(CLI::PositiveNumber);
  std::string records;
  app.add_option("--records", records,
                 "Also write every repeat as a cganrrt.timing/1 record (JSON Lines) to FILE");
  CLI11_PARSE(app, argc, argv);
  try {
    if (!records.empty()) core::check_writable(records);
    for (const int s : sizes) {
      if (s < 256 || s % 256 != 0 || s > 8192) {
        throw core::InputError("--sizes: expected multiples of 256 up to 8192, got " +
                               std::to_string(s));
      }
    }
    return run(model, sizes, repeats, records);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
