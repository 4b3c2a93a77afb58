#include "cganrrt/evaluation/region_scoring.hpp"

#include <chrono>
#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "cganrrt/core/distances.hpp"
#include "cganrrt/core/enum.hpp"
#include "cganrrt/core/error.hpp"
#include "cganrrt/core/render.hpp"
#include "cganrrt/planner/lattice.hpp"
#include "cganrrt/planner/optimum.hpp"
#include "cganrrt/planner/vehicle_json.hpp"

namespace cganrrt::evaluation {
namespace {

// Share of the path's length (sampled every 0.25 px) whose pixel lies in the free region. Points
// on a pixel border count when any pixel touching them is free.
double share_inside(const core::Path& path, const core::OccupancyGrid& region) {
  std::size_t inside = 0;
  std::size_t total = 0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const double len = core::distance(path[i - 1], path[i]);
    const int steps = std::max(1, static_cast<int>(std::ceil(len / 0.25)));
    for (int k = 0; k < steps; ++k) {
      const core::Point2 p =
          path[i - 1] + (static_cast<double>(k) / steps) * (path[i] - path[i - 1]);
      bool free = false;
      for (const double dx : {-1e-6, 1e-6}) {
        for (const double dy : {-1e-6, 1e-6}) {
          const int x = static_cast<int>(std::floor(p.x + dx));
          const int y = static_cast<int>(std::floor(p.y + dy));
          free = free || !region.occupied(x, y);
        }
      }
      inside += free;
      ++total;
    }
  }
  return total == 0 ? 1.0 : static_cast<double>(inside) / static_cast<double>(total);
}

// Share of the map's free cells that are free in `region`.
double free_share(const core::OccupancyGrid& region, const core::OccupancyGrid& map) {
  std::size_t in = 0;
  std::size_t free = 0;
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      if (map.occupied(x, y)) continue;
      ++free;
      in += !region.occupied(x, y);
    }
  }
  return free == 0 ? 0.0 : static_cast<double>(in) / static_cast<double>(free);
}

// A car's reference path as cells: those of the lattice's best start-to-goal paths (the
// heading-aware corridor at a slack that only float rounding fills). Empty where the lattice finds
// no path.
std::vector<core::Pixel> car_reference_cells(const core::OccupancyGrid& map,
                                             const planner::Problem& problem,
                                             const planner::Vehicle& vehicle) {
  const planner::CarLattice lattice(map, vehicle);
  const planner::LatticeCorridor c = lattice.corridor(problem.start, problem.goal, 1e-4);
  std::vector<core::Pixel> cells;
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      if (c.weight(x, y) > 0) cells.push_back({x, y});
    }
  }
  return cells;
}

// Share of `cells` that are free in `region`; 0 when there are none.
double cells_inside(const std::vector<core::Pixel>& cells, const core::OccupancyGrid& region) {
  std::size_t in = 0;
  for (const auto& [x, y] : cells) in += !region.occupied(x, y);
  return cells.empty() ? 0.0 : static_cast<double>(in) / static_cast<double>(cells.size());
}

// How a map's region is scored for its robot: the share of its reference path inside the region
// (MapScores::optimum_inside) and the connectivity test, the RRT inside the region alone, where
// `region` is r's region_map.
class RobotScoring {
 public:
  virtual ~RobotScoring() = default;
  virtual std::function<double(const core::OccupancyGrid&)> reference_share(
      const datagen::ScaledProblem& p, const planner::Vehicle& vehicle) const = 0;
  virtual bool connects(const core::OccupancyGrid& map, const guided::Region& r,
                        const core::OccupancyGrid& region, const planner::Problem& problem,
                        const planner::Vehicle& vehicle, const ScoringOptions& o,
                        std::uint64_t seed) const = 0;
  // The row of Scores::by_motion the map also counts in, if its robot has one (a car's motion).
  virtual std::optional<std::string> motion_row(const planner::Vehicle& vehicle) const = 0;
};

// The point robot: its reference is the exact optimum; it connects as a point inside the region.
class PointScoring final : public RobotScoring {
 public:
  std::function<double(const core::OccupancyGrid&)> reference_share(
      const datagen::ScaledProblem& p, const planner::Vehicle&) const override {
    planner::OptimalPath optimum =
        p.optimum ? *p.optimum
                  : planner::shortest_path(p.map, p.problem.start.point(), p.problem.goal.point());
    return [optimum = std::move(optimum)](const core::OccupancyGrid& region) {
      return optimum.exists ? share_inside(optimum.path, region) : 0.0;
    };
  }
  bool connects(const core::OccupancyGrid&, const guided::Region&,
                const core::OccupancyGrid& region, const planner::Problem& problem,
                const planner::Vehicle&, const ScoringOptions& o,
                std::uint64_t seed) const override {
    return guided::connects_in_region(region, problem, o.rrt_iterations, seed);
  }
  std::optional<std::string> motion_row(const planner::Vehicle&) const override { return {}; }
};

