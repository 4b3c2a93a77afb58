#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "cganrrt/core/enum.hpp"
#include "cganrrt/core/error.hpp"
#include "cganrrt/core/files.hpp"
#include "cganrrt/core/heading_bins.hpp"
#include "cganrrt/core/image.hpp"
#include "cganrrt/core/map_io.hpp"
#include "cganrrt/core/render.hpp"
#include "cganrrt/datagen/dataset.hpp"
#include "cganrrt/datagen/dataset_reader.hpp"
#include "cganrrt/datagen/families.hpp"
#include "cganrrt/datagen/problem.hpp"
#include "cganrrt/planner/lattice.hpp"
#include "support/scratch_dir.hpp"

namespace cganrrt::datagen {
namespace {
namespace fs = std::filesystem;

DatagenConfig small_config() {
  DatagenConfig c;
  c.size = 128;
  c.seed = 5;
  c.splits.train.maps = 6;
  c.splits.val.maps = 2;
  c.splits.test_seen.maps = 2;
  c.splits.test_unseen.maps = 2;
  c.problem.min_distance = 60;
  c.ground_truth.rrt_runs = 5;
  c.families.rectangles.side_max = 40;
  c.families.bugtraps.side_max = 60;
  return c;
}

class Dataset : public ::testing::Test {
 protected:
  std::string dir(const std::string& name) const { return scratch_.path(name); }
  RunReport run(const std::string& name, int threads, int shard = 0, int shards = 1,
                std::function<bool()> stop = {}, std::vector<Split> splits = {}) const {
    RunOptions o;
    o.out = dir(name);
    o.threads = threads;
    o.shard_index = shard;
    o.shard_count = shards;
    o.should_stop = std::move(stop);
    o.splits = std::move(splits);
    return run_datagen(small_config(), o);
  }
  // Every file of a dataset directory (but the shard manifests) with its bytes.
  std::map<std::string, std::string> files(const std::string& name) const {
    std::map<std::string, std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(dir(name))) {
      if (!e.is_regular_file()) continue;
      const std::string rel = fs::relative(e.path(), dir(name)).string();
      if (rel.rfind("manifest-", 0) == 0) continue;
      out[rel] = core::read_file(e.path().string());
    }
    return out;
  }
  testing::ScratchDir scratch_{"cganrrt_dataset"};
};

TEST_F(Dataset, LayoutManifestAndImages) {
  const RunReport r = run("a", 2);
  EXPECT_TRUE(r.complete);
  EXPECT_EQ(r.total, 12u);
  EXPECT_EQ(r.written, 12u);
  const auto f = files("a");
  EXPECT_TRUE(f.count("datagen.yaml"));
  EXPECT_TRUE(f.count("train/000000.png"));
  EXPECT_TRUE(f.count("val/000006.png"));
  EXPECT_TRUE(f.count("test_seen/000008.png"));
  EXPECT_TRUE(f.count("test_unseen/000011.png"));
  const core::RgbImage image = core::load_rgb_image(dir("a") + "/train/000000.png");
  EXPECT_EQ(image.width, 256);
  EXPECT_EQ(image.height, 128);
  // The target half has green; the input half has none.
  int green_in = 0;
  int green_out = 0;
  for (int y = 0; y < 128; ++y) {
    for (int x = 0; x < 128; ++x) {
      green_in += image.at(x, y) == core::Rgb{0, 255, 0};
      green_out += image.at(x + 128, y) == core::Rgb{0, 255, 0};
    }
  }
  EXPECT_EQ(green_in, 0);
  EXPECT_GT(green_out, 50);
  std::ifstream manifest(dir("a") + "/manifest.jsonl");
  std::string line;
  int lines = 0;
  while (std::getline(manifest, line)) {
    ++lines;
    EXPECT_NE(line.find("\"optimal_length\""), std::string::npos);
    EXPECT_NE(line.find("\"rrt_lengths\""), std::string::npos);
  }
  EXPECT_EQ(lines, 12);
}

TEST_F(Dataset, SameBytesWhateverTheThreadCount) {
  run("one", 1);
  run("two", 2);
  EXPECT_EQ(files("one"), files("two"));
}

TEST_F(Dataset, UnseenFamiliesStayOutOfTraining) {
  const DatagenConfig c = small_config();
  for (std::size_t i = 0; i < total_samples(c); ++i) {
    const SplitSlot slot = split_of(c, i);
    const Family f = make_sample(c, i).family;
    const bool unseen = f == Family::kBugtraps || f == Family::kBlobs;
    EXPECT_EQ(unseen, slot.split == Split::kTestUnseen) << i;
  }
}

TEST_F(Dataset, ResumesAfterAnInterruptedRunWithNothingLost) {
  std::atomic<int> calls{0};
  const RunReport partial = run("killed", 2, 0, 1, [&] { return ++calls > 5; });
  EXPECT_FALSE(partial.complete);
  ASSERT_GT(partial.written, 0u);
  // What a kill can leave behind: a torn manifest line, a stray temporary file, and an image
  // whose manifest line was never written.
  {
    std::ofstream(dir("killed") + "/manifest.jsonl", std::ios::app) << "{\"index\": 11, \"fi";
    std::ofstream(dir("killed") + "/train/000003.png.tmp-1-2") << "partial";
    std::ofstream(dir("killed") + "/test_unseen/000011.png") << "garbage";
  }
  const RunReport resumed = run("killed", 2);
  EXPECT_TRUE(resumed.complete);
  EXPECT_EQ(resumed.skipped, partial.written);
  run("clean", 1);
  EXPECT_EQ(files("killed"), files("clean"));
}

TEST_F(Dataset, ShardsMergeToTheSingleRun) {
  run("sharded", 1, 0, 3);
  run("sharded", 2, 2, 3);
  EXPECT_THROW(merge_shards(dir("sharded")), core::InputError);  // shard 1 missing
  run("sharded", 1, 1, 3);
  EXPECT_EQ(merge_shards(dir("sharded")), 12u);
  run("single", 2);
  EXPECT_EQ(files("sharded"), files("single"));
}

TEST_F(Dataset, SomeSplitsFirstThenTheRestMakeTheSameDataset) {
  const RunReport r = run("eval_only", 2, 0, 1, {}, {Split::kVal, Split::kTestUnseen});
  EXPECT_TRUE(r.complete);
  EXPECT_EQ(r.total, 4u);
  EXPECT_EQ(r.written, 4u);
  const auto f = files("eval_only");
  EXPECT_TRUE(f.count("val/000006.png"));
  EXPECT_TRUE(f.count("test_unseen/000011.png"));
  EXPECT_FALSE(f.count("train/000000.png"));
  EXPECT_FALSE(f.count("test_seen/000008.png"));

  const RunReport rest = run("eval_only", 1);
  EXPECT_TRUE(rest.complete);
  EXPECT_EQ(rest.skipped, 4u);
  EXPECT_EQ(rest.written, 8u);
  run("whole", 2);
  EXPECT_EQ(files("eval_only"), files("whole"));
}

TEST_F(Dataset, BadSettingsFailBeforeAnyWork) {
  DatagenConfig c = small_config();
  c.problem.min_distance = 1000;
  RunOptions o;
  o.out = dir("bad");
  try {
    run_datagen(c, o);
    FAIL();
  } catch (const core::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("problem.min_distance"), std::string::npos);
  }
  EXPECT_FALSE(fs::exists(dir("bad")));
  c = small_config();
  c.splits.test_unseen.families = {"maze"};
  EXPECT_THROW(run_datagen(c, o), core::ConfigError);
  c = small_config();
  c.splits.train.families = {"rectangels"};
  EXPECT_THROW(run_datagen(c, o), core::ConfigError);
  o.out = "/proc/cganrrt_cannot_write_here";
  EXPECT_THROW(run_datagen(small_config(), o), core::InputError);
}

