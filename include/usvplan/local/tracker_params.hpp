#pragma once
// Parameters of the ship tracker (local/ship_tracker.hpp; docs/simulation.md, "Sensing"): the
// process noise of the constant-velocity Kalman filters and their IMM's modes, when a silent track is dropped, how a
// radar-only track starts and how late a report may be. Read only when the scenario has
// `sensing:`. Declared once: see core/parameters.hpp.
#include "usvplan/core/parameters.hpp"

#include "usvplan/local/tracker_params.def"  // the rows

namespace usvplan {
USVPLAN_PARAMETERS(TrackerParams, "tracker", "the ship tracker of `sensing:` (src/local/ship_tracker.cpp)",
                   USVPLAN_TRACKER_PARAMS);
}  // namespace usvplan
