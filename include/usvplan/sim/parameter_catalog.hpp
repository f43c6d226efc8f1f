#pragma once
// Every parameter a scenario's `planner:` block may set, gathered from their owners: the groups
// of every registered global planner, critic and local planner, and the simulator's own (its
// loop and its COLREGs judge). The scenario loader checks keys against it; `usvplan sweep`,
// `usvplan tune`, `usvplan params`, the Python module and docs/scenario-format.md read it. A
// parameter of a new part is declared with the part (core/parameters.hpp) and listed in the
// part's registry entry: nothing here changes.
#include <string>
#include <vector>

#include "usvplan/core/parameters.hpp"

namespace usvplan {

/// Each group once: the global planners', the local planners' and the critics' groups in
/// registry order, then the simulator's, the ship tracker's (read with `sensing:`) and the judge's.
std::vector<const ParamGroup*> parameterGroups();
/// The parameter named `name`, or null.
const ParamInfo* findParameter(const std::string& name);
/// Every parameter, group by group.
std::vector<const ParamInfo*> allParameters();
/// Checks `value` for parameter `name` and sets it; throws InputError(file, key, ...) for an
/// unknown name (with the nearest known one) or a value outside its range or not whole.
void setParameter(ParamValues& values, const std::string& name, double value, const std::string& file = "",
                  const std::string& key = "");
/// The markdown table of every parameter (name, group, type, default, unit, range, doc), as
/// `usvplan params --markdown` prints it and docs/scenario-format.md holds it.
std::string parameterTableMarkdown();

}  // namespace usvplan