TEST_F(Dataset, RefusesADirectoryMadeWithAnotherConfig) {
  run("a", 1);
  DatagenConfig other = small_config();
  other.seed = 6;
  RunOptions o;
  o.out = dir("a");
  EXPECT_THROW(run_datagen(other, o), core::InputError);
}

TEST_F(Dataset, ResumesADatasetWrittenBeforeAKeyWasAdded) {
  run("a", 1);
  // The datagen.yaml of a version without ground_truth.source and lattice_slack: the same
  // settings at their defaults, so the dataset is the same.
  const std::string path = dir("a") + "/datagen.yaml";
  std::istringstream in(core::read_file(path));
  std::string older, line;
  int dropped = 0;
  while (std::getline(in, line)) {
    const bool added = line.find("source:") != std::string::npos ||
                       line.find("lattice_slack:") != std::string::npos;
    dropped += added;
    if (!added) older += line + "\n";
  }
  ASSERT_EQ(dropped, 2);
  core::write_file_atomic(path, older);
  EXPECT_TRUE(run("a", 1).complete);
}

}  // namespace
}  // namespace cganrrt::datagen

namespace cganrrt::datagen {
namespace {

DatagenConfig car_config() {
  DatagenConfig c = small_config();
  c.splits.train.maps = 3;
  c.splits.val.maps = 1;
  c.splits.test_seen.maps = 1;
  c.splits.test_unseen.maps = 1;
  c.vehicle.motions = {"dubins", "reeds-shepp"};
  c.vehicle.turning_radius_min = 6;
  c.vehicle.turning_radius_max = 16;
  c.ground_truth.rrt_runs = 4;
  c.ground_truth.max_iterations = 8000;
  c.ground_truth.goal_bias = 0.05;
  return c;
}

// The mean offset from `centre` of the pixels of `color` in the left `side` columns of `image`.
core::Point2 mean_offset(const core::RgbImage& image, int side, core::Rgb color,
                         core::Point2 centre) {
  core::Point2 sum{0, 0};
  int n = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < side; ++x) {
      if (!(image.at(x, y) == color)) continue;
      sum = sum + core::Point2{x + 0.5 - centre.x, y + 0.5 - centre.y};
      ++n;
    }
  }
  return n == 0 ? core::Point2{0, 0} : (1.0 / n) * sum;
}

