#include <gtest/gtest.h>

#include "cganrrt/core/rng.hpp"

namespace cganrrt::core {
namespace {

TEST(Rng, SameSeedSameSequence) {
  Rng a(5);
  Rng b(5);
  Rng c(6);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const auto x = a();
    EXPECT_EQ(x, b());
    differs = differs || x != c();
  }
  EXPECT_TRUE(differs);
}

TEST(Rng, KnownFirstValueIsStableAcrossPlatforms) {
  // Pinned so that datasets and trees stay reproducible from one release to the next.
  Rng r(0);
  EXPECT_EQ(r(), 0x99ec5f36cb75f2b4ull);
}

TEST(Rng, UniformAndBelowStayInRange) {
  Rng r(1);
  double sum = 0;
  for (int i = 0; i < 100000; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    ASSERT_LT(r.below(7), 7u);
  }
  EXPECT_NEAR(sum / 100000, 0.5, 0.01);
}

TEST(Rng, StreamsAreIndependentOfOrder) {
  Rng a = Rng::for_stream(9, 3);
  Rng b = Rng::for_stream(9, 3);
  Rng c = Rng::for_stream(9, 4);
  const auto x = a();
  EXPECT_EQ(x, b());
  EXPECT_NE(x, c());
}

}  // namespace
}  // namespace cganrrt::core
