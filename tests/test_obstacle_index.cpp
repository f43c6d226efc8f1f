// The edge index of large polygons (>= 256 vertices, src/env/obstacles.cpp): every query gives
// the answer of a plain scan of all edges. Checked against Boost.Geometry's own algorithms on a
// jagged 5000-vertex island with islets, at random points and legs near and far from the shore.
#include <gtest/gtest.h>

#include <cmath>

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <boost/geometry/geometries/segment.hpp>

#include "usvplan/core/rng.hpp"
#include "usvplan/env/boost_polygon.hpp"
#include "usvplan/env/obstacles.hpp"

namespace usvplan {
namespace {

namespace bg = boost::geometry;

Polygon jagged(int n, Rng& rng) {
  Polygon p;
  for (int i = 0; i < n; ++i) {
    const double t = kTwoPi * i / n;
    const double r = 1000.0 * (1.0 + 0.2 * std::sin(7 * t) + 0.05 * std::sin(53 * t) + 0.01 * rng.uniform(-1.0, 1.0));
    p.push_back(Vec2::polar(r, t));
  }
  return p;
}


TEST(ObstacleIndex, LargePolygonsAnswerAsAPlainScanWould) {
  Rng rng(3);
  std::vector<Polygon> polys{jagged(5000, rng)};
  for (int k = 0; k < 10; ++k) polys.push_back(circlePolygon(Vec2::polar(1600.0, kTwoPi * k / 10), 40.0, 300));
  const ObstacleMap map(polys);
  std::vector<BoostPolygon> peer;
  for (const Polygon& p : polys) peer.push_back(toBoost(p));
  int inside = 0, blocked = 0;
  for (int i = 0; i < 3000; ++i) {
    // Half the queries within 60 m of the big shore, where the index has to be exact.
    const double t = rng.uniform(0.0, kTwoPi);
    const Vec2 p = i % 2 == 0 ? Vec2{rng.uniform(-2000.0, 2000.0), rng.uniform(-2000.0, 2000.0)}
                              : polys[0][static_cast<std::size_t>(rng.below(5000))] + Vec2::polar(rng.uniform(0.0, 60.0), t);
    const Vec2 q = p + Vec2::polar(rng.uniform(1.0, 150.0), rng.uniform(0.0, kTwoPi));
    const BoostPoint bp(p.x, p.y);
    const BoostSegment bs({p.x, p.y}, {q.x, q.y});
    bool in = false, hit = false;
    double dp = 1e300, ds = 1e300;
    for (const BoostPolygon& b : peer) {
      in = in || bg::covered_by(bp, b);
      hit = hit || bg::intersects(bs, b);
      dp = std::min(dp, bg::distance(bp, b));
      ds = std::min(ds, bg::distance(bs, b));
    }
    inside += in;
    blocked += hit;
    ASSERT_EQ(map.containing(p) >= 0, in) << i;
    ASSERT_EQ(map.segmentFree(p, q), !hit) << i;
    ASSERT_NEAR(map.segmentClearance(p, q), ds, 1e-9 * (1.0 + ds)) << i;
    const NearestOutline n = map.nearest(p);
    ASSERT_EQ(n.inside, in) << i;
    if (!in) {
      ASSERT_NEAR(n.distance, dp, 1e-9 * (1.0 + dp)) << i;
      ASSERT_NEAR(distance(n.point, p), n.distance, 1e-9 * (1.0 + dp)) << i;
    }
    const std::vector<int> near = map.within(p, q, 25.0);
    for (std::size_t k = 0; k < peer.size(); ++k) {
      const bool expect = bg::distance(bs, peer[k]) <= 25.0;
      ASSERT_EQ(std::find(near.begin(), near.end(), static_cast<int>(k)) != near.end(), expect) << i << " polygon " << k;
    }
  }
  // The queries did exercise both answers.
  EXPECT_GT(inside, 300);
  EXPECT_GT(blocked, 300);
  EXPECT_LT(blocked, 2700);
}

TEST(ObstacleIndex, ACopyAnswersTheSame) {
  Rng rng(5);
  const ObstacleMap map({jagged(2000, rng)});
  const ObstacleMap copy = map;  // rebuilds its indexes
  for (int i = 0; i < 200; ++i) {
    const Vec2 p{rng.uniform(-1500.0, 1500.0), rng.uniform(-1500.0, 1500.0)};
    EXPECT_EQ(map.nearest(p).distance, copy.nearest(p).distance);
    EXPECT_EQ(map.nearest(p).point.x, copy.nearest(p).point.x);
    EXPECT_EQ(map.segmentClearance(p, p + Vec2{50, 20}), copy.segmentClearance(p, p + Vec2{50, 20}));
  }
}

}  // namespace
}  // namespace usvplan
