#include "usvplan/cost/sailing_time.hpp"

#include <cmath>

namespace usvplan {

double groundSpeedAlong(Vec2 c, Vec2 dir, double speed) {
  const double along = c.dot(dir);
  const double cross = c.cross(dir);  // = -(c · n) for n = dir.perp(); only its square matters
  const double rem = speed * speed - cross * cross;
  if (rem <= 0.0) return 0.0;
  const double s = along + std::sqrt(rem);
  return s > 0.0 ? s : 0.0;
}

double crabHeading(Vec2 c, Vec2 dir, double speed) {
  // Water-relative velocity w = s·dir - c with |w| = V; its angle is the heading.
  const double s = groundSpeedAlong(c, dir, speed);
  const Vec2 w = dir * s - c;
  return w.squaredNorm() > 0.0 ? w.angle() : dir.angle();
}

double legTime(const CurrentField& field, Vec2 a, Vec2 b, double speed, double t0, double max_sublen) {
  const Vec2 d = b - a;
  const double len = d.norm();
  if (len == 0.0) return 0.0;
  const Vec2 dir = d / len;
  const double step = max_sublen > 0.0 ? max_sublen : field.integrationStep();
  const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
  const double h = len / n;
  double t = t0;
  for (int i = 0; i < n; ++i) {
    const Vec2 mid = a + dir * (h * (i + 0.5));
    const double s = groundSpeedAlong(field.at(mid, t), dir, speed);
    if (s <= 0.0) return kInfinity;
    t += h / s;
  }
  return t - t0;
}

double pathLength(const std::vector<Vec2>& path) {
  double l = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) l += distance(path[i - 1], path[i]);
  return l;
}

double pathTime(const CurrentField& field, const std::vector<Vec2>& path, double speed, double t0, double max_sublen) {
  double t = t0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const double dt = legTime(field, path[i - 1], path[i], speed, t, max_sublen);
    if (!std::isfinite(dt)) return kInfinity;
    t += dt;
  }
  return t - t0;
}

}  // namespace usvplan
