#pragma once
// Parameters of the simulator (docs/simulation.md): the control rate, guidance, the run's time
// limit and replanning. Declared once: see core/parameters.hpp.
#include "usvplan/core/parameters.hpp"

#include "usvplan/sim/sim_params.def"  // the rows

namespace usvplan {
USVPLAN_PARAMETERS(SimParams, "simulation", "the simulator (src/sim/simulator.cpp)", USVPLAN_SIM_PARAMS);
}  // namespace usvplan
