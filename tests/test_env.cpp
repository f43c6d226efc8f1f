// World model: current fields (eq. 1, Lamb–Oseen, uniform, scene 3's variation), obstacles (eq. 2,
// R-tree queries), ship tracks.
#include <gtest/gtest.h>

#include <limits>

#include <cmath>

#include "usvplan/core/rng.hpp"
#include "usvplan/env/current.hpp"
#include "usvplan/env/obstacles.hpp"
#include "usvplan/env/traffic.hpp"

using namespace usvplan;

TEST(Eddy, Eq1AtHandComputedPointCounterClockwise) {
  // a = (3, 4), centre (10, 20), p = centre + (5, -2): f = 29,
  // c_x = (-3*5 - 4*(-2)) / 29 = -7/29, c_y = (+3*5 - 4*(-2)) / 29 = 23/29.
  Eddy e{{10, 20}, {3, 4}, 0.0};
  const Vec2 c = e.velocity({15, 18});
  EXPECT_NEAR(c.x, -7.0 / 29.0, 1e-15);
  EXPECT_NEAR(c.y, 23.0 / 29.0, 1e-15);
  // Counter-clockwise: the cross product of the radius with the velocity is positive.
  EXPECT_GT(Vec2(5, -2).cross(c), 0.0);
  // A sink: the radial component points inward.
  EXPECT_LT(Vec2(5, -2).dot(c), 0.0);
}

TEST(Eddy, Eq1ClockwiseWhenAyNegative) {
  // Spiral reading: sgn(a_y) = -1 turns the rotational terms of both components.
  // a = (3, -4), d = (5, -2), f = 29: c_x = (-3*5 + 4*(-2))/29 = -23/29, c_y = (-3*5 - 4*(-2))/29 = -7/29.
  Eddy e{{0, 0}, {3, -4}, 0.0};
  const Vec2 c = e.velocity({5, -2});
  EXPECT_NEAR(c.x, -23.0 / 29.0, 1e-15);
  EXPECT_NEAR(c.y, -7.0 / 29.0, 1e-15);
  EXPECT_LT(Vec2(5, -2).cross(c), 0.0);
}

TEST(Eddy, LiteralReadingAsPrinted) {
  // As printed, a_y < 0 gives c_x = (-|ax| dx - |ay| dy)/f, c_y = (-|ax| dx - |ay| dy)/f.
  Eddy e{{0, 0}, {3, -4}, 0.0, EddyModel::Literal};
  const Vec2 c = e.velocity({5, -2});
  EXPECT_NEAR(c.x, -7.0 / 29.0, 1e-15);
  EXPECT_NEAR(c.y, -7.0 / 29.0, 1e-15);
}

TEST(Eddy, CoreIsContinuousAtRimAndSolidInside) {
  Eddy e{{0, 0}, {355, 355}, 77};
  for (double ang : {0.0, 0.7, 2.0, -2.5}) {
    const Vec2 in = e.velocity(Vec2::polar(77 - 1e-7, ang));
    const Vec2 out = e.velocity(Vec2::polar(77 + 1e-7, ang));
    EXPECT_NEAR(in.x, out.x, 1e-6);
    EXPECT_NEAR(in.y, out.y, 1e-6);
  }
  // Inside the core the speed grows linearly with r.
  EXPECT_NEAR(e.velocity({38.5, 0}).norm() * 2.0, e.velocity({77, 0}).norm(), 1e-12);
  EXPECT_EQ(e.velocity({0, 0}), Vec2(0, 0));
  // Peak speed is on the rim: sqrt(2) * 355 / 77.
  EXPECT_NEAR(e.peakSpeed(), std::sqrt(2.0) * 355.0 / 77.0, 1e-12);
  EXPECT_NEAR(e.velocity({77, 0}).norm(), e.peakSpeed(), 1e-12);
  EXPECT_LT(e.velocity({120, 30}).norm(), e.peakSpeed());
}

TEST(Eddy, WithPeakSpeedScalesAndKeepsSense) {
  Eddy e{{0, 0}, {292, -292}, 64};
  const Eddy f = e.withPeakSpeed(3.0);
  EXPECT_NEAR(f.peakSpeed(), 3.0, 1e-12);
  EXPECT_LT(f.a.y, 0.0);
  EXPECT_LT(Vec2(10, 0).cross(f.velocity({10, 0})), 0.0);  // still clockwise
}

