#pragma once
// Pictures of a fleet (docs/fleet.md, "Outputs"; docs/pictures.md): every vessel in its own
// colour (palette::fleetColour) with its start, goal, path or track, and its targets numbered
// in its visiting order; the threat ships, encounters and collisions as in a single run's
// picture; and the replay page with every vessel.
#include <string>

#include "usvplan/mission/fleet.hpp"
#include "usvplan/report/canvas.hpp"
#include "usvplan/scenario/scenario.hpp"
#include "usvplan/sim/fleet.hpp"

namespace usvplan {

/// The plan: each vessel's planned voyage. An empty file name means "don't write that format".
void drawFleetPlanPictures(const Scenario&, const FleetPlan&, const std::string& svg, const std::string& png,
                           const PictureOptions& options = {});
/// The run: each vessel's track and first plan, the ships' tracks, CPAs and collisions.
void drawFleetSimulationPictures(const Scenario&, const FleetSimResult&, const std::string& svg, const std::string& png,
                                 const PictureOptions& options = {});
/// The self-contained replay page (sim_plot.hpp's writeReplayHtml) with every vessel.
void writeFleetReplayHtml(const Scenario&, const FleetSimResult&, const std::string& file);

}  // namespace usvplan
