// usvplan params [--markdown]: every parameter a scenario's planner: block may set, from the
// declarations of the modules that own them (sim/parameter_catalog.hpp); docs/scenario-format.md
// holds the --markdown table. usvplan planners: the global planners with their traits, the
// local planners with their critic lists, and the critics.
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "usvplan/global/planner.hpp"
#include "usvplan/local/critics.hpp"
#include "usvplan/local/planner.hpp"
#include "usvplan/sim/parameter_catalog.hpp"

namespace usvplan::cli {
namespace {

std::string groupNames(const std::vector<const ParamGroup*>& groups) {
  std::vector<std::string> names;
  for (const ParamGroup* g : groups) names.push_back(g->name);
  return names.empty() ? "none" : joinNames(names);
}

std::string traitNames(const GlobalPlannerTraits& t) {
  std::vector<std::string> out;
  if (t.deterministic) out.emplace_back("deterministic");
  if (t.grid_based) out.emplace_back("grid-based");
  if (t.warm_starts) out.emplace_back("warm-starts");
  if (t.reference) out.emplace_back("reference");
  if (t.peer) out.emplace_back("peer");
  return out.empty() ? "-" : joinNames(out);
}

int runParams(bool markdown) {
  if (markdown) {
    std::cout << parameterTableMarkdown();
    return 0;
  }
  for (const ParamGroup* g : parameterGroups()) {
    fmt::print("{}: {}\n", g->name, g->owner);
    for (const ParamInfo& p : g->params)
      fmt::print("  {:<28} {:>10} {:<5} [{}, {}]{}  {}\n", p.name, fmt::format("{:g}", p.default_value), p.unit,
                 p.min, p.max, p.integer() ? " count" : "", p.doc);
  }
  return 0;
}

int runPlanners() {
  fmt::print("global planners (--planner):\n");
  for (const GlobalPlannerEntry& e : globalPlannerRegistry().entries())
    fmt::print("  {:<22} {}\n  {:<22}   traits: {}; parameters: {}\n", e.name, e.summary, "", traitNames(e.traits()),
               groupNames(e.params));
  fmt::print("local planners (--local; a scenario may define more under local_planners:):\n");
  for (const LocalPlannerEntry& e : localPlannerRegistry().entries()) {
    std::vector<std::string> critics;
    for (const CriticUse& c : e.critics) critics.push_back(c.critic);
    fmt::print("  {:<22} {}\n", e.name, e.summary);
    if (!critics.empty()) fmt::print("  {:<22}   critics: {}\n", "", joinNames(critics));
  }
  fmt::print("critics (local_planners: NAME: critics: [{{critic, weight}}]):\n");
  for (const CriticEntry& e : criticRegistry().entries())
    fmt::print("  {:<22} {}{}\n", e.name, e.summary, e.filter ? " [filter]" : "");
  return 0;
}

}  // namespace

Runner registerParams(CLI::App& app) {
  auto* sub = app.add_subcommand("params", "List every planner parameter: name, default, unit, range, meaning");
  auto markdown = std::make_shared<bool>(false);
  sub->add_flag("--markdown", *markdown, "Print the table of docs/scenario-format.md");
  return [markdown] { return runParams(*markdown); };
}

Runner registerPlanners(CLI::App& app) {
  app.add_subcommand("planners", "List the global planners (with their traits), the local planners and the critics");
  return [] { return runPlanners(); };
}

}  // namespace usvplan::cli