TEST(LambOseen, DivergenceFreeAndPeakAtCoreRadius) {
  Eddy e{{5, -3}, {300, 300}, 60, EddyModel::LambOseen};
  const double h = 1e-3;
  for (Vec2 p : {Vec2{40, 10}, Vec2{-70, 55}, Vec2{5, 100}, Vec2{200, -150}}) {
    const double div = (e.velocity(p + Vec2{h, 0}).x - e.velocity(p - Vec2{h, 0}).x) / (2 * h) +
                       (e.velocity(p + Vec2{0, h}).y - e.velocity(p - Vec2{0, h}).y) / (2 * h);
    EXPECT_NEAR(div, 0.0, 1e-7) << p.x << "," << p.y;
    EXPECT_NEAR((p - e.center).dot(e.velocity(p)), 0.0, 1e-9);  // purely tangential
  }
  const double at_rc = e.velocity(e.center + Vec2{60, 0}).norm();
  EXPECT_NEAR(at_rc, e.peakSpeed(), 1e-9);
  EXPECT_LT(e.velocity(e.center + Vec2{50, 0}).norm(), at_rc);
  EXPECT_LT(e.velocity(e.center + Vec2{70, 0}).norm(), at_rc);
}

TEST(EddyField, SumsEddiesAndUniform) {
  Eddy a{{0, 0}, {100, 100}, 10}, b{{50, 0}, {80, -60}, 5};
  EddyField f({a, b}, {0.5, -0.25});
  const Vec2 p{20, 30};
  const Vec2 want = a.velocity(p) + b.velocity(p) + Vec2{0.5, -0.25};
  EXPECT_EQ(f.at(p, 0.0), want);
  EXPECT_FALSE(f.timeVarying());
}

TEST(TimeVarying, ReproducibleFromSeedAndWithinBounds) {
  std::vector<Eddy> home = {{{-27, -192}, {355, 355}, 77}, {{242, 232}, {617, 617}, 134}};
  CurrentVariation v{10.0, 0.0, 7.0, 5.0, 3};
  TimeVaryingEddyField f(home, {}, v), g(home, {}, v);
  TimeVaryingEddyField other(home, {}, CurrentVariation{10.0, 0.0, 7.0, 5.0, 4});
  int differs = 0;
  for (int k = 0; k < 200; ++k) {
    const double t = k * 2.5;
    for (std::size_t i = 0; i < home.size(); ++i) {
      const Eddy e = f.eddyAt(i, t);
      EXPECT_LE(distance(e.center, home[i].center), 10.0 + 1e-12);
      EXPECT_GE(e.peakSpeed(), 0.0);
      EXPECT_LE(e.peakSpeed(), 7.0 + 1e-12);
      EXPECT_EQ(e.center, g.eddyAt(i, t).center);  // same seed, same draw
      differs += e.center != other.eddyAt(i, t).center;
    }
    EXPECT_EQ(f.at({10, 10}, t), g.at({10, 10}, t));
  }
  EXPECT_GT(differs, 350);
  // Constant within an epoch, changes across epochs.
  EXPECT_EQ(f.at({0, 0}, 5.1), f.at({0, 0}, 9.9));
  EXPECT_NE(f.at({0, 0}, 4.9), f.at({0, 0}, 5.1));
  EXPECT_DOUBLE_EQ(f.epochStart(12.3), 10.0);
}

TEST(TimeVarying, TabledEpochsAnswerAsTheirDraws) {
  // at() reads the epochs of the first hour from a table drawn in the constructor and draws
  // the others per query: both must be the eddies eddyAt gives, summed, bit for bit.
  std::vector<Eddy> home = {{{-27, -192}, {355, 355}, 77}, {{242, 232}, {617, -617}, 134}};
  const Vec2 uniform{0.3, -0.2};
  const TimeVaryingEddyField f(home, uniform, CurrentVariation{10.0, 0.0, 7.0, 5.0, 3});
  for (double t : {0.0, 4.999, 5.0, 1234.5, 3594.9, 3599.999, 3600.0, 3605.2, 1e6, -0.1, -77.0}) {
    const Vec2 p{13.0, -40.0};
    Vec2 want = uniform;
    for (std::size_t i = 0; i < home.size(); ++i) want += f.eddyAt(i, t).velocity(p);
    EXPECT_EQ(f.at(p, t), want) << "t = " << t;
  }
  // A NaN or an out-of-range clock gives a value, not undefined behaviour.
  EXPECT_NO_THROW((void)f.at({0, 0}, std::numeric_limits<double>::quiet_NaN()));
  EXPECT_TRUE(f.at({50, 50}, 1e300).finite());
}

