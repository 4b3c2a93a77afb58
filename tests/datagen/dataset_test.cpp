#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>

#include "cganrrt/core/error.hpp"
#include "cganrrt/core/files.hpp"
#include "cganrrt/core/map_io.hpp"
#include "cganrrt/datagen/dataset.hpp"
#include "cganrrt/datagen/families.hpp"
#include "cganrrt/datagen/problem.hpp"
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
                std::function<bool()> stop = {}) const {
    RunOptions o;
    o.out = dir(name);
    o.threads = threads;
    o.shard_index = shard;
    o.shard_count = shards;
    o.should_stop = std::move(stop);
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
    EXPECT_EQ(unseen, slot.split == 3) << i;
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

}  // namespace
}  // namespace cganrrt::datagen

namespace cganrrt::datagen {
namespace {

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
