#pragma once
// Pictures of global plans: the current, islands, start/goal and every planner's path in one
// map (the paper's Fig. 10 when several planners are overlaid). See docs/pictures.md.
#include <string>
#include <vector>

#include "usvplan/global/planner.hpp"
#include "usvplan/report/canvas.hpp"
#include "usvplan/scenario/scenario.hpp"

namespace usvplan {

/// Draws the plans over the scenario's map. An empty file name means "don't write that format".
void drawPlanPictures(const Scenario&, const std::vector<PlanResult>&, const std::string& svg, const std::string& png);
/// The same with explicit picture options (size, current grid, ...).
void drawPlanPictures(const Scenario&, const std::vector<PlanResult>&, const std::string& svg, const std::string& png,
                      const PictureOptions& options);

}  // namespace usvplan
