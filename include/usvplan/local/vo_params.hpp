#pragma once
// Parameters of the velocity-obstacle planner `vo-colregs` (src/local/velocity_obstacle.cpp;
// docs/local-planners.md, "A peer: velocity obstacles"): the candidate velocities, each ship's VO
// (horizon and margin), how far out ships are classified for COLREGs, and the cost's weights.
// It also reads the `colregs` group for the classification's sectors and Rule 17(b).
// Declared once: see core/parameters.hpp.
#include "usvplan/core/parameters.hpp"

#include "usvplan/local/vo_params.def"  // the rows

namespace usvplan {
USVPLAN_PARAMETERS(VoParams, "vo", "the velocity-obstacle planner vo-colregs (src/local/velocity_obstacle.cpp)",
                   USVPLAN_VO_PARAMS);
}  // namespace usvplan