TEST(CarDataset, PosesHeadingsVehicleAndCarPaths) {
  testing::ScratchDir scratch("cganrrt_car_dataset");
  const DatagenConfig config = car_config();
  RunOptions o;
  o.out = scratch.path("car");
  o.threads = 2;
  ASSERT_TRUE(run_datagen(config, o).complete);
  const std::vector<DatasetEntry> entries =
      read_dataset(o.out, {"train", "val", "test_seen", "test_unseen"}, 0);
  ASSERT_EQ(entries.size(), 6u);
  std::set<planner::VehicleKind> motions;
  for (const DatasetEntry& e : entries) {
    SCOPED_TRACE(e.file);
    ASSERT_TRUE(e.vehicle.is_car());
    motions.insert(e.vehicle.kind);
    EXPECT_GE(e.vehicle.turning_radius, 6);
    EXPECT_LE(e.vehicle.turning_radius, 16);
    EXPECT_EQ(e.vehicle.robot_radius, config.vehicle.robot_radius);
    const core::RgbImage image = core::load_rgb_image(e.file);
    const int side = image.height;
    // The discs still read back as the start and goal ...
    const core::RgbImage input = load_sample(e).input;
    const core::ProblemDiscs discs = core::problem_discs(input);
    ASSERT_TRUE(discs.start && discs.goal);
    EXPECT_LT(core::distance(*discs.start, e.problem.start.point()), 0.5);
    EXPECT_LT(core::distance(*discs.goal, e.problem.goal.point()), 0.5);
    // ... and each heading stroke points along its yaw.
    const auto along = [&](core::Rgb color, core::Point2 at, double yaw) {
      const core::Point2 d = mean_offset(image, side, color, at);
      return (d.x * std::cos(yaw) + d.y * std::sin(yaw)) / std::max(1e-9, std::hypot(d.x, d.y));
    };
    EXPECT_GT(along(core::colors::kStartHeading, e.problem.start.point(), e.problem.start.yaw),
              0.95);
    EXPECT_GT(along(core::colors::kGoalHeading, e.problem.goal.point(), e.problem.goal.yaw), 0.95);
    // The map read back from the input is the map: strokes paint no obstacle.
    EXPECT_EQ(load_sample(e).map.to_grid().cells(),
              core::occupancy_from_image(load_sample(e).target).to_grid().cells());
  }
  EXPECT_EQ(motions.size(), 2u) << "both motions are drawn";
  // Every truth run is a car path: no shorter than the point robot's optimum.
  std::ifstream manifest(o.out + "/manifest.jsonl");
  std::string line;
  while (std::getline(manifest, line)) {
    const nlohmann::json j = nlohmann::json::parse(line);
    ASSERT_FALSE(j.at("rrt_lengths").empty()) << line;
    for (const double length : j.at("rrt_lengths")) {
      EXPECT_GE(length, j.at("optimal_length").get<double>() - 1e-6) << line;
    }
  }
}

// The car lattice's corridor at slack 0.05 for an entry's problem on its map (the lattice truth's
// own oracle).
planner::LatticeCorridor lattice_corridor(const DatasetEntry& e, const DatasetSample& s) {
  return planner::CarLattice(s.map, e.vehicle).corridor(e.problem.start, e.problem.goal, 0.05);
}

