#pragma once
// Our polygons as Boost.Geometry's: for checking our own obstacle queries against Boost's
// algorithms (tests/test_obstacle_index.cpp, bench/bench_obstacle_scaling.cpp).
#include <boost/geometry/algorithms/correct.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <boost/geometry/geometries/segment.hpp>

#include "usvplan/env/obstacles.hpp"

namespace usvplan {

using BoostPoint = boost::geometry::model::d2::point_xy<double>;
using BoostPolygon = boost::geometry::model::polygon<BoostPoint>;  ///< clockwise and closed, Boost's default
using BoostSegment = boost::geometry::model::segment<BoostPoint>;

/// The polygon as Boost's, closed and oriented as Boost expects whatever its own orientation.
inline BoostPolygon toBoost(const Polygon& poly) {
  BoostPolygon out;
  for (const Vec2& v : poly) out.outer().emplace_back(v.x, v.y);
  boost::geometry::correct(out);
  return out;
}

}  // namespace usvplan
