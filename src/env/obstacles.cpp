#include "usvplan/env/obstacles.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/box.hpp>
#include <boost/geometry/geometries/point.hpp>
#include <boost/geometry/geometries/segment.hpp>
#include <boost/geometry/index/rtree.hpp>
#include <clipper.hpp>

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
using Tree = bgi::rtree<Entry, bgi::quadratic<16>>;

namespace {

/// Polygons with at least this many vertices get an R-tree of their edges, so that a query
/// costs about the edges near it rather than all of them (a full-resolution coastline has 1e5).
/// Below it a plain loop over the edges is faster than the tree.
constexpr std::size_t kEdgeIndexMin = 256;

/// The edges of one large polygon: entry i is edge i, from vertex i - 1 (n - 1 for i = 0) to
/// vertex i, the order of the plain loops below.
struct EdgeIndex {
  Tree tree;
  double max_x;  ///< the polygon's largest x: where a ray to +x leaves it
};

}  // namespace

struct ObstacleMap::Index {
  Tree tree;                                       ///< each polygon's bounding box
  std::vector<std::unique_ptr<EdgeIndex>> edges;   ///< per polygon; null below kEdgeIndexMin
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

BBox segmentBox(Vec2 a, Vec2 b, double pad) {
  return BBox(BPoint(std::min(a.x, b.x) - pad, std::min(a.y, b.y) - pad),
              BPoint(std::max(a.x, b.x) + pad, std::max(a.y, b.y) + pad));
}

/// A pad for box queries that the exact tests decide: far above the rounding of coordinates of
/// this size, far below any distance that matters (1e-9 relative).
double roundingPad(Vec2 a, Vec2 b) { return 1e-9 * (1.0 + std::max({std::abs(a.x), std::abs(a.y), std::abs(b.x), std::abs(b.y)})); }

constexpr unsigned kFirstNearest = 16;

/// Nearest-first over a tree's entries: `visit(entry)` until it returns false (settled) or
/// every entry is seen. The tree is asked for k entries at a time, k growing 8-fold until the
/// answer is settled: asking for all n at once makes Boost's incremental query visit and sort
/// every box on each call, O(n log n) (with 1e5 islands each query took ~10 ms). `reset()`
/// starts each pass afresh.
template <class Geometry, class Reset, class Visit>
void nearestFirst(const Tree& tree, const Geometry& g, Reset reset, Visit visit) {
  const auto n = static_cast<unsigned>(tree.size());
  if (n == 0) return;
  for (unsigned k = std::min(n, kFirstNearest);; k = k > n / 8 ? n : 8 * k) {
    reset();
    unsigned seen = 0;
    for (auto it = tree.qbegin(bgi::nearest(g, k)); it != tree.qend(); ++it, ++seen)
      if (!visit(*it)) return;
    if (seen < k || k == n) return;
  }
}

/// Whether a box at `box` can still hold something nearer than `best` (a hair of slack: the box
/// distance and an edge's own distance round differently).
bool mayBeNearer(double box, double best) { return box <= best * (1.0 + 1e-12) + 1e-12; }

std::unique_ptr<EdgeIndex> edgeIndexOf(const Polygon& poly) {
  if (poly.size() < kEdgeIndexMin) return nullptr;
  std::vector<Entry> entries;
  entries.reserve(poly.size());
  double max_x = poly.front().x;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2 a = poly[i == 0 ? poly.size() - 1 : i - 1], b = poly[i];
    entries.emplace_back(segmentBox(a, b, 0.0), static_cast<int>(i));
    max_x = std::max(max_x, b.x);
  }
  return std::make_unique<EdgeIndex>(EdgeIndex{Tree(entries), max_x});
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

Polygon offsetPolygon(const Polygon& poly, double margin) {
  if (margin <= 0.0 || poly.size() < 3) return poly;
  // Clipper works on integers: millimetres. Its round corners are chords of arcs of radius
  // delta; measured, they stray up to about twice ArcTolerance inside the arc (the unit test
  // checks the margin along every edge). delta is raised by three ArcTolerances and by the
  // rounding to millimetres (<= 0.71 mm a vertex) so that every point keeps the margin.
  constexpr double kUnitsPerMetre = 1000.0;
  const double arc_tolerance = std::max(1.0, 0.001 * margin * kUnitsPerMetre);
  ClipperLib::Path in;
  in.reserve(poly.size());
  for (const Vec2& v : poly)
    in.emplace_back(static_cast<ClipperLib::cInt>(std::llround(v.x * kUnitsPerMetre)),
                    static_cast<ClipperLib::cInt>(std::llround(v.y * kUnitsPerMetre)));
  if (!ClipperLib::Orientation(in)) std::reverse(in.begin(), in.end());  // an outer ring: grows outwards
  ClipperLib::ClipperOffset offset;
  offset.ArcTolerance = arc_tolerance;
  offset.AddPath(in, ClipperLib::jtRound, ClipperLib::etClosedPolygon);
  ClipperLib::Paths out;
  offset.Execute(out, margin * kUnitsPerMetre + 3.0 * arc_tolerance + 2.0);
  // The outer ring is the one of largest (positive) area; the others are holes: water that the
  // offset encloses, which becomes land.
  const ClipperLib::Path* outer = nullptr;
  double largest = 0.0;
  for (const ClipperLib::Path& path : out)
    if (const double a = ClipperLib::Area(path); a > largest) largest = a, outer = &path;
  if (outer == nullptr) return poly;  // cannot happen for a polygon with area; keep the outline rather than none
  Polygon result;
  result.reserve(outer->size());
  for (const ClipperLib::IntPoint& q : *outer)
    result.push_back({static_cast<double>(q.X) / kUnitsPerMetre, static_cast<double>(q.Y) / kUnitsPerMetre});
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

/// One polygon with its edge index when it has one. Every query gives the same answer with and
/// without the index, bit for bit: the index only skips edges that cannot change it.
struct ObstacleMap::Outline {
  const Polygon& poly;
  const EdgeIndex* index;

  Vec2 from(std::size_t i) const { return poly[i == 0 ? poly.size() - 1 : i - 1]; }

  /// Calls f(i) for every edge i whose box meets `box()` (every edge without an index: the box
  /// is then not even made, since small polygons are the planners' hot path).
  template <class MakeBox, class F>
  bool anyEdge(MakeBox box, F f) const {
    if (index == nullptr) {
      for (std::size_t i = 0; i < poly.size(); ++i)
        if (f(i)) return true;
      return false;
    }
    for (auto it = index->tree.qbegin(bgi::intersects(box())); it != index->tree.qend(); ++it)
      if (f(static_cast<std::size_t>(it->second))) return true;
    return false;
  }

  /// Point in polygon, boundary counted as inside (crossing number plus an on-edge test). With
  /// an index, only the edges that a ray from p to +x meets can cross it or hold p.
  bool covers(Vec2 p) const {
    bool in = false;
    const auto ray = [&] {
      const double pad = roundingPad(p, p);
      return BBox(BPoint(p.x - pad, p.y), BPoint(std::max(p.x, index->max_x) + pad, p.y));
    };
    const bool on_edge = anyEdge(ray, [&](std::size_t i) {
      const Vec2 a = from(i), b = poly[i];
      if (orient(a, b, p) == 0.0 && onSegment(a, b, p)) return true;
      if ((b.y > p.y) != (a.y > p.y)) {
        const double x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
        if (p.x < x) in = !in;
      }
      return false;
    });
    return on_edge || in;
  }

  bool hitBy(Vec2 a, Vec2 b) const {
    const bool crossed = anyEdge([&] { return segmentBox(a, b, roundingPad(a, b)); },
                                 [&](std::size_t i) { return segmentsIntersect(a, b, from(i), poly[i]); });
    return crossed || covers(a);  // wholly inside (neither end outside, no edge crossed)
  }

  struct Point {
    double distance;
    Vec2 point;
  };
  /// The nearest outline point to p: the first edge (in edge order) at the least distance.
  Point nearestTo(Vec2 p) const {
    Point best{std::numeric_limits<double>::infinity(), {}};
    std::size_t best_edge = 0;
    auto consider = [&](std::size_t i) {
      const Vec2 a = from(i), ab = poly[i] - a;
      const double l2 = ab.squaredNorm();
      double t = l2 > 0.0 ? (p - a).dot(ab) / l2 : 0.0;
      t = std::clamp(t, 0.0, 1.0);
      const Vec2 q = a + ab * t;
      const double dd = distance(p, q);
      if (dd < best.distance || (dd == best.distance && i < best_edge)) {
        best = {dd, q};
        best_edge = i;
      }
    };
    if (index == nullptr) {
      for (std::size_t i = 0; i < poly.size(); ++i) consider(i);
      return best;
    }
    nearestFirst(
        index->tree, bp(p), [&] { best = {std::numeric_limits<double>::infinity(), {}}; },
        [&](const Entry& e) {
          if (!mayBeNearer(bg::distance(bp(p), e.first), best.distance)) return false;
          consider(static_cast<std::size_t>(e.second));
          return true;
        });
    return best;
  }

  double distanceTo(Vec2 a, Vec2 b) const {
    if (hitBy(a, b)) return 0.0;
    double best = std::numeric_limits<double>::infinity();
    if (index == nullptr) {
      for (std::size_t i = 0; i < poly.size(); ++i) best = std::min(best, segmentSegmentDistance(a, b, from(i), poly[i]));
      return best;
    }
    const BSegment seg(bp(a), bp(b));
    nearestFirst(
        index->tree, seg, [&] { best = std::numeric_limits<double>::infinity(); },
        [&](const Entry& e) {
          if (!mayBeNearer(bg::distance(seg, e.first), best)) return false;
          const auto i = static_cast<std::size_t>(e.second);
          best = std::min(best, segmentSegmentDistance(a, b, from(i), poly[i]));
          return true;
        });
    return best;
  }
};

ObstacleMap::ObstacleMap() : index_(std::make_unique<Index>()) {}
ObstacleMap::ObstacleMap(std::vector<Polygon> polygons) : polygons_(std::move(polygons)), index_(std::make_unique<Index>()) {
  std::vector<Entry> entries;
  entries.reserve(polygons_.size());
  for (std::size_t i = 0; i < polygons_.size(); ++i) entries.emplace_back(boxOf(polygons_[i]), static_cast<int>(i));
  index_->tree = Tree(entries);  // bulk load (packing)
  index_->edges.reserve(polygons_.size());
  for (const Polygon& poly : polygons_) index_->edges.push_back(edgeIndexOf(poly));
}
ObstacleMap::~ObstacleMap() = default;
ObstacleMap::ObstacleMap(const ObstacleMap& o) : ObstacleMap(o.polygons_) {}
ObstacleMap& ObstacleMap::operator=(const ObstacleMap& o) {
  if (this != &o) *this = ObstacleMap(o.polygons_);
  return *this;
}
ObstacleMap::ObstacleMap(ObstacleMap&&) noexcept = default;
ObstacleMap& ObstacleMap::operator=(ObstacleMap&&) noexcept = default;

ObstacleMap::Outline ObstacleMap::outline(int i) const {
  const auto k = static_cast<std::size_t>(i);
  return {polygons_[k], index_->edges[k].get()};
}

int ObstacleMap::containing(Vec2 p) const {
  for (auto it = index_->tree.qbegin(bgi::intersects(bp(p))); it != index_->tree.qend(); ++it)
    if (outline(it->second).covers(p)) return it->second;
  return -1;
}

bool ObstacleMap::segmentFree(Vec2 a, Vec2 b) const {
  for (auto it = index_->tree.qbegin(bgi::intersects(segmentBox(a, b, 0.0))); it != index_->tree.qend(); ++it)
    if (outline(it->second).hitBy(a, b)) return false;
  return true;
}

NearestOutline ObstacleMap::nearest(Vec2 p) const {
  // The answer is the minimum over every polygon whose box is within the best distance found,
  // whatever order the boxes come in: the outline nearest to p (ties: the smaller index), or
  // the smallest-index polygon that contains p.
  NearestOutline best{std::numeric_limits<double>::infinity(), {}, -1, false};
  int inside = -1;
  nearestFirst(
      index_->tree, bp(p),
      [&] {
        best = {std::numeric_limits<double>::infinity(), {}, -1, false};
        inside = -1;
      },
      [&](const Entry& e) {
        const double box = bg::distance(bp(p), e.first);
        if (inside >= 0 ? box > 0.0 : box > best.distance) return false;  // boxes come nearest first
        const Outline o = outline(e.second);
        if (o.covers(p)) {
          if (inside < 0 || e.second < inside) inside = e.second;
          return true;
        }
        if (inside >= 0) return true;
        const Outline::Point q = o.nearestTo(p);
        if (q.distance < best.distance || (q.distance == best.distance && e.second < best.index))
          best = {q.distance, q.point, e.second, false};
        return true;
      });
  if (inside >= 0) return {0.0, outline(inside).nearestTo(p).point, inside, true};
  return best;
}

double ObstacleMap::segmentClearance(Vec2 a, Vec2 b) const {
  double best = std::numeric_limits<double>::infinity();
  const BSegment seg(bp(a), bp(b));
  nearestFirst(
      index_->tree, seg, [] {},
      [&](const Entry& e) {
        if (bg::distance(seg, e.first) > best) return false;
        best = std::min(best, outline(e.second).distanceTo(a, b));
        return best > 0.0;
      });
  return best;
}

std::vector<int> ObstacleMap::within(Vec2 a, Vec2 b, double radius) const {
  std::vector<int> out;
  for (auto it = index_->tree.qbegin(bgi::intersects(segmentBox(a, b, radius))); it != index_->tree.qend(); ++it)
    if (outline(it->second).distanceTo(a, b) <= radius) out.push_back(it->second);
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
