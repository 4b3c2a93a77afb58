#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cganrrt/core/config.hpp"
#include "cganrrt/core/image.hpp"
#include "cganrrt/core/vehicle_range.hpp"
#include "cganrrt/datagen/families.hpp"
#include "cganrrt/datagen/problem.hpp"
#include "cganrrt/planner/tree_planner.hpp"

namespace cganrrt::datagen {

// What a sample's truth draws green: the union of RRT paths (the paper's recipe); for a car the
// car lattice's heading-aware corridor (planner::CarLattice at its default 72 headings), every
// pixel that a lattice path within (1 + lattice_slack) of the lattice's best passes through, a
// truth that holds the car's near-optimal paths; or both at once (union): the corridor's
// lattice paths are snapped to pixels, the runs' are drivable.
enum class TruthSource { kRrt, kLattice, kUnion };
constexpr std::array<std::pair<TruthSource, std::string_view>, 3> enum_names(TruthSource) {
  return {{{TruthSource::kRrt, "rrt"},
           {TruthSource::kLattice, "lattice"},
           {TruthSource::kUnion, "union"}}};
}

// Ground truth: the union of `rrt_runs` RRT paths (our planner, step size 6) drawn in green, with
// source lattice a car's lattice corridor instead (the RRT keys unused), with union both.
struct GroundTruthConfig {
  TruthSource source = TruthSource::kRrt;
  double lattice_slack = 0.05;
  int rrt_runs = 50;
  double step_size = 6.0;
  double goal_radius = 3.0;
  int max_iterations = 50000;  // per RRT run; a run that does not connect is left out
  // Share of samples that are the goal itself until a run connects (planner::GoalBiasSampler):
  // the paper's RRT has none; a car, which must reach the goal's heading too, connects in about
  // half the iterations with 0.05.
  double goal_bias = 0.0;
  int stroke = 2;  // green path width in pixels
  // A car's heading target beside each sample (headings_file): the lattice corridor's headings
  // per pixel as core::kHeadingBins-bit sets, for a model with a heading output. Needs a lattice
  // or union truth; the runs' pixels outside the lattice's corridor get none.
  bool headings = false;
  template <class A>
  void serialize(A& a) {
    a.visit("source", source);
    a.visit("lattice_slack", lattice_slack, core::between(0, 1));
    a.visit("rrt_runs", rrt_runs, core::between(1, 10000));
    a.visit("step_size", step_size, core::positive());
    a.visit("goal_radius", goal_radius, core::non_negative());
    a.visit("max_iterations", max_iterations, core::positive());
    a.visit("goal_bias", goal_bias, core::between(0, 0.99));
    a.visit("stroke", stroke, core::between(1, 32));
    a.visit("headings", headings);
  }
};

// What a truth draws, in words: "20 RRT runs each", "the lattice corridor at slack 0.05", or both.
std::string describe(const GroundTruthConfig& truth);

struct RenderConfig {
  double disc_radius = 5.0;  // start (red) and goal (blue) discs
  // Cars: the heading stroke's length beyond the disc's rim (core::draw_headings).
  double heading_length = 8.0;
  int png_compression = 1;  // 0-9; the pixels are the same at every level
  template <class A>
  void serialize(A& a) {
    a.visit("disc_radius", disc_radius, core::positive());
    a.visit("heading_length", heading_length, core::positive());
    a.visit("png_compression", png_compression, core::between(0, 9));
  }
};

// The robot whose paths the ground truth draws: the paper's point robot ("holonomic"), or cars.
// For cars each map draws its motion from `motions` and its turning radius uniformly from
// [turning_radius_min, turning_radius_max], so that one dataset teaches one model every car it
// serves; start and goal get uniform random headings, and the truth's RRT runs are the car's own
// (planner::TreePlanner, forward only or with reverse).
struct VehicleConfig : core::VehicleRange {
  VehicleConfig() { motions = {"holonomic"}; }
  bool is_car() const;
};

struct SplitConfig {
  int maps = 0;
  std::vector<std::string> families;  // names of datagen::Family
  template <class A>
  void serialize(A& a) {
    a.visit("maps", maps, core::non_negative());
    a.visit("families", families);
  }
};

struct SplitsConfig {
  SplitConfig train{12000, {"rectangles", "walls", "maze"}};
  SplitConfig val{500, {"rectangles", "walls", "maze"}};
  SplitConfig test_seen{500, {"rectangles", "walls", "maze"}};
  SplitConfig test_unseen{500, {"bugtraps", "blobs"}};
  template <class A>
  void serialize(A& a) {
    a.visit("train", train);
    a.visit("val", val);
    a.visit("test_seen", test_seen);
    a.visit("test_unseen", test_unseen);
  }
};

struct DatagenConfig {
  int size = 256;
  std::uint64_t seed = 1;
  SplitsConfig splits;
  ProblemConfig problem;
  VehicleConfig vehicle;
  GroundTruthConfig ground_truth;
  RenderConfig render;
  FamiliesConfig families;
  template <class A>
  void serialize(A& a) {
    a.visit("size", size, core::between(16, 4096));
    a.visit("seed", seed);
    a.visit("splits", splits);
    a.visit("problem", problem);
    a.visit("vehicle", vehicle);
    a.visit("ground_truth", ground_truth);
    a.visit("render", render);
    a.visit("families", families);
  }
  // Throws core::ConfigError naming `source` and the key for impossible settings.
  void validate(const std::string& source) const;
  // --maps N: N training maps; the other splits keep their ratio to train (at least 1 each).
  void scale_to(int train_maps);
  // --size S: maps of S px a side with every length scaled by S / size (the families' sides,
  // thicknesses, gaps and radii, the problem's distance and clearance, the ground truth's RRT step,
  // goal radius and stroke, the discs and heading strokes, the turning radii and the footprint);
  // counts stay, so an S px map is the same layout at a finer
  // resolution.
  void resize_to(int new_size);
};

// A dataset's splits, in the order their samples are numbered.
enum class Split { kTrain, kVal, kTestSeen, kTestUnseen };
constexpr std::array<std::pair<Split, std::string_view>, 4> enum_names(Split) {
  return {{{Split::kTrain, "train"},
           {Split::kVal, "val"},
           {Split::kTestSeen, "test_seen"},
           {Split::kTestUnseen, "test_unseen"}}};
}
inline constexpr std::array<Split, 4> kSplits{Split::kTrain, Split::kVal, Split::kTestSeen,
                                              Split::kTestUnseen};

// One sample, computed from the config and its global index alone (so any thread, process or
// machine computes the same bytes).
struct Sample {
  std::size_t index = 0;
  Split split = Split::kTrain;
  Family family = Family::kRectangles;
  std::uint64_t seed = 0;    // seed of this sample's random stream
  planner::Problem problem;  // with headings for a car
  planner::Vehicle vehicle;  // this map's robot (VehicleConfig)
  // The exact 2-D optimum: the point robot's shortest path, a lower bound of a car's.
  double optimal_length = 0.0;
  std::vector<double> rrt_lengths;  // one per RRT run that connected
  // Maps drawn until one had a valid problem (for a car, one that its first RRT runs solved).
  int map_attempts = 1;
  core::RgbImage input;   // map + start + goal
  core::RgbImage target;  // map + green paths + start + goal
  // With ground_truth.headings, the truth's heading bins per pixel (core::heading_bits); empty
  // otherwise.
  core::Grid<std::uint8_t> headings;
};

// Which split and position within it a global index falls in.
struct SplitSlot {
  Split split;
  std::size_t offset;
};
std::size_t total_samples(const DatagenConfig& config);
SplitSlot split_of(const DatagenConfig& config, std::size_t index);

// The schema of the record `cganrrt datagen --records` writes per sample (docs/records.md).
inline constexpr const char* kSampleRecordSchema = "cganrrt.sample/1";

// Time spent in each stage of make_sample, for the benchmark.
struct StageTimes {
  double map = 0.0;      // map generation
  double problem = 0.0;  // start/goal draws and the exact optimum (oracle)
  double truth = 0.0;    // ground truth (RRT runs or lattice), refused car problems' included
  double render = 0.0;   // drawing
  std::size_t rrt_runs = 0;
  void add(const StageTimes& o) {
    map += o.map;
    problem += o.problem;
    truth += o.truth;
    render += o.render;
    rrt_runs += o.rrt_runs;
  }
};

Sample make_sample(const DatagenConfig& config, std::size_t index, StageTimes* times = nullptr);

// The image of sample `index` of `split`, relative to the dataset ("train/000042.png").
std::string sample_file(std::size_t index, Split split);
// Its heading target with ground_truth.headings, relative to the dataset
// ("headings/train/000042.png"): a grey PNG, each pixel a set of core::kHeadingBins bits.
std::string headings_file(std::size_t index, Split split);

// The manifest line of a sample (JSON, no newline); `image_bytes` is the size of its PNG, checked
// when a run resumes and when a dataset is read.
std::string manifest_line(const Sample& sample, std::size_t image_bytes);

struct RunOptions {
  std::string out;
  int threads = 1;
  int shard_index = 0;
  int shard_count = 1;
  // Only these splits' samples (empty: all). Each sample is the same whichever splits a run
  // makes, so a later run with more splits completes the same dataset.
  std::vector<Split> splits;
  // Polled between samples; returning true stops the run cleanly (e.g. on SIGINT).
  std::function<bool()> should_stop;
  // Called after each completed sample with (done, total) of this shard.
  std::function<void(std::size_t, std::size_t)> progress;
  // Called after each sample is written, one call at a time, with its stage times and its PNG
  // encoding's seconds (cganrrt datagen --records).
  std::function<void(const Sample&, const StageTimes&, double encode_s)> sample_written;
};

struct RunReport {
  std::size_t total = 0;    // samples of this shard
  std::size_t skipped = 0;  // already complete from an earlier run
  std::size_t written = 0;
  bool complete = false;
  double seconds = 0.0;
  StageTimes times;  // summed over written samples and threads
  double encode_seconds = 0.0;
};

// Writes the dataset (or one shard of it) into options.out, resuming an earlier run: every
// complete sample is kept, files are written atomically, and the manifest is rewritten sorted when
// the shard is complete. Throws core::ConfigError / core::InputError before any work when the
// config is impossible or the directory unusable.
RunReport run_datagen(const DatagenConfig& config, const RunOptions& options);

// Joins the shard manifests of a dataset made with --shard into manifest.jsonl, checking that
// every sample is present exactly once and that its image exists.
std::size_t merge_shards(const std::string& out);

// The configuration a dataset directory was made with (its datagen.yaml). Throws core::InputError
// for a directory without one.
DatagenConfig read_dataset_config(const std::string& dir);

// Name of the manifest a shard writes ("manifest.jsonl" for a single run).
std::string manifest_name(int shard_index, int shard_count);

}  // namespace cganrrt::datagen
