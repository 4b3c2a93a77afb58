#include <gtest/gtest.h>

#include <utility>
#include <vector>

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
    EXPECT_GE(core::distance(problem->problem.start.point(), problem->problem.goal.point()), 100.0);
    EXPECT_TRUE(has_clearance(m1, problem->problem.start.point(), 5));
    EXPECT_TRUE(has_clearance(m1, problem->problem.goal.point(), 5));
  }
  EXPECT_TRUE(varied);
  EXPECT_GE(solvable, 6);
}

INSTANTIATE_TEST_SUITE_P(All, Families,
                         ::testing::Values(Family::kRectangles, Family::kWalls, Family::kMaze,
                                           Family::kBugtraps, Family::kBlobs, Family::kRooms,
                                           Family::kCaves),
                         family_name);

// Every room of a floor plan is reachable: the free cells form one 4-connected component.
TEST(Families, RoomsAreOneConnectedFloor) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    core::Rng rng(seed);
    const core::OccupancyGrid m = generate_map(Family::kRooms, FamiliesConfig{}, 256, rng);
    std::vector<std::uint8_t> seen(256 * 256, 0);
    std::vector<int> stack;
    for (int i = 0; i < 256 * 256 && stack.empty(); ++i) {
      if (!m.occupied(i % 256, i / 256)) stack.push_back(i);
    }
    ASSERT_FALSE(stack.empty());
    seen[static_cast<std::size_t>(stack[0])] = 1;
    std::size_t reached = 1;
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      const int x = i % 256;
      const int y = i / 256;
      for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        const int j = (y + dy) * 256 + (x + dx);
        if (m.occupied(x + dx, y + dy) || seen[static_cast<std::size_t>(j)]) continue;
        seen[static_cast<std::size_t>(j)] = 1;
        ++reached;
        stack.push_back(j);
      }
    }
    EXPECT_EQ(reached, m.free_cell_count()) << "seed " << seed;
  }
}

TEST(FamiliesConfig, ImpossibleSettingsAreConfigErrors) {
  FamiliesConfig c;
  c.maze.wall = 20;
  EXPECT_THROW(c.validate(256, "x.yaml"), core::ConfigError);
  c = FamiliesConfig{};
  c.rooms.room_max = 60;  // 2 * 32 + 4 > 60: a 61 px room could not be cut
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
