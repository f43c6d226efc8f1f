#pragma once
// Parameters of the live loop (docs/live.md; live/voyage_loop.hpp): its control rate, the fix
// timeout and the safe state, when an AIS target is dropped. Declared here, beside the
// simulator's, so that the parameter catalog (sim/) lists them and a scenario's `planner:` block
// may set them; read by the live module above. Declared once: see core/parameters.hpp.
#include "usvplan/core/parameters.hpp"

#include "usvplan/sim/live_params.def"  // the rows

namespace usvplan {
USVPLAN_PARAMETERS(LiveParams, "live", "the live loop (src/live/voyage_loop.cpp)", USVPLAN_LIVE_PARAMS);
}  // namespace usvplan
