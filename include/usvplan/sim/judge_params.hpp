#pragma once
// Parameters of the COLREGs judge (sim/colregs_judge.hpp; docs/simulation.md, "COLREGs
// compliance"): how a finished encounter is classified and what it must show to comply. They
// are the judge's own, apart from the planner's (local/colregs_params.hpp), with the same
// defaults for the thresholds both read, so that tuning the planner cannot move the judge.
// Declared once: see core/parameters.hpp.
#include "usvplan/core/parameters.hpp"

#include "usvplan/sim/judge_params.def"  // the rows

namespace usvplan {
USVPLAN_PARAMETERS(JudgeParams, "judge", "the COLREGs judge of finished runs (src/sim/colregs_judge.cpp)",
                   USVPLAN_JUDGE_PARAMS);
}  // namespace usvplan