// Per map of a car dataset made with `source`: the green pixels inside the car lattice's
// corridor at slack 0.05 and outside it, checking that every corridor pixel is green (but where
// the discs and heading strokes are drawn over it) and returning the entries' RRT runs.
struct TruthCounts {
  int inside = 0, outside = 0;
  std::size_t runs = 0;
};
TruthCounts lattice_truth_counts(TruthSource source, const std::string& out) {
  DatagenConfig config = car_config();
  config.ground_truth.source = source;
  config.ground_truth.lattice_slack = 0.05;
  RunOptions o;
  o.out = out;
  o.threads = 2;
  EXPECT_TRUE(run_datagen(config, o).complete);
  const std::vector<DatasetEntry> entries =
      read_dataset(o.out, {"train", "val", "test_seen", "test_unseen"}, 0);
  EXPECT_EQ(entries.size(), 6u);
  TruthCounts counts;
  std::ifstream manifest(o.out + "/manifest.jsonl");
  std::string line;
  while (std::getline(manifest, line)) {
    counts.runs += nlohmann::json::parse(line).at("rrt_lengths").size();
  }
  for (const DatasetEntry& e : entries) {
    SCOPED_TRACE(e.file);
    const DatasetSample s = load_sample(e);
    const planner::LatticeCorridor corridor = lattice_corridor(e, s);
    EXPECT_TRUE(std::isfinite(corridor.best_cost));
    for (int y = 0; y < s.map.height(); ++y) {
      for (int x = 0; x < s.map.width(); ++x) {
        const bool path = s.target.at(x, y) == core::colors::kPath;
        if (corridor.weight(x, y) > 0) {
          const bool drawn_over = !(s.input.at(x, y) == core::colors::kFree);
          EXPECT_TRUE(path || drawn_over) << x << "," << y;
          counts.inside += path;
        } else {
          counts.outside += path;
        }
      }
    }
  }
  return counts;
}

TEST(CarDataset, LatticeTruthIsTheCarLatticesCorridor) {
  testing::ScratchDir scratch("cganrrt_car_lattice_dataset");
  const TruthCounts lattice = lattice_truth_counts(TruthSource::kLattice, scratch.path("lattice"));
  EXPECT_GT(lattice.inside, 0);
  EXPECT_EQ(lattice.outside, 0) << "green outside the corridor";
  EXPECT_EQ(lattice.runs, 0u);
  // The union adds the RRT runs, which wander outside the corridor.
  const TruthCounts both = lattice_truth_counts(TruthSource::kUnion, scratch.path("union"));
  EXPECT_GT(both.inside, 0);
  EXPECT_GT(both.outside, 0);
  EXPECT_GT(both.runs, 0u);
  for (const TruthSource source : {TruthSource::kLattice, TruthSource::kUnion}) {
    DatagenConfig point = small_config();
    point.ground_truth.source = source;
    try {
      point.validate("lattice.yaml");
      ADD_FAILURE() << "a lattice truth for the point robot was accepted";
    } catch (const core::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("ground_truth.source: " +
                                           std::string(core::enum_name(source))),
                std::string::npos)
          << e.what();
    }
  }
}

// With ground_truth.headings, each sample has its heading target beside it: the lattice
// corridor's headings in core::kHeadingBins bins, on the corridor's pixels and nowhere else; a
// sample whose target is lost is made again on resume.
TEST(CarDataset, HeadingTargetsAreTheLatticeCorridorsHeadings) {
  testing::ScratchDir scratch("cganrrt_car_headings_dataset");
  DatagenConfig config = car_config();
  config.ground_truth.source = TruthSource::kLattice;
  config.ground_truth.headings = true;
  RunOptions o;
  o.out = scratch.path("headings");
  ASSERT_TRUE(run_datagen(config, o).complete);
  const std::vector<DatasetEntry> entries =
      read_dataset(o.out, {"train", "val", "test_seen", "test_unseen"}, 0);
  ASSERT_EQ(entries.size(), 6u);
  std::ifstream manifest(o.out + "/manifest.jsonl");
  std::string line;
  std::map<std::size_t, std::string> headings;
  while (std::getline(manifest, line)) {
    const nlohmann::json j = nlohmann::json::parse(line);
    const std::string file = j.at("headings").get<std::string>();
    EXPECT_EQ(file, "headings/" + j.at("file").get<std::string>());
    headings[j.at("index").get<std::size_t>()] = o.out + "/" + file;
  }
  ASSERT_EQ(headings.size(), 6u);
  int pixels = 0;
  for (const DatasetEntry& e : entries) {
    SCOPED_TRACE(e.file);
    const DatasetSample s = load_sample(e);
    const planner::LatticeCorridor corridor = lattice_corridor(e, s);
    const core::Grid<std::uint8_t> want =
        core::heading_bits(s.map.width(), s.map.height(), corridor.headings, corridor.histogram);
    const core::Grid<std::uint8_t> bits = core::load_gray8_image(headings.at(e.index));
    EXPECT_EQ(bits.cells(), want.cells());
    for (int y = 0; y < s.map.height(); ++y) {
      for (int x = 0; x < s.map.width(); ++x) {
        EXPECT_EQ(bits(x, y) != 0, corridor.weight(x, y) > 0) << x << "," << y;
        pixels += bits(x, y) != 0;
      }
    }
  }
  EXPECT_GT(pixels, 0);
  // A lost heading target: that sample is made again, the others kept.
  fs::remove(headings.at(entries[0].index));
  EXPECT_EQ(run_datagen(config, o).written, 1u);
  EXPECT_TRUE(fs::exists(headings.at(entries[0].index)));
  // The runs' truth has no headings to give.
  config.ground_truth.source = TruthSource::kRrt;
  try {
    config.validate("headings.yaml");
    ADD_FAILURE() << "a heading target from the RRT runs was accepted";
  } catch (const core::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("ground_truth.headings"), std::string::npos) << e.what();
  }
}

