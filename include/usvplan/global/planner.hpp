#pragma once
// The global planner interface (data-first, as MRPT's PlannerInput/PlannerOutput): a request
// and a result that the CLI, the benchmarks and the Python module share. Planners know the
// world only through the scenario's CurrentField and inflated ObstacleMap.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "usvplan/core/rng.hpp"
#include "usvplan/core/vec2.hpp"
#include "usvplan/scenario/scenario.hpp"

namespace usvplan {

/// Any-time budget. With several limits the first reached ends the search; the best path so
/// far is returned. A default-constructed budget means "the planner's documented default".
/// Tree and lattice planners stop at this many nodes when the budget sets no max_nodes: a
/// memory bound (~100 B a node) for a huge --iterations without --time-limit.
inline constexpr std::size_t kDefaultMaxNodes = 2'000'000;

struct PlanBudget {
  std::optional<std::uint64_t> iterations;  ///< iterations / expansions
  std::optional<double> time_limit;         ///< s of CPU time
  std::optional<std::size_t> max_nodes;     ///< tree / open-set size cap (memory bound); default kDefaultMaxNodes for tree planners
};

struct PlanRequest {
  const Scenario* scenario{nullptr};
  Vec2 start;
  Vec2 goal;
  double goal_tolerance{10};
  double t0{0};  ///< clock at the start (replanning mid-run in a time-varying current)
  PlanBudget budget;
  bool record_tree{false};  ///< keep tree edges for pictures
  /// Replanning: a path from near `start` towards the goal (the rest of the previous plan). A
  /// planner whose warmStarts() is true seeds its search with it, joined leg by leg from start
  /// while each leg is free and sailable, so it refines the old route instead of rediscovering
  /// it; the others ignore it.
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

class GlobalPlanner {
 public:
  virtual ~GlobalPlanner() = default;
  virtual std::string name() const = 0;
  /// Plans from request.start to request.goal. Never throws for an infeasible problem: it
  /// returns feasible = false with a message. Throws InputError for a malformed request.
  virtual PlanResult plan(const PlanRequest& request, Rng& rng) = 0;
  /// Whether plan() uses PlanRequest::warm_start (the simulator then gives replans the smaller
  /// budget `replan_iterations`).
  virtual bool warmStarts() const { return false; }
};

/// Names accepted by makeGlobalPlanner (the CLI's --planner).
std::vector<std::string> globalPlannerNames();
/// Throws InputError naming the unknown planner and listing the known ones.
std::unique_ptr<GlobalPlanner> makeGlobalPlanner(const std::string& name, const PlannerParams& params);

/// Fills path_length and sailing_time from the path (eq. 4, eq. 6); used by every planner so
/// that the reported figures are one recomputation, the same for all.
void finalizePlanResult(PlanResult& result, const PlanRequest& request);

}  // namespace usvplan
