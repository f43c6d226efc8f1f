#pragma once
// The global planner interface (data-first, as MRPT's PlannerInput/PlannerOutput): a request
// and a result that the CLI, the benchmarks and the Python module share. Planners know the
// world only through the scenario's CurrentField and inflated ObstacleMap.
//
// As OMPL's Planner::solve runs checkValidity() before any planner code, GlobalPlanner::plan()
// validates the request once (one set of rules for every planner), settles what no search is
// needed for (a start or goal off the map or inside an island), times the planner's own
// solve() and recomputes the figures: a planner implements only its search.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "usvplan/core/parameters.hpp"
#include "usvplan/core/registry.hpp"
#include "usvplan/core/rng.hpp"
#include "usvplan/core/timer.hpp"
#include "usvplan/core/vec2.hpp"
#include "usvplan/scenario/scenario.hpp"

namespace usvplan {

/// Any-time budget. With several limits the first reached ends the search; the best path so
/// far is returned. A default-constructed budget means "the planner's documented default".
/// Tree and lattice planners stop at this many nodes when the budget sets no max_nodes: a
/// memory bound (~100 B a node) for a huge --iterations without --time-limit.
inline constexpr std::size_t kDefaultMaxNodes = 2'000'000;

struct PlanBudget {
  std::optional<std::uint64_t> iterations;  ///< iterations / expansions (> 0)
  std::optional<double> time_limit;         ///< s of CPU time (> 0)
  std::optional<std::size_t> max_nodes;     ///< tree / open-set size cap (memory bound); default kDefaultMaxNodes for tree planners
};

struct PlanRequest {
  const Scenario* scenario{nullptr};
  Vec2 start;
  Vec2 goal;
  double goal_tolerance{10};
  double t0{0};  ///< clock at the start (replanning mid-run in a time-varying current)
  /// s: how long the voyage may last, from t = 0. Planners that bound a time-varying current
  /// (for an admissible heuristic) sample it up to here. A simulated voyage gives its time
  /// limit (voyagePlanRequest in sim/simulator.hpp); 600 s is the simulation's default limit.
  double horizon{600};
  PlanBudget budget;
  bool record_tree{false};  ///< keep tree edges for pictures
  /// Replanning: a path from near `start` towards the goal (the rest of the previous plan). A
  /// planner whose traits().warm_starts is true seeds its search with it, joined leg by leg
  /// from start while each leg is free and sailable, so it refines the old route instead of
  /// rediscovering it; the others ignore it.
  std::vector<Vec2> warm_start;

  static PlanRequest fromScenario(const Scenario& s) {
    PlanRequest r;
    r.scenario = &s;
    r.start = s.start.position;
    r.goal = s.goal.position;
    r.goal_tolerance = s.goal.tolerance;
    return r;
  }
};

struct PlanResult {
  std::string planner;
  bool feasible{false};
  std::vector<Vec2> path;  ///< start ... goal (last point within goal tolerance)
  double path_length{0};   ///< eq. 4, m
  double sailing_time{0};  ///< eq. 6, s (+inf when infeasible; JSON writes null)
  double compute_time{0};  ///< CPU s
  std::uint64_t iterations{0};
  std::size_t tree_size{0};
  std::string message;     ///< why infeasible, or notes (e.g. "time limit reached")
  std::vector<std::pair<Vec2, Vec2>> tree;  ///< edges, only when record_tree
  /// Planner-specific figures (e.g. reference: "time_at_h2", "discretisation_error").
  std::vector<std::pair<std::string, double>> extra;
};

/// What the tools ask of a planner instead of keeping lists of names.
struct GlobalPlannerTraits {
  bool deterministic{false};  ///< makes no random choice: every seed gives the same plan
  bool grid_based{false};     ///< searches a lattice; its budget counts expansions, unbounded by default
  bool warm_starts{false};    ///< refines PlanRequest::warm_start (replans get replan_iterations)
  bool reference{false};      ///< the near-optimal solver other planners' gaps are measured against
  bool peer{false};           ///< another library's planner, run for comparison (OMPL)
  /// A goal inside an inflated outline is still plannable: the search ends in the first free
  /// cell within the goal tolerance (the lattice planners). Others refuse such a goal.
  bool goal_in_outline_ok{false};
};

class GlobalPlanner {
 public:
  virtual ~GlobalPlanner() = default;
  virtual std::string name() const = 0;
  virtual GlobalPlannerTraits traits() const { return {}; }

  /// Plans from request.start to request.goal: validates the request (InputError for a
  /// malformed one: validatePlanRequest), returns an infeasible result with a message when
  /// the start or goal is off the map or inside an island (endpointProblem), else runs
  /// solve() on the clock. Never throws for an infeasible problem. The path's figures are
  /// recomputed (eq. 4, eq. 6: finalizePlanResult) and compute_time set, for every planner alike.
  PlanResult plan(const PlanRequest& request, Rng& rng);

 protected:
  /// The planner's own search on a valid request whose start and goal can be planned for.
  /// `clock` runs from the start of plan() (for budget.time_limit).
  virtual PlanResult solve(const PlanRequest& request, Rng& rng, const Stopwatch& clock) = 0;
};

/// Throws InputError for a malformed request: no scenario or current, a non-finite start,
/// goal, t0 or warm-start point, a negative or non-finite tolerance, a vessel speed <= 0, a
/// time limit <= 0 or an iteration budget of 0.
void validatePlanRequest(const PlanRequest& request);
/// Why the request's start or goal cannot be planned for (outside the bounds; inside an
/// inflated island, for the goal unless goal_in_outline_ok), or "" when they can.
std::string endpointProblem(const PlanRequest& request, bool goal_in_outline_ok);

/// Fills path_length and sailing_time from the path (eq. 4, eq. 6); used by every planner so
/// that the reported figures are one recomputation, the same for all.
void finalizePlanResult(PlanResult& result, const PlanRequest& request);

// ---------------------------------------------------------------------------------------------
// The registry (`--planner NAME`)

struct GlobalPlannerEntry {
  std::string name;
  std::string summary;  ///< one line for help texts
  /// The parameter groups the planner reads (what `usvplan params` lists under it).
  std::vector<const ParamGroup*> params;
  std::function<std::unique_ptr<GlobalPlanner>(const ParamValues&)> make;
  /// The planner's traits (asked of a planner built with the defaults, once).
  GlobalPlannerTraits traits() const;
};

/// Every global planner: the built-in ones (src/global/registry.cpp), then those registered.
Registry<GlobalPlannerEntry>& globalPlannerRegistry();
/// One line, for a planner defined outside the library (a test, a program of one's own).
inline const GlobalPlannerEntry& registerGlobalPlanner(GlobalPlannerEntry entry) {
  return globalPlannerRegistry().add(std::move(entry));
}
/// Names, in registry order (the CLI's --planner).
std::vector<std::string> globalPlannerNames();
/// Builds a planner by name with the given parameter values. Throws InputError naming the
/// unknown planner and listing the known ones.
std::unique_ptr<GlobalPlanner> makeGlobalPlanner(const std::string& name, const ParamValues& params);
/// The traits of a registered planner (InputError for an unknown name).
GlobalPlannerTraits globalPlannerTraits(const std::string& name);

}  // namespace usvplan
