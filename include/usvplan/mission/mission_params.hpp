#pragma once
// Parameters of a mission's order (docs/missions.md, "The matrix"). Declared once: see
// core/parameters.hpp.
#include "usvplan/core/parameters.hpp"

#include "usvplan/mission/mission_params.def"  // the rows

namespace usvplan {
USVPLAN_PARAMETERS(MissionParams, "mission", "the order of a mission's targets (src/mission/voyage.cpp)",
                   USVPLAN_MISSION_PARAMS);
}  // namespace usvplan
