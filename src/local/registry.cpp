// The critics and the local planners by name. The paper's four DWA variants of Table 6 are
// four critic lists for one DwaPlanner (Nav2 DWB's lesson: a variant of the controller is a
// different list, not a different build); "none" is the sim engineer's pure path follower. A
// critic or a planner is its own class plus one row here; one defined elsewhere (a test, a
// program, a scenario's `local_planners:`) is one registration.
#include <algorithm>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "usvplan/core/error.hpp"
#include "usvplan/local/colregs_params.hpp"
#include "usvplan/local/critics.hpp"
#include "usvplan/local/dwa.hpp"
#include "usvplan/local/dwa_params.hpp"
#include "usvplan/local/planner.hpp"
#include "usvplan/local/vo_params.hpp"

namespace usvplan {
namespace {

template <class C>
CriticEntry critic(const char* name, const char* summary, bool filter, std::vector<const ParamGroup*> params) {
  return {name, summary, filter, std::move(params),
          [](const CriticSettings& s) -> std::unique_ptr<Critic> { return std::make_unique<C>(s); }};
}

/// One of the paper's four DWA variants (Table 6): a critic list.
LocalPlannerEntry paperVariant(const char* name, const char* summary, std::vector<CriticUse> critics) {
  std::vector<const ParamGroup*> groups{&DwaParams::group()};
  for (const CriticUse& c : critics)
    for (const ParamGroup* g : criticRegistry().get(c.critic).params)
      if (std::find(groups.begin(), groups.end(), g) == groups.end()) groups.push_back(g);
  LocalPlannerEntry e{name, summary, critics, std::move(groups), nullptr, /*paper=*/true};
  e.make = [n = std::string(name), critics](const ParamValues& values) { return makeDwaPlanner(n, critics, values); };
  return e;
}

}  // namespace

Registry<CriticEntry>& criticRegistry() {
  static Registry<CriticEntry> registry(
      "critic", "local_planners",
      {
          critic<AdmissibilityCritic>("admissibility", "vetoes a rollout that touches an obstacle or cannot stop or turn away in time",
                                      true, {}),
          critic<ColregsCritic>("colregs", "keeps only the samples the COLREGs allow (eq. 17, Rules 8, 13-17)", true,
                                {&ColregsParams::group()}),
          critic<HeadingCritic>("heading", "H of eq. 16: heading toward the lookahead point (weight heading_weight)", false,
                                {&DwaParams::group()}),
          critic<DistCritic>("dist", "D of eq. 16: clearance to the nearest obstacle (weight dist_weight)", false,
                             {&DwaParams::group()}),
          critic<DStarCritic>("dstar", "D* of eqs. 18-19: clearance weighted by each obstacle's speed (weight dist_weight)",
                              false, {&DwaParams::group()}),
          critic<VelocityCritic>("velocity", "V of eq. 16: the commanded surge speed (weight velocity_weight)", false,
                                 {&DwaParams::group()}),
      });
  return registry;
}

std::unique_ptr<Critic> makeCritic(const std::string& name, const CriticSettings& settings) {
  const CriticEntry& e = criticRegistry().get(name);
  if (e.filter && settings.weight)
    throw InputError("", "local_planners", "critic '" + name + "' only vetoes samples: it takes no weight");
  return e.make(settings);
}

Registry<LocalPlannerEntry>& localPlannerRegistry() {
  static Registry<LocalPlannerEntry> registry(
      "local planner", "--local",
      {
          {"none", "pure path following: line of sight at full speed, ships ignored", {}, {}, &makePathFollower},
          paperVariant("dwa", "eq. 16: heading, dist, velocity", {{"admissibility", {}}, {"heading", {}}, {"dist", {}}, {"velocity", {}}}),
          paperVariant("dwa-colregs", "eq. 16 with the COLREGs filter (eq. 17)",
                     {{"admissibility", {}}, {"colregs", {}}, {"heading", {}}, {"dist", {}}, {"velocity", {}}}),
          paperVariant("dwa-dstar", "eq. 16 with D* (eqs. 18-19)",
                     {{"admissibility", {}}, {"heading", {}}, {"dstar", {}}, {"velocity", {}}}),
          paperVariant("proposed", "the paper's local planner: eq. 16 with D*, and the COLREGs filter",
                     {{"admissibility", {}}, {"colregs", {}}, {"heading", {}}, {"dstar", {}}, {"velocity", {}}}),
          {"vo-colregs", "velocity obstacles with COLREGs sectors (Kuwata et al. 2014)", {},
           {&VoParams::group(), &ColregsParams::group()}, &makeVoPlanner},
      });
  return registry;
}

std::vector<std::string> localPlannerNames() { return localPlannerRegistry().names(); }

std::unique_ptr<LocalPlanner> makeDwaPlanner(const std::string& name, const std::vector<CriticUse>& critics,
                                             const ParamValues& params) {
  std::vector<std::unique_ptr<Critic>> built;
  for (const CriticUse& c : critics) built.push_back(makeCritic(c.critic, CriticSettings{c.weight, params}));
  return std::make_unique<DwaPlanner>(name, DwaParams::from(params), std::move(built));
}

std::unique_ptr<LocalPlanner> makeLocalPlanner(const std::string& name, const ParamValues& params,
                                               const std::vector<LocalPlannerDefinition>& defined) {
  for (const LocalPlannerDefinition& d : defined)
    if (d.name == name) return makeDwaPlanner(d.name, d.critics, params);
  return localPlannerRegistry().get(name).make(params);
}

}  // namespace usvplan
