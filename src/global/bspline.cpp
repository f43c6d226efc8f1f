#include "bspline.hpp"

#include <algorithm>
#include <cmath>

namespace usvplan::detail {

namespace {

/// Clamped uniform knot vector for m control points of degree p: p+1 zeros, 1 .. m-p-1, p+1 times m-p.
std::vector<double> clampedKnots(int m, int p) {
  std::vector<double> u;
  for (int i = 0; i <= p; ++i) u.push_back(0.0);
  for (int i = 1; i < m - p; ++i) u.push_back(i);
  for (int i = 0; i <= p; ++i) u.push_back(m - p);
  return u;
}

/// De Boor's algorithm in knot span k (parameter u in [k, k+1]).
Vec2 deBoor(const std::vector<Vec2>& ctrl, const std::vector<double>& knots, int p, int k, double u) {
  const int s = k + p;  // knots[s] <= u < knots[s+1]
  Vec2 d[4];
  for (int j = 0; j <= p; ++j) d[j] = ctrl[static_cast<std::size_t>(j + s - p)];
  for (int r = 1; r <= p; ++r)
    for (int j = p; j >= r; --j) {
      const double lo = knots[static_cast<std::size_t>(j + s - p)];
      const double hi = knots[static_cast<std::size_t>(j + 1 + s - r)];
      const double a = hi > lo ? (u - lo) / (hi - lo) : 0.0;
      d[j] = d[j - 1] * (1.0 - a) + d[j] * a;
    }
  return d[p];
}

}  // namespace

SplineSamples sampleClampedBSpline(const std::vector<Vec2>& ctrl, double spacing) {
  SplineSamples out;
  const int m = static_cast<int>(ctrl.size());
  if (m == 0) return out;
  if (m == 1) {
    out.points = ctrl;
    return out;
  }
  const int p = std::min(3, m - 1);
  const std::vector<double> knots = clampedKnots(m, p);
  const int spans = m - p;
  out.spans = spans;
  auto add = [&](Vec2 q, double u) {
    if (!out.points.empty() && out.points.back() == q) return;  // repeated control points can repeat samples
    out.points.push_back(q);
    out.param.push_back(u);
  };
  for (int k = 0; k < spans; ++k) {
    // Equal arc-length steps: the parametric speed varies along a span (it vanishes at a
    // repeated control point), so the parameter is found from a 64-chord arc-length table.
    constexpr int kTable = 64;
    double table_u[kTable + 1], table_s[kTable + 1];
    Vec2 prev = deBoor(ctrl, knots, p, k, k);
    table_u[0] = k;
    table_s[0] = 0.0;
    for (int i = 1; i <= kTable; ++i) {
      table_u[i] = k + static_cast<double>(i) / kTable;
      const Vec2 q = deBoor(ctrl, knots, p, k, table_u[i]);
      table_s[i] = table_s[i - 1] + distance(prev, q);
      prev = q;
    }
    const double arc = table_s[kTable];
    const int n = std::max(1, static_cast<int>(std::ceil(arc / spacing)));
    int j = 0;
    for (int i = 0; i < n; ++i) {
      const double target = arc * i / n;
      while (j < kTable - 1 && table_s[j + 1] < target) ++j;
      const double ds = table_s[j + 1] - table_s[j];
      const double u = i == 0 ? k : table_u[j] + (table_u[j + 1] - table_u[j]) * (ds > 0.0 ? (target - table_s[j]) / ds : 0.0);
      add(k == 0 && i == 0 ? ctrl.front() : deBoor(ctrl, knots, p, k, u), u);
    }
  }
  add(ctrl.back(), spans);
  return out;
}

std::pair<int, int> SplineSamples::chordSpans(std::size_t k) const {
  const int lo = std::clamp(static_cast<int>(std::floor(param[k])), 0, spans - 1);
  const int hi = std::clamp(static_cast<int>(std::ceil(param[k + 1])) - 1, lo, spans - 1);
  return {lo, hi};
}

SmoothedRoute smoothWithBSpline(const std::vector<Vec2>& route, const ObstacleMap& map, double spacing) {
  SmoothedRoute out;
  const std::size_t n = route.size();
  if (n < 3) {
    out.path = route;
    return out;
  }
  std::vector<int> mult(n, 1);
  for (;;) {
    std::vector<Vec2> ctrl;
    std::vector<std::size_t> owner;  // which route vertex each control point repeats
    for (std::size_t i = 0; i < n; ++i)
      for (int r = 0; r < mult[i]; ++r) {
        ctrl.push_back(route[i]);
        owner.push_back(i);
      }
    const SplineSamples samples = sampleClampedBSpline(ctrl, spacing);
    const int p = std::min(3, static_cast<int>(ctrl.size()) - 1);
    std::vector<char> raise(n, 0);
    bool collided = false;
    for (std::size_t k = 0; k + 1 < samples.points.size(); ++k) {
      if (map.segmentFree(samples.points[k], samples.points[k + 1])) continue;
      collided = true;
      const auto [lo, hi] = samples.chordSpans(k);
      for (int j = lo; j <= hi + p; ++j) raise[owner[static_cast<std::size_t>(j)]] = 1;
    }
    if (!collided) {
      out.path = samples.points;
      for (int mlt : mult) out.repeated_points += mlt > 1 ? 1 : 0;
      return out;
    }
    bool changed = false;
    for (std::size_t i = 0; i < n; ++i)
      if (raise[i] && mult[i] < 3) {
        ++mult[i];
        changed = true;
      }
    if (!changed) {  // only rounding can get here: the curve already runs on the polyline
      out.path = route;
      out.fell_back = true;
      return out;
    }
    ++out.refits;
  }
}

}  // namespace usvplan::detail
