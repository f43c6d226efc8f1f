#include "usvplan/env/obstacles.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/box.hpp>
#include <boost/geometry/geometries/point.hpp>
#include <boost/geometry/geometries/segment.hpp>
#include <boost/geometry/index/rtree.hpp>

namespace usvplan {
namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
using BPoint = bg::model::point<double, 2, bg::cs::cartesian>;
using BBox = bg::model::box<BPoint>;
using BSegment = bg::model::segment<BPoint>;
using Entry = std::pair<BBox, int>;

// The R-tree (Boost.Geometry) finds candidate islands by bounding box; the exact predicates
// below are hand-written orientation tests, several times faster than Boost's general
// relate() machinery on these small polygons and exact about touching (which blocks).
struct ObstacleMap::Index {
  bgi::rtree<Entry, bgi::quadratic<16>> tree;
};

namespace {

BPoint bp(Vec2 p) { return BPoint(p.x, p.y); }

BBox boxOf(const Polygon& poly) {
  BBox b(bp(poly.front()), bp(poly.front()));
  for (const Vec2& v : poly) bg::expand(b, bp(v));
  return b;
}

double orient(Vec2 a, Vec2 b, Vec2 c) { return (b - a).cross(c - a); }
int sign(double v) { return (v > 0.0) - (v < 0.0); }
bool onSegment(Vec2 a, Vec2 b, Vec2 p) {  // p collinear with a, b: within their box?
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

/// Closed segments [a, b] and [c, d] share a point (touching and collinear overlap included).
bool segmentsIntersect(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const int o1 = sign(orient(a, b, c)), o2 = sign(orient(a, b, d));
  const int o3 = sign(orient(c, d, a)), o4 = sign(orient(c, d, b));
  if (o1 != o2 && o3 != o4) return true;
  if (o1 == 0 && onSegment(a, b, c)) return true;
  if (o2 == 0 && onSegment(a, b, d)) return true;
  if (o3 == 0 && onSegment(c, d, a)) return true;
  if (o4 == 0 && onSegment(c, d, b)) return true;
  return false;
}

double segmentSegmentDistance(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  if (segmentsIntersect(a, b, c, d)) return 0.0;
  return std::min({pointSegmentDistance(a, c, d), pointSegmentDistance(b, c, d), pointSegmentDistance(c, a, b),
                   pointSegmentDistance(d, a, b)});
}

/// Point in polygon, boundary counted as inside (crossing number plus an on-edge test).
bool coveredBy(const Polygon& poly, Vec2 p) {
  bool in = false;
  const std::size_t n = poly.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2 a = poly[j], b = poly[i];
    if (orient(a, b, p) == 0.0 && onSegment(a, b, p)) return true;
    if ((b.y > p.y) != (a.y > p.y)) {
      const double x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (p.x < x) in = !in;
    }
  }
  return in;
}

bool segmentHitsPolygon(const Polygon& poly, Vec2 a, Vec2 b) {
  const std::size_t n = poly.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++)
    if (segmentsIntersect(a, b, poly[j], poly[i])) return true;
  return coveredBy(poly, a);  // wholly inside (neither end outside, no edge crossed)
}

struct OutlinePoint {
  double distance;
  Vec2 point;
};
OutlinePoint nearestOnOutline(const Polygon& poly, Vec2 p) {
  OutlinePoint best{std::numeric_limits<double>::infinity(), {}};
  const std::size_t n = poly.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2 a = poly[j], ab = poly[i] - poly[j];
    const double l2 = ab.squaredNorm();
    double t = l2 > 0.0 ? (p - a).dot(ab) / l2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    const Vec2 q = a + ab * t;
    const double dd = distance(p, q);
    if (dd < best.distance) best = {dd, q};
  }
  return best;
}

double segmentPolygonDistance(const Polygon& poly, Vec2 a, Vec2 b) {
  if (segmentHitsPolygon(poly, a, b)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  const std::size_t n = poly.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) best = std::min(best, segmentSegmentDistance(a, b, poly[j], poly[i]));
  return best;
}

BBox segmentBox(Vec2 a, Vec2 b, double pad) {
  return BBox(BPoint(std::min(a.x, b.x) - pad, std::min(a.y, b.y) - pad),
              BPoint(std::max(a.x, b.x) + pad, std::max(a.y, b.y) + pad));
}

}  // namespace

double polygonArea(const Polygon& poly) {
  double a = 0.0;
  const std::size_t n = poly.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) a += poly[j].cross(poly[i]);
  return 0.5 * a;
}

