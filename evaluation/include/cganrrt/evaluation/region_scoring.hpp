#pragma once

// The paper's connectivity test and the region scores, map by map over a dataset: what
// `cganrrt eval` reports and `cganrrt calibrate` sweeps.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "cganrrt/core/image.hpp"
#include "cganrrt/datagen/dataset_reader.hpp"
#include "cganrrt/gan/metrics.hpp"
#include "cganrrt/guided/region.hpp"

namespace cganrrt::evaluation {

// One map's scores.
struct MapScores {
  bool connected = false;          // the source's own region (grown, not bridged): its score
  bool connected_bridged = false;  // after the bridge (a planner feature, not the source's score)
  gan::RegionScores region;
  // Share of the reference path inside the region: the exact optimum's for the point robot; for
  // a car the cells of the lattice's best paths (planner::CarLattice's corridor at slack 0).
  double optimum_inside = 0;
  double guidance_s = 0;
  double area = 0;        // the region's share of the free space
  double truth_area = 0;  // the ground truth's
  std::size_t bridge_px = 0;
};

// The scores of a set of maps, summed.
struct Tally {
  int n = 0;
  int connected = 0;
  int connected_bridged = 0;
  double iou = 0, dice = 0, share = 0, guidance = 0, area = 0, truth_area = 0, bridge = 0;
  int share90 = 0;
  void add(const MapScores& m);
  double mean(double sum) const { return sum / std::max(1, n); }  // of a summed score
  double connectivity() const { return mean(connected); }
  // Mean region area over mean ground-truth area (the "region area" target).
  double area_ratio() const { return truth_area > 0 ? area / truth_area : 0.0; }
  nlohmann::json json() const;  // the means
};

struct ScoringOptions {
  double scale = 1.0;  // each map scaled by this first (nearest neighbour)
  std::size_t rrt_iterations = 20000;
  std::uint64_t seed = 1;   // of the RRT runs and of the dropout noise (per map)
  int grid_per_family = 0;  // rows of input | truth | prediction kept per family
  // A car's headings in the connectivity test (guided::region_headings), `heading_share` of them
  // from the region.
  guided::RegionHeadings headings = guided::RegionHeadings::kOwn;
  double heading_share = 0.5;
  // Called after each map with (maps done, maps in all), e.g. for a progress bar.
  std::function<void(std::size_t, std::size_t)> progress;
};

// One map's scores with what identifies the map: the scores of a cganrrt.map/1 record of
// `cganrrt eval` or `calibrate` (map_records adds what the run was).
struct MapRecord {
  std::string split;
  std::string family;
  std::size_t index = 0;  // the dataset's map index
  std::string map;        // its image file
  planner::Vehicle vehicle;
  MapScores scores;
  nlohmann::json json() const;
};

// The schema of the connectivity test's map records (docs/records.md).
inline constexpr const char* kMapRecordSchema = "cganrrt.map/1";

// The maps' scores as cganrrt.map/1 records (docs/records.md), a JSON object a line: each map's
// MapRecord::json with `common` (the schema, the command, the settings, ...) merged in.
std::string map_records(const std::vector<MapRecord>& maps, const nlohmann::json& common);

struct Scores {
  bool cars = false;            // the maps' robots are cars: the reference path is the lattice's
  std::vector<MapRecord> maps;  // in the dataset's order
  std::map<std::string, Tally> by_split;
  std::map<std::string, Tally> by_family;
  std::map<std::string, Tally> by_motion;  // a car dataset's, by its cars' motion
  std::map<std::string, std::vector<core::RgbImage>> grid_rows;  // per family
};

// Scores `source`'s region on every entry: grown by `shaping` but never bridged for the
// connectivity test (the bridge is scored on its own, as "bridged"). The same options give the
// same scores (the dropout noise is seeded per map). On a car dataset each map's car is the
// source's (RegionSource::set_vehicle) and the connectivity test's: the car's own RRT inside the
// region alone.
Scores score_regions(const std::vector<datagen::DatasetEntry>& entries,
                     guided::RegionSource& source, guided::RegionShaping shaping,
                     const ScoringOptions& options);

// The dataset's own truth as the region (its green paths at the map's scale, the start and goal
// discs of `disc_radius` map pixels inside), shaped and scored as score_regions shapes and scores
// a source's: what a model that predicted its training target exactly would score.
Scores score_truth(const std::vector<datagen::DatasetEntry>& entries, double disc_radius,
                   guided::RegionShaping shaping, const ScoringOptions& options);

// The whole free space as the region, scored as score_regions scores a source's: the connectivity
// test's own ceiling on these maps at this budget, for any region.
Scores score_free_space(const std::vector<datagen::DatasetEntry>& entries,
                        guided::RegionShaping shaping, const ScoringOptions& options);

// For one map (its robot, its ground truth at the map's scale, and the seed of its dropout noise),
// the raw regions of several variants of one source: guided::CganSource::regions_at's thresholds.
using RegionsFor = std::function<std::vector<guided::Region>(
    const core::OccupancyGrid& map, const planner::Problem& problem,
    const planner::Vehicle& vehicle, const core::Grid<float>& truth, std::uint64_t seed)>;
// score_regions for `variants` regions per map at once, each map loaded and its ground truth and
// optimum found once: the i-th Scores are those of every map's i-th region.
std::vector<Scores> score_region_variants(const std::vector<datagen::DatasetEntry>& entries,
                                          const RegionsFor& regions, std::size_t variants,
                                          guided::RegionShaping shaping,
                                          const ScoringOptions& options);

}  // namespace cganrrt::evaluation
