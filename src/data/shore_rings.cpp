#include "usvplan/data/shore_rings.hpp"

#include <polyclipping/clipper.hpp>

#include "usvplan/env/obstacles.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

namespace usvplan {

namespace {

void makeCounterClockwise(ShoreRing& r) {
  if (polygonArea(r) < 0.0) std::reverse(r.begin(), r.end());
}

/// Position along the box's edge, counter-clockwise from the lower-left corner (bottom edge
/// eastwards, right edge northwards, top westwards, left southwards); negative when `p` is
/// not within `tol` of the edge.
double perimeterPosition(const ShoreBox& b, Vec2 p, double tol) {
  const double w = b.hi.x - b.lo.x, h = b.hi.y - b.lo.y;
  const std::array<double, 4> gap{std::abs(p.y - b.lo.y), std::abs(p.x - b.hi.x), std::abs(p.y - b.hi.y),
                                  std::abs(p.x - b.lo.x)};
  const auto side = static_cast<std::size_t>(std::min_element(gap.begin(), gap.end()) - gap.begin());
  if (gap[side] > tol) return -1.0;
  const auto clamp = [](double v, double lo, double hi) { return std::min(std::max(v, lo), hi); };
  switch (side) {
    case 0: return clamp(p.x - b.lo.x, 0.0, w);
    case 1: return w + clamp(p.y - b.lo.y, 0.0, h);
    case 2: return w + h + clamp(b.hi.x - p.x, 0.0, w);
    default: return std::fmod(2.0 * w + h + clamp(b.hi.y - p.y, 0.0, h), 2.0 * (w + h));
  }
}

}  // namespace

AssembledShore assembleShoreRings(const std::vector<ShorePiece>& pieces, const ShoreBox& box, bool polygon_on_left,
                                  double edge_tolerance) {
  AssembledShore out;
  std::vector<std::vector<Vec2>> open;
  for (const ShorePiece& piece : pieces) {
    std::vector<Vec2> pts;
    for (const Vec2& p : piece.points)
      if (p.finite() && (pts.empty() || !(p == pts.back()))) pts.push_back(p);
    if (pts.size() < 2) continue;
    if (!polygon_on_left) std::reverse(pts.begin(), pts.end());
    if (pts.front() == pts.back()) {
      pts.pop_back();
      if (pts.size() >= 3) out.rings.push_back(std::move(pts));
      continue;
    }
    open.push_back(std::move(pts));
  }

  // Join at the bins' edges: GMT cuts a shoreline where it leaves a bin and both pieces carry
  // the very same point there.
  std::map<std::pair<double, double>, std::size_t> by_start;
  const auto key = [](Vec2 p) { return std::make_pair(p.x, p.y); };
  for (std::size_t i = 0; i < open.size(); ++i) by_start.emplace(key(open[i].front()), i);
  std::vector<bool> alive(open.size(), true);
  for (std::size_t i = 0; i < open.size(); ++i) {
    if (!alive[i]) continue;
    for (;;) {
      if (open[i].back() == open[i].front()) {  // joined all the way round
        by_start.erase(key(open[i].front()));
        open[i].pop_back();
        if (open[i].size() >= 3) out.rings.push_back(std::move(open[i]));
        alive[i] = false;
        break;
      }
      const auto it = by_start.find(key(open[i].back()));
      if (it == by_start.end() || it->second == i) break;
      const std::size_t j = it->second;
      by_start.erase(it);
      open[i].insert(open[i].end(), open[j].begin() + 1, open[j].end());
      alive[j] = false;
      ++out.joined;
    }
  }

  // Close what is left along the box's edge: leaving the region with the polygon on the left,
  // its outline follows the edge counter-clockwise to the next line that enters.
  struct Line {
    std::size_t index;
    double start, end;  // perimeter positions
  };
  std::vector<Line> lines;
  for (std::size_t i = 0; i < open.size(); ++i) {
    if (!alive[i]) continue;
    const double s = perimeterPosition(box, open[i].front(), edge_tolerance);
    const double e = perimeterPosition(box, open[i].back(), edge_tolerance);
    if (s < 0.0 || e < 0.0) {
      ++out.dropped;
      continue;
    }
    lines.push_back({i, s, e});
  }
  const double w = box.hi.x - box.lo.x, h = box.hi.y - box.lo.y, perimeter = 2.0 * (w + h);
  const std::array<std::pair<double, Vec2>, 4> corners{{{0.0, box.lo},
                                                        {w, {box.hi.x, box.lo.y}},
                                                        {w + h, box.hi},
                                                        {2.0 * w + h, {box.lo.x, box.hi.y}}}};
  const auto ahead = [&](double from, double to) {  // counter-clockwise distance
    const double d = std::fmod(to - from, perimeter);
    return d < 0.0 ? d + perimeter : d;
  };
  std::vector<bool> used(lines.size(), false);
  for (std::size_t first = 0; first < lines.size(); ++first) {
    if (used[first]) continue;
    used[first] = true;
    ShoreRing ring = open[lines[first].index];
    std::size_t cur = first;
    for (std::size_t guard = 0; guard <= lines.size(); ++guard) {
      const double exit = lines[cur].end;
      // The next entry counter-clockwise; the first line itself closes the ring.
      std::size_t next = first;
      double best = ahead(exit, lines[first].start);
      for (std::size_t k = 0; k < lines.size(); ++k)
        if (!used[k] && ahead(exit, lines[k].start) < best) best = ahead(exit, lines[k].start), next = k;
      std::vector<std::pair<double, Vec2>> passed;
      for (const auto& [at, corner] : corners)
        if (const double d = ahead(exit, at); d > 0.0 && d < best) passed.push_back({d, corner});
      std::sort(passed.begin(), passed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
      for (const auto& c : passed) ring.push_back(c.second);
      if (next == first) break;
      used[next] = true;
      const std::vector<Vec2>& line = open[lines[next].index];
      ring.insert(ring.end(), line.begin(), line.end());
      cur = next;
    }
    if (ring.size() >= 3) {
      out.rings.push_back(std::move(ring));
      ++out.closed_on_edge;
    }
  }
  for (ShoreRing& r : out.rings) makeCounterClockwise(r);
  return out;
}

// ---------------------------------------------------------------------------------------------

namespace {

namespace cl = ClipperLib;
constexpr double kUnitsPerMetre = 1000.0;  // Clipper works on integers: millimetres

cl::Path toPath(const ShoreRing& r) {
  cl::Path p;
  p.reserve(r.size());
  for (const Vec2& v : r)
    p.emplace_back(static_cast<cl::cInt>(std::llround(v.x * kUnitsPerMetre)),
                   static_cast<cl::cInt>(std::llround(v.y * kUnitsPerMetre)));
  if (!cl::Orientation(p)) std::reverse(p.begin(), p.end());
  return p;
}

ShoreRing fromPath(const cl::Path& p) {
  ShoreRing r;
  r.reserve(p.size());
  for (const cl::IntPoint& q : p) r.push_back({static_cast<double>(q.X) / kUnitsPerMetre, static_cast<double>(q.Y) / kUnitsPerMetre});
  makeCounterClockwise(r);
  return r;
}

void boundsOf(const cl::Path& p, cl::cInt& lo_x, cl::cInt& lo_y, cl::cInt& hi_x, cl::cInt& hi_y) {
  for (const cl::IntPoint& q : p) lo_x = std::min(lo_x, q.X), hi_x = std::max(hi_x, q.X), lo_y = std::min(lo_y, q.Y), hi_y = std::max(hi_y, q.Y);
}

/// An outer ring with its holes → hole-free strips, cut at the middle of each hole's height.
void cutIntoStrips(const cl::PolyNode& outer, LandPieces& out) {
  cl::cInt lo_x = std::numeric_limits<cl::cInt>::max(), lo_y = lo_x, hi_x = std::numeric_limits<cl::cInt>::min(), hi_y = hi_x;
  boundsOf(outer.Contour, lo_x, lo_y, hi_x, hi_y);
  std::vector<cl::cInt> cuts{lo_y - 1};
  cl::Paths shape{outer.Contour};
  for (const cl::PolyNode* hole : outer.Childs) {
    shape.push_back(hole->Contour);
    cl::cInt hlo_x = std::numeric_limits<cl::cInt>::max(), hlo_y = hlo_x, hhi_x = std::numeric_limits<cl::cInt>::min(), hhi_y = hhi_x;
    boundsOf(hole->Contour, hlo_x, hlo_y, hhi_x, hhi_y);
    cuts.push_back(hlo_y + (hhi_y - hlo_y) / 2);
  }
  cuts.push_back(hi_y + 1);
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  out.lakes_kept += outer.Childs.size();
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const cl::Path strip{{lo_x - 1, cuts[k]}, {hi_x + 1, cuts[k]}, {hi_x + 1, cuts[k + 1]}, {lo_x - 1, cuts[k + 1]}};
    cl::Clipper c;
    c.AddPaths(shape, cl::ptSubject, true);
    c.AddPath(strip, cl::ptClip, true);
    cl::PolyTree pieces;
    c.Execute(cl::ctIntersection, pieces, cl::pftNonZero, cl::pftNonZero);
    // A hole is cut by its own line, so no strip encloses one: every piece is a plain outline.
    for (const cl::PolyNode* piece : pieces.Childs)
      if (piece->Contour.size() >= 3) out.polygons.push_back(fromPath(piece->Contour));
  }
}

void collect(const cl::PolyNode& node, LandPieces& out) {
  for (const cl::PolyNode* child : node.Childs) {
    if (child->IsHole()) {
      collect(*child, out);  // islands inside a lake
      continue;
    }
    if (child->Childs.empty()) out.polygons.push_back(fromPath(child->Contour));
    else cutIntoStrips(*child, out);
    for (const cl::PolyNode* hole : child->Childs) collect(*hole, out);
  }
}

}  // namespace

LandPieces landWithLakes(const std::vector<std::vector<ShoreRing>>& rings_by_level) {
  LandPieces out;
  if (rings_by_level.empty()) return out;
  cl::Paths land;
  for (const ShoreRing& r : rings_by_level[0])
    if (r.size() >= 3) land.push_back(toPath(r));
  // Level by level: an even level (lake, pond) is taken out, an odd one (island) put back.
  for (std::size_t k = 1; k < rings_by_level.size(); ++k) {
    cl::Paths level;
    for (const ShoreRing& r : rings_by_level[k])
      if (r.size() >= 3) level.push_back(toPath(r));
    if (level.empty()) continue;
    cl::Clipper c;
    c.AddPaths(land, cl::ptSubject, true);
    c.AddPaths(level, cl::ptClip, true);
    cl::Paths next;
    c.Execute(k % 2 == 1 ? cl::ctDifference : cl::ctUnion, next, cl::pftNonZero, cl::pftNonZero);
    land = std::move(next);
  }
  cl::Clipper c;
  c.AddPaths(land, cl::ptSubject, true);
  cl::PolyTree tree;
  c.Execute(cl::ctUnion, tree, cl::pftNonZero, cl::pftNonZero);
  collect(tree, out);
  return out;
}

}  // namespace usvplan
