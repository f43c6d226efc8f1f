// GlobalPlanner::plan(): one validation, one endpoint check, one clock and one recomputation of
// the figures for every planner (planner.hpp).
#include "usvplan/global/planner.hpp"

#include <cmath>
#include <fmt/format.h>

#include "usvplan/core/error.hpp"
#include "usvplan/cost/sailing_time.hpp"

namespace usvplan {

void validatePlanRequest(const PlanRequest& r) {
  if (r.scenario == nullptr) throw InputError("", "request", "no scenario given to the planner");
  if (!r.scenario->current) throw InputError("", "current", "the scenario has no current field");
  if (!r.start.finite()) throw InputError("", "start", "is not a finite position");
  if (!r.goal.finite()) throw InputError("", "goal", "is not a finite position");
  if (!(r.goal_tolerance >= 0.0) || !std::isfinite(r.goal_tolerance))
    throw InputError("", "goal.tolerance", fmt::format("{} m: must be a finite number >= 0", r.goal_tolerance));
  if (!std::isfinite(r.t0)) throw InputError("", "t0", "the start time is not finite");
  const double v = r.scenario->vessel.speed;
  if (!(v > 0.0) || !std::isfinite(v)) throw InputError("", "vessel.speed", fmt::format("{} m/s: must be positive", v));
  if (r.budget.time_limit && !(*r.budget.time_limit > 0.0)) throw InputError("", "--time-limit", "must be > 0 s");
  if (r.budget.iterations && *r.budget.iterations == 0) throw InputError("", "--iterations", "must be > 0");
  for (const Vec2& w : r.warm_start)
    if (!w.finite()) throw InputError("", "warm_start", "is not a finite position");
}

std::string endpointProblem(const PlanRequest& r, bool goal_in_outline_ok) {
  const Scenario& s = *r.scenario;
  if (std::string problem = s.placementProblem(r.start); !problem.empty()) return "start " + problem;
  if (!s.bounds.contains(r.goal) || !goal_in_outline_ok)
    if (std::string problem = s.placementProblem(r.goal); !problem.empty()) return "goal " + problem;
  return {};
}

void finalizePlanResult(PlanResult& result, const PlanRequest& request) {
  const Scenario& s = *request.scenario;
  result.path_length = pathLength(result.path);
  result.sailing_time = result.path.size() >= 2 ? pathTime(*s.current, result.path, s.vessel.speed, request.t0) : kInfinity;
  if (result.path.empty()) result.feasible = false;
  if (!std::isfinite(result.sailing_time)) result.feasible = false;
}

PlanResult GlobalPlanner::plan(const PlanRequest& request, Rng& rng) {
  validatePlanRequest(request);
  const Stopwatch clock;
  PlanResult result;
  if (std::string problem = endpointProblem(request, traits().goal_in_outline_ok); !problem.empty()) {
    result.message = std::move(problem);
  } else {
    result = solve(request, rng, clock);
  }
  result.planner = name();
  finalizePlanResult(result, request);
  result.compute_time = clock.cpu();
  return result;
}

}  // namespace usvplan
