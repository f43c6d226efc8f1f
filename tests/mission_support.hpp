#pragma once
// Instances and independent references for the mission-order and fleet tests: seeded random
// matrices (uniform asymmetric, and "geometric": points in a 10 km square sailed at 2 m/s in a
// uniform current, crabbing to hold the track), and a cost evaluation written apart from the
// library's.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "usvplan/core/rng.hpp"
#include "usvplan/mission/allocation.hpp"
#include "usvplan/mission/order.hpp"

namespace usvplan::mission_test {

using mission::EndMode;
using mission::OrderProblem;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr EndMode kEndModes[] = {EndMode::Goal, EndMode::ReturnToStart, EndMode::FreeEnd};

inline int pointsFor(int k, EndMode end) { return k + (end == EndMode::Goal ? 2 : 1); }

/// Uniform times in [10, 1000] s; each off-diagonal entry +inf with probability p_inf.
inline std::vector<std::vector<double>> randomTimes(Rng& rng, int n, double p_inf = 0.0) {
  std::vector<std::vector<double>> t(static_cast<std::size_t>(n), std::vector<double>(static_cast<std::size_t>(n), 0.0));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (i != j) {
        const double x = rng.uniform(10.0, 1000.0);
        t[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = rng.chance(p_inf) ? kInf : x;
      }
  return t;
}

struct Point {
  double x = 0.0, y = 0.0;
};

inline Point randomPoint(Rng& rng) { return {rng.uniform(0.0, 10000.0), rng.uniform(0.0, 10000.0)}; }

/// Times (s) between the points at `speed` m/s through the water in a uniform current (cx, cy)
/// m/s, crabbing to hold the straight track (usvplan's eq. 6 with a constant current).
inline std::vector<std::vector<double>> timesBetween(const std::vector<Point>& pts, double speed, double cx, double cy) {
  const std::size_t n = pts.size();
  std::vector<std::vector<double>> t(n, std::vector<double>(n, 0.0));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j) continue;
      const double dx = pts[j].x - pts[i].x, dy = pts[j].y - pts[i].y;
      const double d = std::hypot(dx, dy);
      const double along = (cx * dx + cy * dy) / d, across = (cx * dy - cy * dx) / d;
      t[i][j] = d / (along + std::sqrt(speed * speed - across * across));
    }
  return t;
}

/// Points in a 10 km square sailed at `speed` m/s in a random uniform current under 0.8 m/s.
inline std::vector<std::vector<double>> geometricTimes(Rng& rng, int n, double speed = 2.0) {
  std::vector<Point> pts(static_cast<std::size_t>(n));
  for (Point& p : pts) p = randomPoint(rng);
  const double cx = rng.uniform(-0.8, 0.8), cy = rng.uniform(-0.8, 0.8);
  return timesBetween(pts, speed, cx, cy);
}

/// A fleet sharing k targets in one 10 km square and one current: vessel v has its own start
/// (and goal with EndMode::Goal), ends[v % ends.size()], and a speed in [1.5, 3] m/s.
inline mission::FleetProblem geometricFleet(Rng& rng, int m, int k, mission::FleetObjective objective,
                                            const std::vector<EndMode>& ends, double dwell) {
  std::vector<Point> targets(static_cast<std::size_t>(k));
  for (Point& p : targets) p = randomPoint(rng);
  const double cx = rng.uniform(-0.8, 0.8), cy = rng.uniform(-0.8, 0.8);
  mission::FleetProblem f;
  f.objective = objective;
  for (int v = 0; v < m; ++v) {
    OrderProblem p;
    p.end = ends[static_cast<std::size_t>(v) % ends.size()];
    std::vector<Point> pts{randomPoint(rng)};
    pts.insert(pts.end(), targets.begin(), targets.end());
    if (p.end == EndMode::Goal) pts.push_back(randomPoint(rng));
    p.times = timesBetween(pts, rng.uniform(1.5, 3.0), cx, cy);
    p.dwell.assign(static_cast<std::size_t>(k), dwell);
    f.vessels.push_back(std::move(p));
  }
  return f;
}

inline std::vector<double> randomDwell(Rng& rng, int k) {
  std::vector<double> d(static_cast<std::size_t>(k));
  for (double& x : d) x = rng.uniform(0.0, 300.0);
  return d;
}

/// Legs + dwells, written without the library.
inline double referenceCost(const OrderProblem& p, const std::vector<int>& order) {
  const int k = p.targets();
  double sum = 0.0;
  int at = 0;
  for (const int t : order) {
    sum += p.times[static_cast<std::size_t>(at)][static_cast<std::size_t>(t)];
    if (!p.dwell.empty()) sum += p.dwell[static_cast<std::size_t>(t - 1)];
    at = t;
  }
  if (p.end == EndMode::Goal) sum += p.times[static_cast<std::size_t>(at)][static_cast<std::size_t>(k + 1)];
  if (p.end == EndMode::ReturnToStart && at != 0) sum += p.times[static_cast<std::size_t>(at)][0];
  return sum;
}

/// The least referenceCost over every order of `targets` (all permutations).
inline double bruteForceCost(const OrderProblem& p, std::vector<int> targets) {
  std::sort(targets.begin(), targets.end());
  double best = kInf;
  do best = std::min(best, referenceCost(p, targets));
  while (std::next_permutation(targets.begin(), targets.end()));
  return best;
}

inline std::vector<int> allTargets(int k) {
  std::vector<int> t(static_cast<std::size_t>(k));
  for (int i = 0; i < k; ++i) t[static_cast<std::size_t>(i)] = i + 1;
  return t;
}

inline bool isPermutationOfTargets(std::vector<int> order, int k) {
  std::sort(order.begin(), order.end());
  return order == allTargets(k);
}

}  // namespace usvplan::mission_test