// A car: its reference is the lattice's cells. A car's region is where its reference point may
// go, so the car's footprint may stay within the region grown by the footprint's radius (rounded
// up, plus a pixel for the cells it grazes); its headings are the region's
// (guided::region_headings through that grown region).
class CarScoring final : public RobotScoring {
 public:
  std::function<double(const core::OccupancyGrid&)> reference_share(
      const datagen::ScaledProblem& p, const planner::Vehicle& vehicle) const override {
    return [cells = car_reference_cells(p.map, p.problem, vehicle)](
               const core::OccupancyGrid& region) { return cells_inside(cells, region); };
  }
  bool connects(const core::OccupancyGrid& map, const guided::Region& r, const core::OccupancyGrid&,
                const planner::Problem& problem, const planner::Vehicle& vehicle,
                const ScoringOptions& o, std::uint64_t seed) const override {
    core::Grid<float> swept = r.weight;
    gan::grow_region(swept, map, static_cast<int>(std::ceil(vehicle.robot_radius)) + 1);
    const core::OccupancyGrid swept_region = guided::region_map(map, swept, problem, r.disc_radius);
    const std::unique_ptr<planner::HeadingSampler> headings = guided::region_headings(
        r, [&] { return swept_region; }, problem, o.headings, o.heading_share);
    return guided::connects_in_region(swept_region, problem, o.rrt_iterations, seed, vehicle,
                                      headings.get());
  }
  std::optional<std::string> motion_row(const planner::Vehicle& vehicle) const override {
    return std::string(core::enum_name(vehicle.kind));
  }
};

const RobotScoring& scoring_of(const planner::Vehicle& vehicle) {
  static const PointScoring point;
  static const CarScoring car;
  if (vehicle.is_car()) return car;
  return point;
}

}  // namespace

void Tally::add(const MapScores& m) {
  ++n;
  connected += m.connected;
  connected_bridged += m.connected_bridged;
  iou += m.region.iou;
  dice += m.region.dice;
  share += m.optimum_inside;
  share90 += m.optimum_inside >= 0.9;
  guidance += m.guidance_s;
  area += m.area;
  truth_area += m.truth_area;
  bridge += static_cast<double>(m.bridge_px);
}

nlohmann::json Tally::json() const {
  return {{"maps", n},
          {"connectivity", connectivity()},
          {"connectivity_bridged", mean(connected_bridged)},
          {"bridge_px", mean(bridge)},
          {"iou", mean(iou)},
          {"dice", mean(dice)},
          {"optimal_path_share", mean(share)},
          {"maps_with_90pct_of_optimum_inside", mean(share90)},
          {"region_area", mean(area)},
          {"truth_area", mean(truth_area)},
          {"guidance_ms", 1e3 * mean(guidance)}};
}

nlohmann::json MapRecord::json() const {
  nlohmann::json j{{"split", split},
                   {"family", family},
                   {"index", index},
                   {"map", map},
                   {"connected", scores.connected},
                   {"connected_bridged", scores.connected_bridged},
                   {"bridge_px", scores.bridge_px},
                   {"iou", scores.region.iou},
                   {"dice", scores.region.dice},
                   {"optimal_path_share", scores.optimum_inside},
                   {"region_area", scores.area},
                   {"truth_area", scores.truth_area},
                   {"guidance_ms", 1e3 * scores.guidance_s}};
  j["vehicle"] = planner::vehicle_json(vehicle);
  return j;
}

std::string map_records(const std::vector<MapRecord>& maps, const nlohmann::json& common) {
  std::string out;
  for (const MapRecord& m : maps) {
    nlohmann::json j = m.json();
    j.update(common);
    out += j.dump() + "\n";
  }
  return out;
}

Scores score_regions(const std::vector<datagen::DatasetEntry>& entries,
                     guided::RegionSource& source, guided::RegionShaping shaping,
                     const ScoringOptions& o) {
  const RegionsFor one = [&source](const core::OccupancyGrid& map, const planner::Problem& problem,
                                   const planner::Vehicle& vehicle, const core::Grid<float>&,
                                   std::uint64_t seed) {
    source.set_vehicle(vehicle);
    source.seed(seed);
    return std::vector<guided::Region>{source.region(map, problem)};
  };
  return std::move(score_region_variants(entries, one, 1, shaping, o).front());
}

Scores score_truth(const std::vector<datagen::DatasetEntry>& entries, double disc_radius,
                   guided::RegionShaping shaping, const ScoringOptions& o) {
  const RegionsFor truth = [&](const core::OccupancyGrid&, const planner::Problem&,
                               const planner::Vehicle&, const core::Grid<float>& weight,
                               std::uint64_t) {
    guided::Region r;
    r.weight = weight;
    r.disc_radius = disc_radius * o.scale;
    return std::vector<guided::Region>{std::move(r)};
  };
  return std::move(score_region_variants(entries, truth, 1, shaping, o).front());
}

