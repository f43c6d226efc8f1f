// The local planners by name (the CLI's --local). The paper's four DWA variants of Table 6 are
// four critic lists for one DwaPlanner; "none" is the sim engineer's pure path follower.
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "usvplan/core/error.hpp"
#include "usvplan/local/critics.hpp"
#include "usvplan/local/dwa.hpp"
#include "usvplan/local/planner.hpp"

namespace usvplan {
namespace {

/// Which dist term and whether the COLREGs filter is in the list.
struct Variant {
  const char* name;
  bool colregs;
  bool dstar;
};
constexpr Variant kVariants[] = {
    {"dwa", false, false},         // eq. 16
    {"dwa-colregs", true, false},  // eq. 16 + eq. 17
    {"dwa-dstar", false, true},    // eq. 16 with D* (eqs. 18-19)
    {"proposed", true, true},      // eq. 16 with D*, + eq. 17
};

std::unique_ptr<LocalPlanner> makeDwa(const Variant& v, const PlannerParams& p) {
  std::vector<std::unique_ptr<Critic>> critics;
  critics.push_back(std::make_unique<AdmissibilityCritic>());  // vetoes first: later critics see survivors
  if (v.colregs) critics.push_back(std::make_unique<ColregsCritic>(p));
  critics.push_back(std::make_unique<HeadingCritic>(p.heading_weight));
  if (v.dstar)
    critics.push_back(std::make_unique<DStarCritic>(p.dist_weight, p.dwa_dist_cap));
  else
    critics.push_back(std::make_unique<DistCritic>(p.dist_weight, p.dwa_dist_cap));
  critics.push_back(std::make_unique<VelocityCritic>(p.velocity_weight));
  return std::make_unique<DwaPlanner>(v.name, p, std::move(critics));
}

}  // namespace

std::vector<std::string> localPlannerNames() {
  std::vector<std::string> names{"none"};
  for (const Variant& v : kVariants) names.emplace_back(v.name);
  return names;
}

std::unique_ptr<LocalPlanner> makeLocalPlanner(const std::string& name, const PlannerParams& params) {
  if (name == "none") return makePathFollower(params);
  for (const Variant& v : kVariants)
    if (name == v.name) return makeDwa(v, params);
  std::string known;
  for (const auto& n : localPlannerNames()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("", "--local", "unknown local planner '" + name + "' (known: " + known + ")");
}

}  // namespace usvplan