Vec2 polygonCentroid(const Polygon& poly) {
  // Area centroid, computed relative to the first vertex for numerical stability.
  const Vec2 o = poly.front();
  double a2 = 0.0;
  Vec2 c;
  const std::size_t n = poly.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2 p = poly[j] - o, q = poly[i] - o;
    const double w = p.cross(q);
    a2 += w;
    c += (p + q) * w;
  }
  if (a2 == 0.0) {  // degenerate: vertex mean
    Vec2 m;
    for (const Vec2& v : poly) m += v;
    return m / static_cast<double>(n);
  }
  return o + c / (3.0 * a2);
}

Polygon inflatePolygon(const Polygon& poly, double scale) {
  const Vec2 c = polygonCentroid(poly);
  Polygon out;
  out.reserve(poly.size());
  for (const Vec2& v : poly) out.push_back(c + (v - c) * scale);
  return out;
}

Polygon offsetPolygon(const Polygon& poly, double margin, int points_per_circle) {
  if (margin <= 0.0 || poly.size() < 3) return poly;
  using BPolygon = bg::model::polygon<BPoint>;  // clockwise, closed: Boost's default
  BPolygon in;
  for (const Vec2& v : poly) in.outer().push_back(bp(v));
  bg::correct(in);  // closes the ring and orients it as Boost expects
  const double radius = margin / std::cos(kPi / points_per_circle);
  bg::model::multi_polygon<BPolygon> out;
  bg::buffer(in, out, bg::strategy::buffer::distance_symmetric<double>(radius),
             bg::strategy::buffer::side_straight(), bg::strategy::buffer::join_round(points_per_circle),
             bg::strategy::buffer::end_flat(), bg::strategy::buffer::point_circle(points_per_circle));
  if (out.empty()) return poly;  // cannot happen for a valid polygon; keep the outline rather than none
  // An outward offset of one polygon is one polygon; take the largest should Boost split it.
  const auto largest = std::max_element(out.begin(), out.end(), [](const BPolygon& a, const BPolygon& b) {
    return bg::area(a) < bg::area(b);
  });
  Polygon result;
  const auto& ring = largest->outer();
  for (std::size_t i = 0; i + 1 < ring.size(); ++i) result.push_back({ring[i].get<0>(), ring[i].get<1>()});
  if (polygonArea(result) < 0.0) std::reverse(result.begin(), result.end());
  return result;
}

Polygon circlePolygon(Vec2 center, double radius, int n) {
  Polygon out;
  const double r = radius / std::cos(kPi / n);  // circumscribed: the polygon contains the circle
  for (int i = 0; i < n; ++i) out.push_back(center + Vec2::polar(r, kTwoPi * i / n));
  return out;
}

bool selfIntersecting(const Polygon& poly) {
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
      const Vec2 a = poly[i], b = poly[(i + 1) % n], c = poly[j], d = poly[(j + 1) % n];
      if (adjacent) {
        // Adjacent edges share one vertex; they must not fold back onto each other.
        const Vec2 shared = (j == i + 1) ? b : a;
        const Vec2 p = (j == i + 1) ? a : b, q = (j == i + 1) ? d : c;
        if (orient(p, shared, q) == 0.0 && (p - shared).dot(q - shared) > 0.0) return true;
        continue;
      }
      if (segmentsIntersect(a, b, c, d)) return true;
    }
  return false;
}

ObstacleMap::ObstacleMap() : index_(std::make_unique<Index>()) {}
ObstacleMap::ObstacleMap(std::vector<Polygon> polygons) : polygons_(std::move(polygons)), index_(std::make_unique<Index>()) {
  std::vector<Entry> entries;
  entries.reserve(polygons_.size());
  for (std::size_t i = 0; i < polygons_.size(); ++i) entries.emplace_back(boxOf(polygons_[i]), static_cast<int>(i));
  index_->tree = bgi::rtree<Entry, bgi::quadratic<16>>(entries);  // bulk load (packing)
}
ObstacleMap::~ObstacleMap() = default;
ObstacleMap::ObstacleMap(const ObstacleMap& o) : ObstacleMap(o.polygons_) {}
ObstacleMap& ObstacleMap::operator=(const ObstacleMap& o) {
  if (this != &o) *this = ObstacleMap(o.polygons_);
  return *this;
}
ObstacleMap::ObstacleMap(ObstacleMap&&) noexcept = default;
ObstacleMap& ObstacleMap::operator=(ObstacleMap&&) noexcept = default;

