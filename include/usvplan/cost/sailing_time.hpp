#pragma once
// Path length (eq. 4) and sailing time (eq. 6) in a current.
//
// Reading of eq. 6 (docs/paper-notes.md): the vessel crabs to hold the straight track between
// two nodes. With unit track t, its normal n, current c and still-water speed V the speed over
// ground is s = c·t + sqrt(V^2 - (c·n)^2); the leg is infeasible (+inf) where V^2 <= (c·n)^2
// or s <= 0. A leg is integrated as sub-legs of at most `max_sublen` m (by default the field's
// integrationStep(): 2 m for eddies, 1/8 cell for a gridded file), each timed with the
// current at its midpoint (midpoint rule, error O(h^2)); in a time-varying field the clock
// advances along the leg. The cost is asymmetric: time(a -> b) != time(b -> a).
#include <limits>
#include <vector>

#include "usvplan/core/vec2.hpp"
#include "usvplan/env/current.hpp"

namespace usvplan {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kDefaultSublegLength = CurrentField::kDefaultIntegrationStep;  ///< m
/// max_sublen = kFieldStep: the field's own CurrentField::integrationStep().
constexpr double kFieldStep = 0.0;

/// Speed over ground along unit direction `dir` when crabbing against current c; <= 0 or NaN-free
/// -inf-free: returns 0 when the direction cannot be held (infeasible).
double groundSpeedAlong(Vec2 c, Vec2 dir, double speed);
/// Heading (rad) the vessel must steer to hold track `dir` in current c (crab angle included).
double crabHeading(Vec2 c, Vec2 dir, double speed);

/// Sailing time of the leg a -> b starting at time t0; +inf when infeasible.
double legTime(const CurrentField& field, Vec2 a, Vec2 b, double speed, double t0 = 0.0,
               double max_sublen = kFieldStep);

/// Eq. 4.
double pathLength(const std::vector<Vec2>& path);
/// Eq. 6 along a polyline, the clock running from t0; +inf when any leg is infeasible.
double pathTime(const CurrentField& field, const std::vector<Vec2>& path, double speed, double t0 = 0.0,
                double max_sublen = kFieldStep);

}  // namespace usvplan
