#include "usvplan/global/sailing_times.hpp"

#include <algorithm>

#include "grid.hpp"

namespace usvplan {

std::vector<double> sailingTimesFrom(const Scenario& scenario, Vec2 from, double t0, const std::vector<Vec2>& to,
                                     const SailingTimeLattice& settings) {
  detail::checkDirections(settings.directions, "planner.mission_matrix_directions");
  detail::Lattice lattice(scenario, settings.resolution, t0, "planner.mission_matrix_resolution");
  // Moves priced with one sub-leg per cell at most, as astar-time prices them.
  const auto moves = detail::latticeMoves(settings.directions, settings.resolution,
                                          std::max(scenario.current->integrationStep(), settings.resolution));
  return detail::latticeTimesFrom(scenario, lattice, moves, from, t0, to);
}

}  // namespace usvplan
