// The statistics module against values computed by hand (numpy's default quantile, type 7) and its
// rule for empty, missing and infinite input.
#include "cganrrt/core/stats.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "cganrrt/core/error.hpp"

namespace cganrrt::core {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(Stats, QuantilesInterpolateBetweenOrderStatistics) {
  const std::vector<double> v{7, 1, 3, 5};  // sorted 1 3 5 7
  EXPECT_DOUBLE_EQ(median(v), 4.0);
  EXPECT_DOUBLE_EQ(quantile(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile(v, 1.0), 7.0);
  EXPECT_DOUBLE_EQ(quantile(v, 0.25), 2.5);  // position 0.75 between 1 and 3
  EXPECT_DOUBLE_EQ(quantile(v, 0.75), 5.5);
  EXPECT_DOUBLE_EQ(median({2, 9, 4}), 4.0);
  EXPECT_DOUBLE_EQ(median({3}), 3.0);
  EXPECT_THROW(quantile(v, 1.5), Error);
}

TEST(Stats, EmptyIsNaNMissingIsDroppedNeverReachedIsInfinite) {
  EXPECT_TRUE(std::isnan(median({})));
  EXPECT_TRUE(std::isnan(quantile({kNaN, kNaN}, 0.25)));
  EXPECT_DOUBLE_EQ(median({kNaN, 2, 4}), 3.0);
  // A run that never got there sorts last: the median is finite while more than half got there.
  EXPECT_DOUBLE_EQ(median({1, 2, kInf}), 2.0);
  EXPECT_EQ(median({1, kInf}), kInf);
  EXPECT_EQ(median({1, 2, kInf, kInf}), kInf);
  EXPECT_DOUBLE_EQ(quantile({1, 2, 3, kInf}, 0.5), 2.5);
  EXPECT_EQ(quantile({1, 2, 3, kInf}, 0.75), kInf);
  EXPECT_EQ(median({kInf}), kInf);
}

TEST(Stats, FirstWithinIsTheFirstPointAtOrBelowTheTarget) {
  const std::vector<TracePoint> trace{{0.1, 130, 10}, {0.2, 112, 20}, {0.5, 104, 50}};
  ASSERT_TRUE(first_within(trace, 100, 1.05).has_value());
  EXPECT_DOUBLE_EQ(first_within(trace, 100, 1.05)->time_s, 0.5);
  EXPECT_DOUBLE_EQ(first_within(trace, 100, 1.12)->count, 20);  // at the target itself
  EXPECT_DOUBLE_EQ(first_within(trace, 100, 2.0)->time_s, 0.1);
  EXPECT_FALSE(first_within(trace, 100, 1.01).has_value());
  EXPECT_FALSE(first_within({}, 100, 2.0).has_value());
  EXPECT_FALSE(first_within(trace, kInf, 1.05).has_value());
}

}  // namespace
}  // namespace cganrrt::core
