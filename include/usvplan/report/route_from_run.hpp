#pragma once
// From a plan or a simulation to a RouteExport in degrees (report/route_export.hpp), through
// LocalProjection about the scenario's origin, and the CLI's `--export FILE` on top of it
// (docs/routes.md). A scenario without `origin` has no degrees: every function here refuses it.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "usvplan/global/planner.hpp"
#include "usvplan/data/geo.hpp"
#include "usvplan/report/route_export.hpp"
#include "usvplan/scenario/scenario.hpp"
#include "usvplan/sim/simulator.hpp"

namespace usvplan {

/// Acceptance radius written for the path's intermediate vertices, m (the goal gets the
/// scenario's goal tolerance). Small on purpose: an autopilot that switches legs this far from
/// a vertex cuts the corner by at most about as much, and the planner's legs were only checked
/// along the polyline itself.
inline constexpr double kRouteVertexTolerance = 5.0;

/// The route of `path` (start ... goal, scenario metres): "start", "WP1".."WPn", "goal" — the
/// path's last vertex, within the goal tolerance of the goal — with tolerance
/// kRouteVertexTolerance, and the goal tolerance for "goal"; dwell 0. InputError (key
/// "origin") when the scenario has no origin.
RouteExport routeFromPath(const Scenario& scenario, const std::vector<Vec2>& path);

/// The first global plan as the route and the sailed trajectory as the track: fix i at
/// `start_utc` + trajectory[i].t, heading turned from the scenario frame to true east (the
/// meridian convergence), speed = surge u through the water.
RouteExport routeFromSimulation(const Scenario& scenario, const SimResult& result, UtcSeconds start_utc);

// ---- The CLI's --export ------------------------------------------------------------------------

/// Checks `--export FILE` before any work: a known extension and a scenario with an origin.
/// InputError (key "--export") otherwise.
void checkRouteExport(const std::string& file, const Scenario& scenario);

/// `plan --export FILE`: writes `result`'s path. Returns "" or a warning for stderr (an
/// infeasible plan has no path: nothing is written).
std::string exportPlanRoute(const std::string& file, const Scenario& scenario, const PlanResult& result);

/// The instant of the track's t = 0: `--export-start` (ISO 8601, parsed here; InputError key
/// "--export-start" when it is not such a time), else the scenario's start_utc, else
/// 1970-01-01T00:00:00Z. `warning` receives a line for stderr when it fell back to 1970.
UtcSeconds trackStartTime(const std::string& export_start, const Scenario& scenario, std::string* warning);

/// `simulate --export FILE`: the first plan and the sailed track, t = 0 at `start_utc`.
void exportSimulationRoute(const std::string& file, const Scenario& scenario, const SimResult& result,
                           UtcSeconds start_utc);

}  // namespace usvplan