TEST(CarDataset, ImpossibleVehiclesFailNamingTheKey) {
  const auto message = [](const DatagenConfig& c) {
    try {
      c.validate("car.yaml");
    } catch (const core::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  DatagenConfig c = car_config();
  c.vehicle.motions = {"holonomic", "dubins"};
  EXPECT_NE(message(c).find("vehicle.motions"), std::string::npos) << message(c);
  c.vehicle.motions = {"tank"};
  EXPECT_NE(message(c).find("unknown motion 'tank'"), std::string::npos) << message(c);
  c = car_config();
  c.vehicle.turning_radius_min = 20;
  EXPECT_NE(message(c).find("vehicle.turning_radius_min"), std::string::npos) << message(c);
  c = car_config();
  c.vehicle.turning_radius_max = 100;
  EXPECT_NE(message(c).find("vehicle.turning_radius_max"), std::string::npos) << message(c);
  c = car_config();
  c.vehicle.robot_radius = 5;
  EXPECT_NE(message(c).find("vehicle.robot_radius"), std::string::npos) << message(c);
  EXPECT_EQ(message(car_config()), "no error");
}

TEST(DatagenResize, ScalesEveryLengthAndKeepsCounts) {
  DatagenConfig c;  // the paper preset at 256 px
  DatagenConfig big = c;
  big.resize_to(1024);
  EXPECT_EQ(big.size, 1024);
  EXPECT_EQ(big.families.rectangles.side_max, 4 * c.families.rectangles.side_max);
  EXPECT_EQ(big.families.rectangles.count_max, c.families.rectangles.count_max);
  EXPECT_EQ(big.families.walls.thickness, 4 * c.families.walls.thickness);
  EXPECT_EQ(big.families.maze.wall, 4 * c.families.maze.wall);
  EXPECT_EQ(big.families.maze.cells, c.families.maze.cells);
  EXPECT_EQ(big.families.bugtraps.side_min, 4 * c.families.bugtraps.side_min);
  EXPECT_EQ(big.families.blobs.radius_max, 4 * c.families.blobs.radius_max);
  EXPECT_DOUBLE_EQ(big.problem.min_distance, 4 * c.problem.min_distance);
  EXPECT_EQ(big.problem.clearance, 4 * c.problem.clearance);
  EXPECT_DOUBLE_EQ(big.ground_truth.step_size, 4 * c.ground_truth.step_size);
  EXPECT_DOUBLE_EQ(big.render.disc_radius, 4 * c.render.disc_radius);
  EXPECT_DOUBLE_EQ(big.render.heading_length, 4 * c.render.heading_length);
  EXPECT_DOUBLE_EQ(big.vehicle.turning_radius_max, 4 * c.vehicle.turning_radius_max);
  EXPECT_DOUBLE_EQ(big.vehicle.robot_radius, 4 * c.vehicle.robot_radius);
  big.validate("resized");
  // Every family makes a 1024 px map with a solvable problem.
  for (const auto& [family, name] : enum_names(Family{})) {
    core::Rng rng(3);
    const core::OccupancyGrid map = generate_map(family, big.families, big.size, rng);
    EXPECT_EQ(map.width(), 1024) << name;
    const auto problem = sample_problem(map, big.problem, rng);
    EXPECT_TRUE(problem.has_value()) << name;
  }
}

}  // namespace
}  // namespace cganrrt::datagen
