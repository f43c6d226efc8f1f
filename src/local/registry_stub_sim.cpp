// TEMPORARY (engineer "sim"): lets the simulator link until the local engineer's registry
// lands. Only "none" exists here. Delete this file when src/local/registry.cpp exists.
#include "usvplan/core/error.hpp"
#include "usvplan/local/planner.hpp"

namespace usvplan {

std::vector<std::string> localPlannerNames() { return {"none"}; }

std::unique_ptr<LocalPlanner> makeLocalPlanner(const std::string& name, const PlannerParams& params) {
  if (name == "none") return makePathFollower(params);
  throw InputError("", "--local", "unknown local planner '" + name + "' (this build has only: none)");
}

}  // namespace usvplan
