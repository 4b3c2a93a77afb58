#include <gtest/gtest.h>

#include <vector>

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

TEST(Termination, PolledIsCalledAtMostOncePerPeriodAndStopsForGood) {
  std::vector<double> calls;
  bool stop = false;
  const Termination t = iterations(1000) | polled(
                                               [&](const Progress& p) {
                                                 calls.push_back(p.seconds);
                                                 return stop;
                                               },
                                               0.5);
  EXPECT_TRUE(t.bounded());
  EXPECT_FALSE(t.should_stop({1, 0.0, 9.0}));
  EXPECT_FALSE(t.should_stop({2, 0.2, 9.0}));
  EXPECT_FALSE(t.should_stop({3, 0.6, 9.0}));
  EXPECT_EQ(calls, (std::vector<double>{0.0, 0.6}));
  stop = true;
  EXPECT_FALSE(t.should_stop({4, 0.7, 9.0}));  // not polled before 1.1 s
  EXPECT_TRUE(t.should_stop({5, 1.1, 9.0}));
  stop = false;
  const Termination copy = t;  // copies share the poll and its answer
  EXPECT_TRUE(copy.should_stop({6, 1.2, 9.0}));
  EXPECT_EQ(calls.size(), 3u);
  EXPECT_EQ(t.describe(), "iterations(1000)");  // a poll is not a budget
}

TEST(Termination, TwoPollsBothRun) {
  int a = 0;
  int b = 0;
  const Termination t = polled([&](const Progress&) { return ++a == 2; }, 0.0) |
                        polled([&](const Progress&) { return ++b < 0; }, 0.0) | iterations(9);
  EXPECT_FALSE(t.should_stop({1, 0.0, 1.0}));
  EXPECT_TRUE(t.should_stop({2, 0.1, 1.0}));
  EXPECT_EQ(a, 2);
  EXPECT_EQ(b, 2);
}

}  // namespace
}  // namespace cganrrt::planner