Scores score_free_space(const std::vector<datagen::DatasetEntry>& entries,
                        guided::RegionShaping shaping, const ScoringOptions& o) {
  const RegionsFor free = [](const core::OccupancyGrid& map, const planner::Problem&,
                             const planner::Vehicle&, const core::Grid<float>&, std::uint64_t) {
    guided::Region r;
    r.weight = core::Grid<float>(map.width(), map.height(), 0.0f);
    for (int y = 0; y < map.height(); ++y) {
      for (int x = 0; x < map.width(); ++x) r.weight(x, y) = map.occupied(x, y) ? 0.0f : 1.0f;
    }
    return std::vector<guided::Region>{std::move(r)};
  };
  return std::move(score_region_variants(entries, free, 1, shaping, o).front());
}

std::vector<Scores> score_region_variants(const std::vector<datagen::DatasetEntry>& entries,
                                          const RegionsFor& regions, std::size_t variants,
                                          guided::RegionShaping shaping, const ScoringOptions& o) {
  shaping.connect = false;
  std::vector<Scores> scores(variants);
  std::size_t done = 0;
  for (const datagen::DatasetEntry& e : entries) {
    const datagen::DatasetSample s = datagen::load_sample(e);
    const datagen::ScaledProblem p =
        datagen::scale_problem(s.map, e.problem, e.optimal_length, o.scale);
    const core::OccupancyGrid& map = p.map;
    planner::Vehicle vehicle = e.vehicle;  // at the map's scale
    vehicle.turning_radius *= o.scale;
    vehicle.robot_radius *= o.scale;
    // The ground truth (its green) at the map's scale.
    const core::Grid<float> truth = core::resampled(gan::region_weights(s.target, s.map), o.scale);
    // The dropout noise seeded per map, so a rerun gives the same table.
    std::vector<guided::Region> rs =
        regions(map, p.problem, vehicle, truth, o.seed * 1000003 + e.index);
    CGANRRT_CHECK(rs.size() == variants,
                  "expected " << variants << " regions per map, got " << rs.size());
    const core::Grid<std::uint8_t> truth_mask = gan::positive_mask(truth);
    // The discs count as inside; variants of one source on one map share its view and radius.
    const double disc_radius = rs.front().disc_radius;
    const double truth_area =
        free_share(guided::region_map(map, truth, p.problem, disc_radius), map);
    const RobotScoring& scoring = scoring_of(vehicle);
    const std::function<double(const core::OccupancyGrid&)> reference_inside =
        scoring.reference_share(p, vehicle);
    const std::uint64_t rrt_seed = o.seed ^ (e.index * 7919);
    for (std::size_t v = 0; v < variants; ++v) {
      guided::Region& r = rs[v];
      CGANRRT_CHECK(r.disc_radius == disc_radius, "the variants of one map differ in disc radius: "
                                                      << r.disc_radius << " and " << disc_radius);
      MapScores m;
      m.region = gan::region_scores(gan::positive_mask(r.weight), truth_mask);
      guided::shape_region(r, map, p.problem, shaping, vehicle);
      const core::OccupancyGrid region =
          guided::region_map(map, r.weight, p.problem, r.disc_radius);
      m.connected = scoring.connects(map, r, region, p.problem, vehicle, o, rrt_seed);
      m.connected_bridged = m.connected;
      if (!m.connected) {
        const auto t0 = std::chrono::steady_clock::now();
        m.bridge_px = guided::connect_region(r.weight, map, p.problem, r.disc_radius);
        r.guidance_s +=
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        m.connected_bridged =
            scoring.connects(map, r, guided::region_map(map, r.weight, p.problem, r.disc_radius),
                             p.problem, vehicle, o, rrt_seed);
      }
      m.optimum_inside = reference_inside(region);
      m.guidance_s = r.guidance_s;
      m.area = free_share(region, map);
      m.truth_area = truth_area;
      scores[v].maps.push_back({e.split, e.family, e.index, e.file, e.vehicle, m});
      scores[v].by_split[e.split].add(m);
      scores[v].by_family[e.family].add(m);
      if (const std::optional<std::string> motion = scoring.motion_row(vehicle)) {
        scores[v].cars = true;
        scores[v].by_motion[*motion].add(m);
      }
      auto& rows = scores[v].grid_rows[e.family];
      if (static_cast<int>(rows.size()) < o.grid_per_family) {
        core::RgbImage shown = r.output;
        if (shown.width == 0 && o.scale == 1.0) {  // a source without an image: its region
          shown = core::render_map(s.map);
          core::overlay_mask(shown, r.weight, core::colors::kPath);
        }
        if (shown.height == s.input.height) {
          rows.push_back(core::hconcat(core::hconcat(s.input, s.target), shown));
        }
      }
    }
    ++done;
    if (o.progress) o.progress(done, entries.size());
  }
  return scores;
}

}  // namespace cganrrt::evaluation
