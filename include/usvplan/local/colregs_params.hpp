#pragma once
// Parameters of the COLREGs critic (eq. 17, Rules 7, 8, 13-17; docs/local-planners.md): how the
// local planner classifies an encounter and what it counts as a turn, a pass and an alteration.
// The judge that scores a finished run has its own set (sim/judge_params.hpp), so that a
// planner tuned to loosen these cannot loosen the judge. Declared once: see core/parameters.hpp.
#include "usvplan/core/parameters.hpp"

#include "usvplan/local/colregs_params.def"  // the rows

namespace usvplan {
USVPLAN_PARAMETERS(ColregsParams, "colregs",
                   "the COLREGs critic of dwa-colregs and proposed (src/local/critics.cpp); vo-colregs's classification",
                   USVPLAN_COLREGS_PARAMS);
}  // namespace usvplan
