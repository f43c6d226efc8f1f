#pragma once
// Parameters of the dynamic window approach (eq. 16; docs/local-planners.md): the weights of
// the heading, dist (or D*) and velocity critics with the paper's Table 3 values as defaults,
// and the trajectory generator's window, horizon and the dist critics' cap. Declared once: see
// core/parameters.hpp.
#include "usvplan/core/parameters.hpp"

#include "usvplan/local/dwa_params.def"  // the rows

namespace usvplan {
USVPLAN_PARAMETERS(DwaParams, "dwa", "the DWA local planners and their critics (src/local/dwa.cpp, critics.cpp)",
                   USVPLAN_DWA_PARAMS);
}  // namespace usvplan
