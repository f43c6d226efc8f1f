#pragma once
// Parameters of the sampling planners (rrt, rrtstar, coc-rrtstar; docs/coc-rrtstar.md): the
// virtual fields of COC-RRT* (eqs. 7-13) with the paper's Table 3 values as defaults, the tree's
// steering and budget, and the polish of the best path. Declared once: see core/parameters.hpp.
#include "usvplan/core/parameters.hpp"

#include "usvplan/global/sampling_params.def"  // the rows

namespace usvplan {
USVPLAN_PARAMETERS(SamplingParams, "sampling", "rrt, rrtstar, coc-rrtstar (src/global/rrt.cpp, coc_rrtstar.cpp)",
                   USVPLAN_SAMPLING_PARAMS);
}  // namespace usvplan
