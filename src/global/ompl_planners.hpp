#pragma once
// Internal: a look at the objective and motion validator the ompl-* planners hand to OMPL,
// through OMPL's own interface (tests check the asymmetry and the heuristic's admissibility
// without OMPL's headers, which stay private to the library).
#include "usvplan/core/vec2.hpp"
#include "usvplan/scenario/scenario.hpp"

namespace usvplan::detail {

struct OmplObjectiveProbe {
  double motion_cost{0};  ///< OptimizationObjective::motionCost(a, b), s
  double heuristic{0};    ///< motionCostHeuristic(a, b), s
  bool symmetric{true};   ///< isSymmetric()
  bool motion_valid{false};  ///< the MotionValidator's verdict on a -> b
  bool state_valid{false};   ///< the StateValidityChecker's verdict on b
};

/// Builds the ompl-* planners' problem on `s` and evaluates it on the leg a -> b.
OmplObjectiveProbe probeOmplObjective(const Scenario& s, Vec2 a, Vec2 b, double t0 = 0.0);

}  // namespace usvplan::detail
