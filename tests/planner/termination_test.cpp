#include <gtest/gtest.h>

#include "cganrrt/planner/termination.hpp"

namespace cganrrt::planner {
namespace {

TEST(Termination, CombinatorsStopAtTheFirstCondition) {
  const Termination t = iterations(100) | seconds(2.0) | cost_below(10.0);
  EXPECT_TRUE(t.bounded());
  EXPECT_FALSE(t.should_stop({50, 1.0, 20.0}));
  EXPECT_TRUE(t.should_stop({100, 1.0, 20.0}));
  EXPECT_TRUE(t.should_stop({50, 2.0, 20.0}));
  EXPECT_TRUE(t.should_stop({50, 1.0, 10.0}));
  EXPECT_EQ(t.describe(), "iterations(100) | seconds(2) | cost_below(10)");
}

TEST(Termination, FirstSolutionAndUnbounded) {
  const Termination t = first_solution();
  EXPECT_FALSE(t.bounded());
  EXPECT_FALSE(t.should_stop({1, 0.0, std::numeric_limits<double>::infinity()}));
  EXPECT_TRUE(t.should_stop({1, 0.0, 123.0}));
  EXPECT_TRUE((t | iterations(5)).bounded());
  EXPECT_EQ((iterations(5) | iterations(3)).max_iterations(), 3u);
}

}  // namespace
}  // namespace cganrrt::planner
