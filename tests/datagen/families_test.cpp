#include <gtest/gtest.h>

#include "cganrrt/core/enum.hpp"
#include "cganrrt/core/error.hpp"
#include "cganrrt/datagen/families.hpp"
#include "cganrrt/datagen/problem.hpp"

namespace cganrrt::datagen {
namespace {

class Families : public ::testing::TestWithParam<Family> {};

std::string family_name(const ::testing::TestParamInfo<Family>& param) {
  return std::string(core::enum_name(param.param));
}

TEST_P(Families, MapsAreDeterministicVariedAndSolvable) {
  const FamiliesConfig config;
  int solvable = 0;
  std::size_t previous_free = 0;
  bool varied = false;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    core::Rng a(seed);
    core::Rng b(seed);
    const core::OccupancyGrid m1 = generate_map(GetParam(), config, 256, a);
    const core::OccupancyGrid m2 = generate_map(GetParam(), config, 256, b);
    ASSERT_EQ(m1.to_grid().cells(), m2.to_grid().cells());
    const std::size_t free = m1.free_cell_count();
    EXPECT_GT(free, 256u * 256u / 3) << "family leaves too little free space";
    EXPECT_LT(free, 256u * 256u) << "family drew no obstacle";
    varied = varied || (seed > 1 && free != previous_free);
    previous_free = free;
    core::Rng prng(seed);
    const auto problem = sample_problem(m1, ProblemConfig{}, prng);
    if (!problem) continue;
    ++solvable;
    EXPECT_TRUE(problem->optimum.exists);
    EXPECT_GE(core::distance(problem->problem.start, problem->problem.goal), 100.0);
    EXPECT_TRUE(has_clearance(m1, problem->problem.start, 5));
    EXPECT_TRUE(has_clearance(m1, problem->problem.goal, 5));
  }
  EXPECT_TRUE(varied);
  EXPECT_GE(solvable, 6);
}

INSTANTIATE_TEST_SUITE_P(All, Families,
                         ::testing::Values(Family::kRectangles, Family::kWalls, Family::kMaze,
                                           Family::kBugtraps, Family::kBlobs),
                         family_name);

TEST(FamiliesConfig, ImpossibleSettingsAreConfigErrors) {
  FamiliesConfig c;
  c.maze.wall = 20;
  EXPECT_THROW(c.validate(256, "x.yaml"), core::ConfigError);
  c = FamiliesConfig{};
  c.rectangles.side_max = 300;
  try {
    c.validate(256, "x.yaml");
    FAIL();
  } catch (const core::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("x.yaml: families.rectangles.side_max"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace cganrrt::datagen