TEST(TimeVarying, PeakSpeedsCoverTheRange) {
  std::vector<Eddy> home = {{{0, 0}, {355, 355}, 77}};
  TimeVaryingEddyField f(home, {}, CurrentVariation{10.0, 2.0, 6.0, 1.0, 9});
  double lo = 1e9, hi = -1e9, sum = 0;
  const int n = 2000;
  for (int k = 0; k < n; ++k) {
    const double s = f.eddyAt(0, k + 0.5).peakSpeed();
    lo = std::min(lo, s);
    hi = std::max(hi, s);
    sum += s;
  }
  EXPECT_GE(lo, 2.0);
  EXPECT_LE(hi, 6.0);
  EXPECT_LT(lo, 2.1);
  EXPECT_GT(hi, 5.9);
  EXPECT_NEAR(sum / n, 4.0, 0.1);
}

TEST(StrongestCurrent, FindsTheRim) {
  EddyField f({Eddy{{0, 0}, {100, 100}, 20}});
  const FieldMaximum m = strongestCurrent(f, Bounds{{-100, -100}, {100, 100}}, 5.0);
  EXPECT_NEAR(m.speed, std::sqrt(2.0) * 100 / 20, 1e-9);
  EXPECT_NEAR(m.where.norm(), 20.0, 1e-9);
}

// --- obstacles ---

static const Polygon kSquare = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};

TEST(Polygon, CentroidAreaAndInflation) {
  EXPECT_DOUBLE_EQ(polygonArea(kSquare), 100.0);
  EXPECT_EQ(polygonCentroid(kSquare), Vec2(5, 5));
  // An L-shape: area centroid differs from the vertex mean.
  const Polygon l = {{0, 0}, {20, 0}, {20, 10}, {10, 10}, {10, 20}, {0, 20}};
  const Vec2 c = polygonCentroid(l);
  EXPECT_NEAR(c.x, 250.0 / 30.0, 1e-12);
  EXPECT_NEAR(c.y, 250.0 / 30.0, 1e-12);
  const Polygon big = inflatePolygon(kSquare, 1.3);  // eq. 2 with (1 + E) = 1.3 about (5, 5)
  EXPECT_NEAR(big[0].x, -1.5, 1e-12);
  EXPECT_NEAR(big[0].y, -1.5, 1e-12);
  EXPECT_NEAR(big[2].x, 11.5, 1e-12);
  EXPECT_NEAR(polygonArea(big), 100.0 * 1.69, 1e-9);
}

TEST(Polygon, SelfIntersection) {
  EXPECT_FALSE(selfIntersecting(kSquare));
  EXPECT_TRUE(selfIntersecting({{0, 0}, {10, 10}, {10, 0}, {0, 10}}));  // bow tie
  EXPECT_TRUE(selfIntersecting({{0, 0}, {10, 0}, {5, 0}, {5, 5}}));     // folds back on an edge
  EXPECT_FALSE(selfIntersecting({{0, 0}, {20, 0}, {20, 10}, {10, 10}, {10, 20}, {0, 20}}));
}

TEST(Polygon, CircleIsCircumscribed) {
  const Polygon c = circlePolygon({3, 4}, 10, 36);
  ObstacleMap m({c});
  for (int k = 0; k < 100; ++k) EXPECT_TRUE(m.inside(Vec2{3, 4} + Vec2::polar(10.0, 0.0628 * k)));
  EXPECT_FALSE(m.inside({3 + 10.3, 4}));
}

TEST(ObstacleMap, PointQueries) {
  ObstacleMap m({kSquare, inflatePolygon(kSquare, 1.0)});
  ObstacleMap one({kSquare});
  EXPECT_EQ(one.containing({5, 5}), 0);
  EXPECT_EQ(one.containing({10, 5}), 0);  // boundary counts as inside
  EXPECT_EQ(one.containing({10.0001, 5}), -1);
  const NearestOutline n = one.nearest({15, 5});
  EXPECT_DOUBLE_EQ(n.distance, 5.0);
  EXPECT_EQ(n.point, Vec2(10, 5));
  EXPECT_EQ(n.index, 0);
  EXPECT_TRUE(one.nearest({5, 6}).inside);
  EXPECT_DOUBLE_EQ(one.clearance({13, 14}), 5.0);
}

