#pragma once
// Line-of-sight guidance on a route, and the simulator's test of a blocked track: shared by the
// simulator (sim/simulator.cpp) and the live loop (live/voyage_loop.hpp), so both follow a
// route and decide to replan in exactly the same way.
#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

#include "usvplan/core/vec2.hpp"
#include "usvplan/env/obstacles.hpp"
#include "usvplan/scenario/scenario.hpp"

namespace usvplan {

/// Line-of-sight guidance on a polyline: tracks which leg the vessel is on (searching only a
/// few legs ahead, so a path that doubles back cannot capture it) and puts the aim point
/// `lookahead` metres of path ahead of the vessel's projection on that leg.
class LineOfSight {
 public:
  static constexpr std::size_t kSearchLegs = 3;

  LineOfSight(std::vector<Vec2> path, double lookahead) : path_(std::move(path)), lookahead_(lookahead) {}

  void update(Vec2 p) {
    if (path_.size() < 2) return;
    const std::size_t last_leg = path_.size() - 2;
    double best = std::numeric_limits<double>::infinity();
    std::size_t best_leg = leg_;
    for (std::size_t j = leg_; j <= std::min(leg_ + kSearchLegs, last_leg); ++j) {
      const double d = pointSegmentDistance(p, path_[j], path_[j + 1]);
      if (d < best) {
        best = d;
        best_leg = j;
      }
    }
    leg_ = best_leg;
  }

  /// Aim point: `lookahead` m of path beyond the projection of p on the current leg.
  Vec2 aim(Vec2 p) const {
    if (path_.size() < 2) return path_.empty() ? p : path_.front();
    const Vec2 a = path_[leg_], b = path_[leg_ + 1];
    const Vec2 ab = b - a;
    const double l2 = ab.squaredNorm();
    const double f = l2 > 0.0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 1.0;
    Vec2 from = a + ab * f;
    double left = lookahead_;
    for (std::size_t j = leg_ + 1; j < path_.size(); ++j) {
      const double d = distance(from, path_[j]);
      if (d >= left) return from + (path_[j] - from) * (left / d);
      left -= d;
      from = path_[j];
    }
    return path_.back();
  }

  /// Index of the next path vertex ahead of the vessel.
  std::size_t nextVertex() const { return std::min(leg_ + 1, path_.empty() ? 0 : path_.size() - 1); }
  const std::vector<Vec2>& path() const { return path_; }

 private:
  std::vector<Vec2> path_;
  double lookahead_;
  std::size_t leg_{0};
};

/// The outlines that "block" the track ahead: the islands scaled by half the eq. 2 margin,
/// 1 + (inflation - 1)/2. Planned paths may hug the inflated outline and line-of-sight guidance
/// cuts their corners by a metre or two, which alone would "block" them against the full
/// inflated outline and trigger a pointless replan; crossing the inner half of the margin is a
/// real departure from safe water.
inline ObstacleMap blockingOutlines(const Scenario& s) {
  return s.inflation > 1.0 ? s.islands.inflated(1.0 + 0.5 * (s.inflation - 1.0)) : s.islands;
}

/// The track the vessel is about to sail: from where it is to the next vertex, then the leg
/// after. Blocked when either crosses a blocking outline.
inline bool trackAheadBlocked(const ObstacleMap& blocking, const LineOfSight& los, Vec2 p) {
  const auto& path = los.path();
  const std::size_t k = los.nextVertex();
  if (k >= path.size()) return false;
  if (!blocking.segmentFree(p, path[k])) return true;
  return k + 1 < path.size() && !blocking.segmentFree(path[k], path[k + 1]);
}

/// The planned path, ending on the goal itself (planners stop within the tolerance; the last
/// leg this adds is at most that long, and the run ends on entering the tolerance anyway).
inline std::vector<Vec2> trackedPath(std::vector<Vec2> path, Vec2 goal) {
  if (path.empty() || distance(path.back(), goal) > 1e-9) path.push_back(goal);
  return path;
}

}  // namespace usvplan
