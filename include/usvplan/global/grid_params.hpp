#pragma once
// Parameters of the lattice planners (astar, astar-bspline, astar-time, reference;
// docs/global-planners-grid.md). Declared once: see core/parameters.hpp.
#include "usvplan/core/parameters.hpp"

#include "usvplan/global/grid_params.def"  // the rows

namespace usvplan {
USVPLAN_PARAMETERS(GridParams, "grid", "astar, astar-bspline, astar-time, reference (src/global/astar.cpp, reference.cpp)",
                   USVPLAN_GRID_PARAMS);
}  // namespace usvplan
