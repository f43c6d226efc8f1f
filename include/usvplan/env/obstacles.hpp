#pragma once
// Static obstacles (islands): simple polygons, indexed by a Boost.Geometry R-tree so that point,
// segment and clearance queries cost O(log n) in the number of islands. A scenario keeps two
// maps: the real outlines (collisions are judged against them) and the outlines inflated by
// eq. 2 (planners avoid these).
#include <memory>
#include <optional>
#include <vector>

#include "usvplan/core/vec2.hpp"

namespace usvplan {

using Polygon = std::vector<Vec2>;  ///< simple polygon, vertices in order, not closed (last != first)

/// Area centroid of a simple polygon.
Vec2 polygonCentroid(const Polygon& poly);
double polygonArea(const Polygon& poly);  ///< signed: > 0 counter-clockwise
/// Eq. 2: every vertex scaled by `scale` = (1 + E) about the area centroid.
Polygon inflatePolygon(const Polygon& poly, double scale);
/// A safety margin in metres: the outline pushed out by `margin`, a true offset (Clipper's
/// ClipperOffset, in millimetres) with round corners. Every point of the result is at least
/// `margin` from `poly` and at most 0.3% + 3 mm farther: the corner arcs' chords stray a little
/// inside the arc, and the offset is raised by more than that and by the rounding to millimetres. margin == 0
/// returns `poly` unchanged. The result is counter-clockwise; a bay that the margin closes off
/// becomes land (the hole is dropped).
Polygon offsetPolygon(const Polygon& poly, double margin);
/// A circle as a circumscribed regular polygon (contains the circle), `n` vertices.
Polygon circlePolygon(Vec2 center, double radius, int n = 72);
/// True when the polygon's edges cross one another (non-adjacent edges intersect).
bool selfIntersecting(const Polygon& poly);

struct NearestOutline {
  double distance{0};  ///< >= 0 outside; 0 on or inside an outline
  Vec2 point;          ///< nearest outline point
  int index{-1};       ///< which polygon, -1 when the map is empty
  bool inside{false};
};

class ObstacleMap {
 public:
  ObstacleMap();
  explicit ObstacleMap(std::vector<Polygon> polygons);
  ~ObstacleMap();
  ObstacleMap(const ObstacleMap&);
  ObstacleMap& operator=(const ObstacleMap&);
  ObstacleMap(ObstacleMap&&) noexcept;
  ObstacleMap& operator=(ObstacleMap&&) noexcept;

  const std::vector<Polygon>& polygons() const { return polygons_; }
  std::size_t size() const { return polygons_.size(); }
  bool empty() const { return polygons_.empty(); }

  /// Index of a polygon containing p (boundary included), or -1.
  int containing(Vec2 p) const;
  bool inside(Vec2 p) const { return containing(p) >= 0; }
  /// True when the closed segment [a, b] touches no polygon (touching a vertex or an edge
  /// counts as blocked: planners must keep off the inflated outline).
  bool segmentFree(Vec2 a, Vec2 b) const;
  /// Distance from p to the nearest outline (0 inside), the nearest point and which polygon.
  NearestOutline nearest(Vec2 p) const;
  double clearance(Vec2 p) const { return nearest(p).distance; }
  /// Smallest distance between segment [a, b] and any outline (0 when they touch).
  double segmentClearance(Vec2 a, Vec2 b) const;
  /// Indices of polygons whose outline comes within `radius` of the segment [a, b].
  std::vector<int> within(Vec2 a, Vec2 b, double radius) const;

  /// The same islands scaled about their centroids (eq. 2).
  ObstacleMap inflated(double scale) const;

 private:
  struct Index;
  struct Outline;  ///< one polygon with its edge index (src/env/obstacles.cpp)
  Outline outline(int i) const;
  std::vector<Polygon> polygons_;
  std::unique_ptr<Index> index_;
};

}  // namespace usvplan
