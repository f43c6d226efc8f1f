#include "usvplan/scenario/scenario.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "usvplan/core/error.hpp"

namespace usvplan {

void Scenario::setIslands(std::vector<Polygon> outlines, double inflation_scale, std::vector<double> margins) {
  if (!margins.empty() && margins.size() != outlines.size())
    throw std::invalid_argument("Scenario::setIslands: one margin per outline, or none");
  islands = ObstacleMap(std::move(outlines));
  island_margins = std::move(margins);
  setInflation(inflation_scale);
}

void Scenario::setInflation(double inflation_scale) {
  inflation = inflation_scale;
  const bool any_margin = std::any_of(island_margins.begin(), island_margins.end(), [](double m) { return m > 0.0; });
  if (!any_margin) {  // eq. 2 alone, exactly as without margins
    inflated_islands = islands.inflated(inflation_scale);
    return;
  }
  std::vector<Polygon> planning;
  planning.reserve(islands.size());
  for (std::size_t i = 0; i < islands.size(); ++i)
    planning.push_back(offsetPolygon(inflatePolygon(islands.polygons()[i], inflation_scale), island_margins[i]));
  inflated_islands = ObstacleMap(std::move(planning));
}

std::string Scenario::placementProblem(Vec2 p) const {
  if (!p.finite()) return "is not a finite position";
  const std::string where = fmt::format("({}, {})", p.x, p.y);
  if (!bounds.contains(p))
    return fmt::format("{} is outside the bounds [[{}, {}], [{}, {}]]", where, bounds.min.x, bounds.min.y,
                       bounds.max.x, bounds.max.y);
  // Planners keep off the inflated outline, so a start or goal on or inside it has no way out.
  const int island = inflated_islands.containing(p);
  if (island < 0) return {};
  const double m = island_margins.empty() ? 0.0 : island_margins[static_cast<std::size_t>(island)];
  if (m > 0.0) return fmt::format("{} is inside inflated island {} (inflation {}, margin {} m)", where, island, inflation, m);
  return fmt::format("{} is inside inflated island {} (inflation {})", where, island, inflation);
}

Scenario Scenario::withStartGoal(std::optional<Vec2> new_start, std::optional<Vec2> new_goal) const {
  if (!fleet.empty() && (new_start || new_goal))
    throw InputError(file.string(), new_start ? "--start" : "--goal",
                     "a fleet's vessels have their own starts and goals (fleet[i].start, fleet[i].goal): edit the scenario");
  Scenario out = *this;
  // The start heading is kept as the scenario gives it: a moved start says nothing about heading.
  if (new_start) {
    if (const std::string problem = placementProblem(*new_start); !problem.empty())
      throw InputError(file.string(), "--start", problem);
    out.start.position = *new_start;
  }
  if (new_goal) {
    if (const std::string problem = placementProblem(*new_goal); !problem.empty())
      throw InputError(file.string(), "--goal", problem);
    out.goal.position = *new_goal;
  }
  return out;
}

}  // namespace usvplan
