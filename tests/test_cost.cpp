// Eq. 4 and eq. 6: path length and the crab-to-hold-track sailing time.
#include <gtest/gtest.h>

#include <cmath>

#include "usvplan/cost/sailing_time.hpp"

using namespace usvplan;

TEST(LegTime, StillWater) {
  UniformField still({0, 0});
  EXPECT_NEAR(legTime(still, {0, 0}, {300, 400}, 10.0), 50.0, 1e-12);
  EXPECT_DOUBLE_EQ(legTime(still, {1, 1}, {1, 1}, 10.0), 0.0);
}

TEST(LegTime, HeadTailAndCrossCurrentsMatchClosedForm) {
  const double V = 10.0, L = 500.0;
  EXPECT_NEAR(legTime(UniformField({3, 0}), {0, 0}, {L, 0}, V), L / 13.0, 1e-9);   // tail
  EXPECT_NEAR(legTime(UniformField({-3, 0}), {0, 0}, {L, 0}, V), L / 7.0, 1e-9);   // head
  EXPECT_NEAR(legTime(UniformField({0, 6}), {0, 0}, {L, 0}, V), L / 8.0, 1e-9);    // cross: sqrt(100-36)
  // Oblique: c = (2, 4), track along x: s = 2 + sqrt(100 - 16).
  EXPECT_NEAR(legTime(UniformField({2, 4}), {0, 0}, {L, 0}, V), L / (2 + std::sqrt(84.0)), 1e-9);
}

TEST(LegTime, InfeasibleWhenCrossCurrentReachesSpeedOrHeadCurrentWins) {
  EXPECT_TRUE(std::isinf(legTime(UniformField({0, 10}), {0, 0}, {100, 0}, 10.0)));
  EXPECT_TRUE(std::isinf(legTime(UniformField({0, 10.5}), {0, 0}, {100, 0}, 10.0)));
  EXPECT_TRUE(std::isinf(legTime(UniformField({-12, 0}), {0, 0}, {100, 0}, 10.0)));
  EXPECT_TRUE(std::isfinite(legTime(UniformField({0, 9.99}), {0, 0}, {100, 0}, 10.0)));
  // With the current that is too strong, the downstream leg is fine.
  EXPECT_NEAR(legTime(UniformField({12, 0}), {0, 0}, {100, 0}, 10.0), 100.0 / 22.0, 1e-9);
}

TEST(LegTime, AsymmetricInAnEddy) {
  EddyField f({Eddy{{0, 0}, {355, 355}, 77}});
  const Vec2 a{-200, 100}, b{200, 100};
  const double ab = legTime(f, a, b, 10.0), ba = legTime(f, b, a, 10.0);
  EXPECT_TRUE(std::isfinite(ab));
  EXPECT_TRUE(std::isfinite(ba));
  EXPECT_GT(std::abs(ab - ba), 1.0);  // north of a CCW eddy the water runs west: b->a is faster
  EXPECT_LT(ba, ab);
}

TEST(LegTime, SublegRefinementConverges) {
  EddyField f({Eddy{{0, 0}, {355, 355}, 77}, Eddy{{242, 232}, {617, 617}, 134}});
  const Vec2 a{-430, -346}, b{355, 400};
  const double fine = legTime(f, a, b, 10.0, 0.0, 0.05);
  EXPECT_NEAR(legTime(f, a, b, 10.0), fine, 1e-3 * fine);  // 2 m sub-legs: well within 0.1%
}

TEST(LegTime, ClockAdvancesInTimeVaryingField) {
  // The eddy's strength is redrawn every 5 s; a 200 m leg takes ~20 s and so crosses epochs: its
  // time differs from the time in the frozen epoch-0 field, and equals it when the leg is short.
  std::vector<Eddy> home = {{{100, 60}, {300, 300}, 50}};
  TimeVaryingEddyField f(home, {}, CurrentVariation{0.0, 0.0, 9.0, 5.0, 1});
  EddyField frozen(f.eddiesAt(0.0));
  const double live = legTime(f, {0, 0}, {200, 0}, 10.0, 0.0);
  const double still = legTime(frozen, {0, 0}, {200, 0}, 10.0, 0.0);
  EXPECT_TRUE(std::isfinite(live));
  EXPECT_GT(std::abs(live - still), 1e-3);
  EXPECT_DOUBLE_EQ(legTime(f, {0, 0}, {20, 0}, 10.0, 0.0), legTime(frozen, {0, 0}, {20, 0}, 10.0, 0.0));
}

TEST(PathCost, LengthAndTimeSumTheLegs) {
  const std::vector<Vec2> path = {{0, 0}, {30, 40}, {30, 100}};
  EXPECT_DOUBLE_EQ(pathLength(path), 110.0);
  UniformField f({0, 2});
  EXPECT_NEAR(pathTime(f, path, 10.0), legTime(f, {0, 0}, {30, 40}, 10.0) + 60.0 / 12.0, 1e-12);
  EXPECT_TRUE(std::isinf(pathTime(UniformField({0, -11}), path, 10.0)));
}

TEST(CrabHeading, PointsUpstreamOfTheTrack) {
  // Track east, current north 6 m/s, V = 10: heading = atan2(-6, 8).
  EXPECT_NEAR(crabHeading({0, 6}, {1, 0}, 10.0), std::atan2(-6.0, 8.0), 1e-12);
}

TEST(Angles, WrapAndSignedDifference) {
  EXPECT_DOUBLE_EQ(wrapAngle(kPi), kPi);
  EXPECT_NEAR(wrapAngle(-kPi), kPi, 1e-15);
  EXPECT_NEAR(wrapAngle(3 * kPi / 2), -kPi / 2, 1e-15);
  EXPECT_NEAR(angleDiff(-3.0, 3.0), kTwoPi - 6.0, 1e-15);  // across the cut, counter-clockwise
  EXPECT_NEAR(angleDiff(0.1, -0.1), 0.2, 1e-15);
}
