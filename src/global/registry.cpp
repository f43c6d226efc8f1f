#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "factories.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/cost/sailing_time.hpp"
#include <cmath>

namespace usvplan {
namespace {

using Factory = std::unique_ptr<GlobalPlanner> (*)(const PlannerParams&);
const std::vector<std::pair<std::string, Factory>>& factories() {
  static const std::vector<std::pair<std::string, Factory>> f = {
      {"astar", &detail::makeAStar},
      {"astar-bspline", &detail::makeAStarBSpline},
      {"astar-time", &detail::makeAStarTime},
      {"rrt", &detail::makeRrt},
      {"rrtstar", &detail::makeRrtStar},
      {"coc-rrtstar", &detail::makeCocRrtStar},
      {"reference", &detail::makeReference},
#ifdef USVPLAN_HAVE_OMPL
      {"ompl-rrtstar", &detail::makeOmplRrtStar},
      {"ompl-informed-rrtstar", &detail::makeOmplInformedRrtStar},
      {"ompl-bitstar", &detail::makeOmplBitStar},
#endif
  };
  return f;
}

}  // namespace

std::vector<std::string> globalPlannerNames() {
  std::vector<std::string> names;
  for (const auto& [n, f] : factories()) names.push_back(n);
  return names;
}

std::unique_ptr<GlobalPlanner> makeGlobalPlanner(const std::string& name, const PlannerParams& params) {
  for (const auto& [n, f] : factories())
    if (n == name) return f(params);
  std::string known;
  for (const auto& n : globalPlannerNames()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("", "--planner", "unknown global planner '" + name + "' (known: " + known + ")");
}

void finalizePlanResult(PlanResult& result, const PlanRequest& request) {
  const Scenario& s = *request.scenario;
  result.path_length = pathLength(result.path);
  result.sailing_time = result.path.size() >= 2 ? pathTime(*s.current, result.path, s.vessel.speed, request.t0) : kInfinity;
  if (result.path.empty()) result.feasible = false;
  if (!std::isfinite(result.sailing_time)) result.feasible = false;
}

}  // namespace usvplan
