// The car's steering curves: every curve ends at its goal pose, follows the car's rules (arcs of
// the turning radius and straight lines, forward only for Dubins), and, where OMPL is present,
// has the length of OMPL's DubinsStateSpace / ReedsSheppStateSpace and passes through the same
// poses on 10,000 random pose pairs each.
#include "cganrrt/planner/steering.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cganrrt/core/error.hpp"
#include "cganrrt/core/rng.hpp"

#ifdef CGANRRT_TEST_WITH_OMPL
#include "cganrrt/ompl_adaptor/car_curves.hpp"
#endif

namespace cganrrt::planner {
namespace {

constexpr double kPi = 3.14159265358979323846;

Pose2 random_pose(core::Rng& rng, double extent) {
  return {extent * rng.uniform(), extent * rng.uniform(), (2 * rng.uniform() - 1) * kPi};
}

double pose_gap(const Pose2& a, const Pose2& b) {
  return std::hypot(a.x - b.x, a.y - b.y) + std::fabs(wrap_angle(a.yaw - b.yaw));
}

class Steering : public ::testing::TestWithParam<Motion> {};

TEST_P(Steering, EveryCurveEndsAtItsGoalAndObeysTheCar) {
  core::Rng rng(3);
  const double radius = 7.5;
  const CarSteering steering(GetParam(), radius);
  for (int i = 0; i < 5000; ++i) {
    const Pose2 a = random_pose(rng, 60);
    const Pose2 b = i % 10 == 0 ? Pose2{a.x + rng.uniform(), a.y, a.yaw + 0.1 * rng.uniform()}
                                : random_pose(rng, 60);
    const Curve c = steering.shortest(a, b);
    ASSERT_TRUE(std::isfinite(c.length)) << "pair " << i;
    EXPECT_GE(c.length, std::hypot(a.x - b.x, a.y - b.y) - 1e-9);
    double sum = 0;
    for (std::size_t k = 0; k < c.count; ++k) {
      sum += std::fabs(c.segments[k].length);
      if (GetParam() == Motion::kDubins) {
        EXPECT_GT(c.segments[k].length, 0) << "pair " << i;
      }
    }
    EXPECT_NEAR(sum, c.length, 1e-9);
    EXPECT_LT(pose_gap(steering.pose_at(a, c, c.length), b), 1e-6) << "pair " << i;
    // Moving along the curve: each small step goes along (or against) the heading and turns
    // at most step / radius.
    Pose2 prev = a;
    const int pieces = 200;
    for (int k = 1; k <= pieces; ++k) {
      int gear = 0;
      const double ds = c.length / pieces;
      const Pose2 p = steering.pose_at(a, c, c.length * k / pieces, &gear);
      EXPECT_LE(std::fabs(wrap_angle(p.yaw - prev.yaw)), ds / radius + 1e-9);
      EXPECT_LE(std::hypot(p.x - prev.x, p.y - prev.y), ds + 1e-9);
      if (GetParam() == Motion::kDubins) {
        EXPECT_EQ(gear, 1);
      }
      prev = p;
    }
  }
}

TEST(Steering, ReedsSheppIsSymmetricAndNeverLongerThanDubins) {
  core::Rng rng(5);
  const CarSteering rs(Motion::kReedsShepp, 10);
  const CarSteering dubins(Motion::kDubins, 10);
  for (int i = 0; i < 2000; ++i) {
    const Pose2 a = random_pose(rng, 80);
    const Pose2 b = random_pose(rng, 80);
    EXPECT_NEAR(rs.distance(a, b), rs.distance(b, a), 1e-7);
    EXPECT_LE(rs.distance(a, b), dubins.distance(a, b) + 1e-9);
  }
}

TEST(Steering, ADeadEndNeedsReverse) {
  // Turning around in place: forward only it takes a loop; with reverse, a three-point turn.
  const double r = 10;
  const Pose2 a{50, 50, 0};
  const Pose2 back{50, 50, kPi};
  const double dubins = CarSteering(Motion::kDubins, r).distance(a, back);
  const double rs = CarSteering(Motion::kReedsShepp, r).distance(a, back);
  EXPECT_GT(dubins, 2 * r);
  EXPECT_LT(rs, dubins);
  // Straight back: reverse only.
  const Curve c = CarSteering(Motion::kReedsShepp, r).shortest(a, Pose2{40, 50, 0});
  ASSERT_EQ(c.count, 1u);
  EXPECT_NEAR(c.segments[0].length, -10, 1e-9);
}

TEST(Steering, RefusesABadRadius) {
  EXPECT_THROW(CarSteering(Motion::kDubins, 0), core::Error);
  EXPECT_THROW(CarSteering(Motion::kDubins, NAN), core::Error);
  EXPECT_THROW(CarSteering(Motion::kReedsShepp, -1), core::Error);
}

INSTANTIATE_TEST_SUITE_P(Motions, Steering,
                         ::testing::Values(Motion::kDubins, Motion::kReedsShepp));

#ifdef CGANRRT_TEST_WITH_OMPL
namespace ob = ompl::base;

bool same_word(const Curve& a, const Curve& b) {
  std::size_t i = 0, j = 0;
  // Zero-length pieces do not count.
  const auto skip = [](const Curve& c, std::size_t& k) {
    while (k < c.count && std::fabs(c.segments[k].length) < 1e-9) ++k;
  };
  for (;;) {
    skip(a, i);
    skip(b, j);
    if (i == a.count || j == b.count) return i == a.count && j == b.count;
    if (a.segments[i].kind != b.segments[j].kind ||
        std::fabs(a.segments[i].length - b.segments[j].length) > 1e-6) {
      return false;
    }
    ++i;
    ++j;
  }
}

// Our shortest curve against OMPL's on 10,000 random pairs: the same length on every pair, our
// interpolation of OMPL's own word through OMPL's poses, and the same word except where two words
// tie for the shortest (Reeds-Shepp's words have symmetric twins of equal length).
template <class Space>
void against_ompl(Motion motion, double radius) {
  const auto space = std::make_shared<Space>(radius);
  const CarSteering steering(motion, radius);
  core::Rng rng(17);
  ob::State* a = space->allocState();
  ob::State* b = space->allocState();
  ob::State* mid = space->allocState();
  const auto set = [](ob::State* s, const Pose2& p) {
    auto* se2 = s->as<ob::SE2StateSpace::StateType>();
    se2->setXY(p.x, p.y);
    se2->setYaw(p.yaw);
  };
  int ties = 0;
  for (int i = 0; i < 10000; ++i) {
    const Pose2 pa = random_pose(rng, 100);
    const Pose2 pb = random_pose(rng, 100);
    set(a, pa);
    set(b, pb);
    const Curve ours = steering.shortest(pa, pb);
    const double theirs = space->distance(a, b);
    ASSERT_NEAR(ours.length, theirs, 1e-6 * std::max(1.0, theirs)) << "pair " << i;
    const Curve word = ompl_adaptor::to_curve(*space, a, b, radius);
    for (const double t : {1.0 / 3, 2.0 / 3}) {
      space->interpolate(a, b, t, mid);
      const auto* m = mid->as<ob::SE2StateSpace::StateType>();
      const Pose2 along = steering.pose_at(pa, word, t * word.length);
      EXPECT_LT(pose_gap(along, {m->getX(), m->getY(), m->getYaw()}), 1e-5)
          << "pair " << i << " at " << t;
    }
    ties += !same_word(ours, word);
  }
  // Ties are rare: a word that differed often would be a wrong word of the same length.
  EXPECT_LT(ties, 200);
  std::printf("words different from OMPL's with the same length (ties): %d of 10000\n", ties);
  space->freeState(a);
  space->freeState(b);
  space->freeState(mid);
}

TEST(SteeringAgainstOmpl, DubinsLengthsAndPosesOn10000Pairs) {
  against_ompl<ob::DubinsStateSpace>(Motion::kDubins, 12.0);
}

TEST(SteeringAgainstOmpl, ReedsSheppLengthsAndPosesOn10000Pairs) {
  against_ompl<ob::ReedsSheppStateSpace>(Motion::kReedsShepp, 12.0);
}
#endif

}  // namespace
}  // namespace cganrrt::planner
