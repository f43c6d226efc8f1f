#pragma once
// A scenario's mission as a voyage (docs/missions.md): the order of its targets, chosen on a
// matrix of sailing times from one time-aware search per point (global/sailing_times.hpp) and
// solved by mission/order.hpp, then every leg planned by a global planner with the clock
// running (each leg departs at the previous arrival plus the dwell).
#include <string>
#include <vector>

#include "usvplan/core/rng.hpp"
#include "usvplan/global/planner.hpp"
#include "usvplan/mission/mission_params.hpp"
#include "usvplan/scenario/scenario.hpp"

namespace usvplan {

/// A point of the voyage: the start, a target, or the end (the goal, or the start again).
struct VoyagePoint {
  std::string name;  ///< "start", the target's name, "goal"
  Vec2 position;
  double tolerance{0};  ///< m (the start's: 0)
  double dwell{0};      ///< s
};

/// The points in the order solver's numbering: 0 = the start, 1..k = the targets as listed,
/// and k+1 = the goal unless the mission returns to the start or ends at its last target.
std::vector<VoyagePoint> missionPoints(const Scenario& scenario);

/// The matrix `order: optimise` is solved on: from the start and from every target (one
/// lattice search each, shared out over the cores) the sailing time to every point of
/// missionPoints(scenario), departing at t0; the goal's row is +inf off the diagonal. `cpu`
/// gets the searches' CPU seconds added. The fleet builds one per vessel (mission/fleet.hpp).
std::vector<std::vector<double>> missionMatrix(const Scenario& scenario, double t0, double& cpu);

struct MissionOrder {
  std::vector<std::size_t> order;  ///< indices into scenario.mission->targets, in visiting order
  bool optimised{false};           ///< `order: optimise` (else the listed order)
  double estimate{0};      ///< s: the order's time on the lattice matrix, legs + dwells (re-timed with the clock)
  double lower_bound{0};   ///< s: no order does better on the matrix (NaN for `order: given`)
  bool proven_optimal{false};
  std::string method;      ///< "given", "Held-Karp", "local search", ... (+ "re-timed" in a time-varying field)
  int solves{0};           ///< orders solved (more than one when re-timed with the clock)
  double matrix_cpu{0}, order_cpu{0};  ///< CPU s: building the matrix rows; solving the order
  std::vector<std::vector<double>> matrix;  ///< s: the matrix at the departure times used last
};

/// The order of the scenario's mission, departing the start at t0. InputError for a scenario
/// without a mission; a mission no order can sail comes back with estimate +inf and a method
/// saying why.
MissionOrder chooseMissionOrder(const Scenario& scenario, double t0 = 0.0);

struct MissionLeg {
  std::size_t from{0}, to{0};  ///< voyage points (missionPoints numbering)
  PlanResult plan;
  double depart{0}, arrive{0};  ///< s, clock
};

struct MissionPlan {
  MissionOrder order;
  std::vector<VoyagePoint> points;
  std::vector<MissionLeg> legs;  ///< in sailing order
  /// The whole voyage as one plan: path = the legs joined, sailing_time = the legs' (dwells
  /// excluded), iterations summed; feasible when every leg is.
  PlanResult voyage;
  double total_time{0};  ///< s: arrival at the end minus t0, dwells included
};

/// Chooses the order and plans every leg with `planner` (request: the voyage's, for its
/// budget, horizon and t0).
MissionPlan planMission(const Scenario& scenario, GlobalPlanner& planner, const PlanRequest& request, Rng& rng);

}  // namespace usvplan