int ObstacleMap::containing(Vec2 p) const {
  for (auto it = index_->tree.qbegin(bgi::intersects(bp(p))); it != index_->tree.qend(); ++it)
    if (coveredBy(polygons_[static_cast<std::size_t>(it->second)], p)) return it->second;
  return -1;
}

bool ObstacleMap::segmentFree(Vec2 a, Vec2 b) const {
  for (auto it = index_->tree.qbegin(bgi::intersects(segmentBox(a, b, 0.0))); it != index_->tree.qend(); ++it)
    if (segmentHitsPolygon(polygons_[static_cast<std::size_t>(it->second)], a, b)) return false;
  return true;
}

// Nearest-first queries ask the R-tree for k boxes at a time, k growing 8-fold until the
// answer is settled. Asking for all n boxes at once (k = n) makes Boost's incremental query
// visit and sort every box on each call, O(n log n): with 1e5 islands each query took ~10 ms.
namespace {
constexpr unsigned kFirstNearest = 16;
}

NearestOutline ObstacleMap::nearest(Vec2 p) const {
  NearestOutline best{std::numeric_limits<double>::infinity(), {}, -1, false};
  if (polygons_.empty()) return best;
  const auto n = static_cast<unsigned>(polygons_.size());
  for (unsigned k = std::min(n, kFirstNearest);; k = k > n / 8 ? n : 8 * k) {
    // The answer is the minimum over every polygon whose box is within the best distance
    // found, whatever order the boxes come in: the outline nearest to p (ties: the smaller
    // index), or the smallest-index polygon that contains p.
    best = {std::numeric_limits<double>::infinity(), {}, -1, false};
    int inside = -1;
    unsigned seen = 0;
    bool settled = false;
    for (auto it = index_->tree.qbegin(bgi::nearest(bp(p), k)); it != index_->tree.qend(); ++it, ++seen) {
      const double box = bg::distance(bp(p), it->first);
      if (inside >= 0 ? box > 0.0 : box > best.distance) {  // boxes come nearest first
        settled = true;
        break;
      }
      const Polygon& poly = polygons_[static_cast<std::size_t>(it->second)];
      if (coveredBy(poly, p)) {
        if (inside < 0 || it->second < inside) inside = it->second;
        continue;
      }
      if (inside >= 0) continue;
      const OutlinePoint q = nearestOnOutline(poly, p);
      if (q.distance < best.distance || (q.distance == best.distance && it->second < best.index))
        best = {q.distance, q.point, it->second, false};
    }
    if (settled || seen < k || k == n) {
      if (inside >= 0)
        return {0.0, nearestOnOutline(polygons_[static_cast<std::size_t>(inside)], p).point, inside, true};
      return best;
    }
  }
}

double ObstacleMap::segmentClearance(Vec2 a, Vec2 b) const {
  double best = std::numeric_limits<double>::infinity();
  if (polygons_.empty()) return best;
  const BSegment seg(bp(a), bp(b));
  const auto n = static_cast<unsigned>(polygons_.size());
  for (unsigned k = std::min(n, kFirstNearest);; k = k > n / 8 ? n : 8 * k) {
    unsigned seen = 0;
    bool settled = false;
    for (auto it = index_->tree.qbegin(bgi::nearest(seg, k)); it != index_->tree.qend(); ++it, ++seen) {
      if (bg::distance(seg, it->first) > best) {
        settled = true;
        break;
      }
      best = std::min(best, segmentPolygonDistance(polygons_[static_cast<std::size_t>(it->second)], a, b));
      if (best == 0.0) return best;
    }
    if (settled || seen < k || k == n) return best;
  }
}

std::vector<int> ObstacleMap::within(Vec2 a, Vec2 b, double radius) const {
  std::vector<int> out;
  for (auto it = index_->tree.qbegin(bgi::intersects(segmentBox(a, b, radius))); it != index_->tree.qend(); ++it)
    if (segmentPolygonDistance(polygons_[static_cast<std::size_t>(it->second)], a, b) <= radius) out.push_back(it->second);
  std::sort(out.begin(), out.end());  // deterministic order, whatever the tree's
  return out;
}

ObstacleMap ObstacleMap::inflated(double scale) const {
  std::vector<Polygon> out;
  out.reserve(polygons_.size());
  for (const Polygon& p : polygons_) out.push_back(inflatePolygon(p, scale));
  return ObstacleMap(std::move(out));
}

}  // namespace usvplan