TEST(ObstacleMap, SegmentQueriesTouchingCollinearGrazing) {
  ObstacleMap m({kSquare});
  EXPECT_TRUE(m.segmentFree({-5, -5}, {-5, 20}));
  EXPECT_FALSE(m.segmentFree({-5, 5}, {20, 5}));      // crosses
  EXPECT_FALSE(m.segmentFree({-5, 0}, {20, 0}));      // collinear with an edge
  EXPECT_FALSE(m.segmentFree({-5, 5}, {5, 15}));      // grazes the vertex (0, 10) only
  EXPECT_FALSE(m.segmentFree({10, -5}, {10, 0}));     // ends on a vertex
  EXPECT_FALSE(m.segmentFree({2, 2}, {8, 8}));        // wholly inside
  EXPECT_TRUE(m.segmentFree({-5, 5.001}, {5, 15.001}));
  EXPECT_TRUE(m.segmentFree({11, -5}, {11, 20}));     // parallel, 1 m off
  EXPECT_DOUBLE_EQ(m.segmentClearance({11, -5}, {11, 20}), 1.0);
  EXPECT_DOUBLE_EQ(m.segmentClearance({-5, 5}, {20, 5}), 0.0);
}

TEST(ObstacleMap, IndexMatchesBruteForceOnManyIslands) {
  std::vector<Polygon> polys;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j) polys.push_back(circlePolygon({i * 25.0, j * 25.0}, 6.0, 8));
  ObstacleMap m(polys);
  Rng rng(5);
  for (int k = 0; k < 300; ++k) {
    const Vec2 a{rng.uniform(-20, 1000), rng.uniform(-20, 1000)};
    const Vec2 b = a + Vec2{rng.uniform(-30, 30), rng.uniform(-30, 30)};
    bool brute_free = true;
    double brute_clear = 1e18;
    for (const Polygon& p : polys) {
      ObstacleMap single({p});
      brute_free = brute_free && single.segmentFree(a, b);
      brute_clear = std::min(brute_clear, single.clearance(a));
    }
    EXPECT_EQ(m.segmentFree(a, b), brute_free);
    EXPECT_DOUBLE_EQ(m.clearance(a), brute_clear);
  }
}

TEST(ObstacleMap, WithinAndInflatedCopy) {
  ObstacleMap m({kSquare, Polygon{{100, 100}, {110, 100}, {105, 110}}});
  EXPECT_EQ(m.within({-3, -3}, {-3, 30}, 3.0), std::vector<int>{0});
  EXPECT_TRUE(m.within({-3, -3}, {-3, 30}, 2.9).empty());
  const ObstacleMap big = m.inflated(1.3);
  EXPECT_TRUE(big.inside({-1.4, 5}));
  EXPECT_FALSE(m.inside({-1.4, 5}));
  ObstacleMap copy = big;
  EXPECT_TRUE(copy.inside({-1.4, 5}));
}

// --- ships ---

TEST(ShipTrack, ConstantVelocityExtrapolatesBothWays) {
  const ShipTrack s = ShipTrack::constantVelocity({10, 0}, {2, -1});
  EXPECT_EQ(s.at(5).position, Vec2(20, -5));
  EXPECT_EQ(s.at(-2).position, Vec2(6, 2));
  EXPECT_EQ(s.at(100).velocity, Vec2(2, -1));
}

TEST(ShipTrack, WaypointsAtSpeedThenStop) {
  const ShipTrack s = ShipTrack::waypoints({{0, 0}, {30, 0}, {30, 40}}, 5.0);
  EXPECT_EQ(s.at(0).position, Vec2(0, 0));
  EXPECT_EQ(s.at(3).position, Vec2(15, 0));
  EXPECT_EQ(s.at(8).position, Vec2(30, 10));
  EXPECT_EQ(s.at(14).position, Vec2(30, 40));
  EXPECT_EQ(s.at(50).position, Vec2(30, 40));
  EXPECT_EQ(s.at(50).velocity, Vec2(0, 0));
  EXPECT_EQ(s.at(8).velocity, Vec2(0, 5));
}
