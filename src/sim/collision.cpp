#include "usvplan/sim/collision.hpp"

#include <algorithm>
#include <cmath>

namespace usvplan {

Approach closestApproach(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1) {
  const Vec2 d0 = a0 - b0;
  const Vec2 dv = (a1 - a0) - (b1 - b0);
  const double vv = dv.squaredNorm();
  const double f = vv > 0.0 ? std::clamp(-d0.dot(dv) / vv, 0.0, 1.0) : 0.0;
  return {f, (d0 + dv * f).norm()};
}

std::optional<StepInterval> discContact(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1, double radius_sum) {
  // |d0 + f·dv|^2 <= R^2  <=>  A f^2 + 2 B f + C <= 0.
  const Vec2 d0 = a0 - b0;
  const Vec2 dv = (a1 - a0) - (b1 - b0);
  const double A = dv.squaredNorm(), B = d0.dot(dv), C = d0.squaredNorm() - radius_sum * radius_sum;
  if (A == 0.0) {  // no relative motion
    if (C <= 0.0) return StepInterval{0.0, 1.0};
    return std::nullopt;
  }
  const double disc = B * B - A * C;
  if (disc < 0.0) return std::nullopt;
  const double s = std::sqrt(disc);
  // Numerically stable roots (no cancellation between -B and s).
  const double q = -(B + std::copysign(s, B));
  double f1 = q / A, f2 = q != 0.0 ? C / q : f1;
  if (f1 > f2) std::swap(f1, f2);
  if (C <= 0.0) f1 = std::min(f1, 0.0);  // already overlapping at the start
  if (f2 < 0.0 || f1 > 1.0) return std::nullopt;
  return StepInterval{std::max(f1, 0.0), std::min(f2, 1.0)};
}

std::vector<IslandContact> islandContacts(const ObstacleMap& islands, Vec2 a, Vec2 b, double radius) {
  std::vector<IslandContact> out;
  for (const int idx : islands.within(a, b, radius)) {
    const ObstacleMap one({islands.polygons()[static_cast<std::size_t>(idx)]});
    IslandContact c;
    c.island = idx;
    if (one.clearance(a) <= radius) {
      c.when.enter = 0.0;
    } else {  // the clearance of the prefix [a, a + f(b - a)] only falls as f grows: bisect
      double lo = 0.0, hi = 1.0;
      while (hi - lo > 1e-6) {
        const double mid = 0.5 * (lo + hi);
        (one.segmentClearance(a, a + (b - a) * mid) <= radius ? hi : lo) = mid;
      }
      c.when.enter = hi;
    }
    c.when.exit = one.clearance(b) <= radius ? 1.0 : c.when.enter;
    out.push_back(c);
  }
  return out;
}

bool ContactLatch::update(const std::optional<StepInterval>& contact) {
  if (!contact) {
    in_contact_ = false;
    return false;
  }
  // Continuing contact: in contact at the end of the last step and at the start of this one.
  const bool continuing = in_contact_ && contact->enter <= 0.0;
  in_contact_ = contact->exit >= 1.0;
  return !continuing;
}

}  // namespace usvplan
