#pragma once
// Internal: the B-spline smoothing behind `astar-bspline` (paper Table 4's "A* with B-spline
// curve"; docs/global-planners-grid.md).
#include <utility>
#include <vector>

#include "usvplan/core/vec2.hpp"
#include "usvplan/env/obstacles.hpp"

namespace usvplan::detail {

/// Samples of the clamped uniform B-spline of degree min(3, n - 1) over the control points:
/// every knot, and points about `spacing` apart along the curve in between. The first and
/// last samples are the first and last control points exactly.
struct SplineSamples {
  std::vector<Vec2> points;
  std::vector<double> param;  ///< curve parameter of each point; knot span k is [k, k+1]
  int spans{0};
  /// Knot spans the curve passes through between points[k] and points[k+1].
  std::pair<int, int> chordSpans(std::size_t k) const;
};
SplineSamples sampleClampedBSpline(const std::vector<Vec2>& control, double spacing);

struct SmoothedRoute {
  std::vector<Vec2> path;
  int refits{0};          ///< how many times control points had to be repeated and the curve refitted
  int repeated_points{0}; ///< control points repeated at least once in the final curve
  bool fell_back{false};  ///< the curve could not be made free: `path` is the input polyline
};

/// Smooths a collision-free polyline (its vertices are the control points) by a clamped cubic
/// B-spline, sampled every ~`spacing` m. Every chord of the samples is checked with
/// map.segmentFree; where one touches an inflated outline, the control points of that knot
/// span are repeated (multiplicity up to 3, at which the curve runs on the polyline itself)
/// and the curve refitted. The refinement is local (a span depends on 4 control points only)
/// and terminates: at multiplicity 3 everywhere the curve is the input polyline.
SmoothedRoute smoothWithBSpline(const std::vector<Vec2>& route, const ObstacleMap& map, double spacing = 2.0);

}  // namespace usvplan::detail
