#pragma once
// Fleet allocation: m vessels share k targets; every target goes to exactly one vessel, each
// vessel visits its own in its own order (docs/missions.md, "Sharing targets among a fleet").
//
// Each vessel is an OrderProblem over [its start, the k shared targets, its own end]: its own
// matrix (its speed and start), its end mode and dwells. A vessel given no target sails start ->
// goal (EndMode::Goal) or stays put (cost 0). Times are seconds. Objectives: the makespan (the
// latest vessel's time; ties broken by the least total) or the total (sum over vessels).
//
// Methods:
//  - exact (k <= FleetOptions::exact_limit): per vessel a Held–Karp table (Held & Karp 1962)
//    best[v][S] over every target subset S, then a DP over vessels F_v(S) = min over submasks
//    A of S of combine(F_{v-1}(S \ A), best[v][A]), combine = max or +: O(m 3^k);
//  - beyond: regret-2 insertion across vessels, then inter-vessel relocate and swap moves and
//    intra-vessel Or-opt / 2-opt / 3-opt (or Held–Karp on short routes), with seeded kicks;
//  - a lower bound: total >= the assignment relaxation and the Lagrangian arborescence bound on
//    the graph of all vessels' starts, targets and ends (target -> target arcs at the cheapest
//    vessel's time); makespan >= max(total bound / m, each vessel's start -> end shortest time,
//    each target's cheapest lone visit: min over vessels of shortest(start -> t) + dwell +
//    shortest(t -> end)).
#include <cstdint>
#include <string>
#include <vector>

#include "usvplan/mission/order.hpp"

namespace usvplan::mission {

enum class FleetObjective {
  Makespan,  ///< minimise the latest vessel's time, then the total
  Total,     ///< minimise the sum of the vessels' times
};

struct FleetProblem {
  /// One problem per vessel, each with the same number of targets k (target t is the same
  /// target in every vessel's matrix).
  std::vector<OrderProblem> vessels;
  FleetObjective objective = FleetObjective::Makespan;
};

struct FleetOptions : SearchBudget {
  /// The subset DP for k <= exact_limit = 14: 3 vessels x 14 targets take ~40 ms (3^14 submask
  /// pairs per vessel), and each target more triples that (3 x 16: ~0.3 s); at most
  /// kMaxFleetExactTargets. A kick moves 1..k/3 random targets to other vessels, then improves.
  FleetOptions() : SearchBudget{.exact_limit = 14, .kicks = 300} {}
  /// Routes of at most this many targets are costed and re-ordered by Held–Karp during the
  /// search (memoised per target set); longer ones by Or-opt / 2-opt / 3-opt.
  int route_exact_limit = 7;
};
constexpr int kMaxFleetExactTargets = 16;

struct VesselPlan {
  std::vector<int> order;  ///< targets (1..k) this vessel visits, in order
  double time = 0.0;       ///< s: legs + dwells (start -> goal directly when order is empty)
};

struct FleetResult {
  SolveStatus status = SolveStatus::Solved;
  std::vector<VesselPlan> vessels;  ///< one per vessel (empty unless Solved)
  double makespan = 0.0;            ///< s: max of the vessels' times
  double total = 0.0;               ///< s: sum of the vessels' times
  double lower_bound = 0.0;         ///< s: on the objective (makespan or total)
  bool proven_optimal = false;
  SolveMethod method = SolveMethod::SubsetDp;
  std::string message;
  double cpu_seconds = 0.0;
  FleetObjective objective = FleetObjective::Makespan;

  double objectiveValue() const { return objective == FleetObjective::Makespan ? makespan : total; }
  /// (objective - lower_bound) / lower_bound; 0 when they are equal.
  double gap() const;
};

/// Validates every vessel's problem (InputError, key `vessels[v]...`) and allocates.
FleetResult allocateTargets(const FleetProblem& problem, const FleetOptions& options = {});

}  // namespace usvplan::mission
