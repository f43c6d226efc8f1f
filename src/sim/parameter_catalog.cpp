// The parameter catalog: every group from its owner's registry entry (parameter_catalog.hpp).
#include "usvplan/sim/parameter_catalog.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <sstream>

#include "usvplan/core/error.hpp"
#include "usvplan/core/registry.hpp"
#include "usvplan/global/planner.hpp"
#include "usvplan/local/critics.hpp"
#include "usvplan/local/planner.hpp"
#include "usvplan/mission/mission_params.hpp"
#include "usvplan/local/tracker_params.hpp"
#include "usvplan/sim/judge_params.hpp"
#include "usvplan/sim/live_params.hpp"
#include "usvplan/sim/sim_params.hpp"

namespace usvplan {
namespace {

void addOnce(std::vector<const ParamGroup*>& groups, const ParamGroup* g) {
  if (std::find(groups.begin(), groups.end(), g) == groups.end()) groups.push_back(g);
}

/// A number as a reader would write it in a table: 0.08, 1e4, 600.
std::string shortNumber(double v) { return fmt::format("{:g}", v); }

}  // namespace

std::vector<const ParamGroup*> parameterGroups() {
  std::vector<const ParamGroup*> groups;
  for (const GlobalPlannerEntry& e : globalPlannerRegistry().entries())
    for (const ParamGroup* g : e.params) addOnce(groups, g);
  for (const LocalPlannerEntry& e : localPlannerRegistry().entries())
    for (const ParamGroup* g : e.params) addOnce(groups, g);
  for (const CriticEntry& e : criticRegistry().entries())
    for (const ParamGroup* g : e.params) addOnce(groups, g);
  addOnce(groups, &MissionParams::group());
  addOnce(groups, &SimParams::group());
  addOnce(groups, &TrackerParams::group());  // the simulator's sense stage, with `sensing:`
  addOnce(groups, &JudgeParams::group());
  addOnce(groups, &LiveParams::group());  // usvplan live (live/voyage_loop.hpp)
  return groups;
}

std::vector<const ParamInfo*> allParameters() {
  std::vector<const ParamInfo*> out;
  for (const ParamGroup* g : parameterGroups())
    for (const ParamInfo& p : g->params) out.push_back(&p);
  return out;
}

const ParamInfo* findParameter(const std::string& name) {
  for (const ParamInfo* p : allParameters())
    if (p->name == name) return p;
  return nullptr;
}

void setParameter(ParamValues& values, const std::string& name, double value, const std::string& file,
                  const std::string& key) {
  const std::string where = key.empty() ? "planner." + name : key;
  const ParamInfo* info = findParameter(name);
  if (info == nullptr) {
    std::vector<std::string> names;
    for (const ParamInfo* p : allParameters()) names.push_back(p->name);
    const std::string near = nearestName(name, names);
    throw InputError(file, where,
                     near.empty() ? "unknown planner parameter (`usvplan params` and docs/scenario-format.md list them)"
                                  : fmt::format("unknown planner parameter; did you mean {}?", near));
  }
  if (const std::string problem = paramProblem(*info, value); !problem.empty()) throw InputError(file, where, problem);
  values.set(name, value);
}

std::string parameterTableMarkdown() {
  std::ostringstream out;
  out << "| key | group | type | default | unit | range | meaning |\n| --- | --- | --- | --- | --- | --- | --- |\n";
  for (const ParamInfo* p : allParameters())
    out << fmt::format("| `{}` | {} | {} | {} | {} | [{}, {}] | {} |\n", p->name, p->group,
                       p->integer() ? "count" : "real", shortNumber(p->default_value), p->unit.empty() ? "—" : p->unit,
                       shortNumber(p->min), shortNumber(p->max), p->doc);
  return out.str();
}

}  // namespace usvplan
