#include "usvplan/report/route_from_run.hpp"

#include <fmt/format.h>

#include "usvplan/core/error.hpp"

namespace usvplan {
namespace {

const GeoOrigin& needOrigin(const Scenario& s, const char* key) {
  if (!s.origin)
    throw InputError(s.file.string(), key,
                     "routes are written in latitude/longitude: the scenario needs origin: {lat, lon} "
                     "(the geographic point at x = y = 0)");
  return *s.origin;
}

std::string describe(const Scenario& s, const std::string& what) {
  return s.description.empty() ? what : fmt::format("{}: {}", s.description, what);
}

std::vector<RouteWaypoint> waypoints(const Scenario& s, const LocalProjection& proj, const std::vector<Vec2>& path) {
  const std::vector<LatLon> geo = proj.toLatLon(path);
  std::vector<RouteWaypoint> route;
  for (std::size_t i = 0; i < geo.size(); ++i) {
    RouteWaypoint w;
    w.position = geo[i];
    w.tolerance_m = kRouteVertexTolerance;
    if (i == 0) {
      w.name = "start";
    } else if (i + 1 == geo.size()) {
      w.name = "goal";
      w.tolerance_m = s.goal.tolerance;
    } else {
      w.name = fmt::format("WP{}", i);
    }
    route.push_back(std::move(w));
  }
  return route;
}

}  // namespace

RouteExport routeFromPath(const Scenario& scenario, const std::vector<Vec2>& path) {
  const LocalProjection proj(needOrigin(scenario, "origin"));
  RouteExport r;
  r.name = scenario.name;
  r.description = describe(scenario, "planned by usvplan");
  r.cruise_speed_mps = scenario.vessel.speed;
  r.route = waypoints(scenario, proj, path);
  return r;
}

RouteExport routeFromSimulation(const Scenario& scenario, const SimResult& result, UtcSeconds start_utc) {
  const LocalProjection proj(needOrigin(scenario, "origin"));
  RouteExport r;
  r.name = scenario.name;
  r.description = describe(scenario, fmt::format("usvplan simulate, {} / {}, seed {}", result.global_planner,
                                                 result.local_planner, result.seed));
  r.cruise_speed_mps = scenario.vessel.speed;
  if (!result.global_paths.empty()) r.route = waypoints(scenario, proj, result.global_paths.front());
  std::vector<Vec2> positions;
  positions.reserve(result.trajectory.size());
  for (const TrajectorySample& s : result.trajectory) positions.push_back({s.x, s.y});
  const std::vector<LatLon> geo = proj.toLatLon(positions);
  r.track.reserve(geo.size());
  for (std::size_t i = 0; i < geo.size(); ++i) {
    const TrajectorySample& s = result.trajectory[i];
    // The scenario's x axis is true east only on the origin's meridian.
    r.track.push_back({start_utc + s.t, geo[i], s.heading - proj.eastAngle(positions[i]), s.u});
  }
  return r;
}

void checkRouteExport(const std::string& file, const Scenario& scenario) {
  if (!routeFormatFor(file))
    throw InputError("", "--export",
                     fmt::format("'{}': the extension must name a route format: {}", file, routeExtensions()));
  needOrigin(scenario, "--export");
}

std::string exportPlanRoute(const std::string& file, const Scenario& scenario, const PlanResult& result) {
  if (result.path.empty())
    return fmt::format("usvplan: --export: {} found no path; {} not written", result.planner, file);
  writeRoute(file, routeFromPath(scenario, result.path));
  return "";
}

UtcSeconds trackStartTime(const std::string& export_start, const Scenario& scenario, std::string* warning) {
  if (!export_start.empty()) {
    const auto t = parseUtcTime(export_start);
    if (!t)
      throw InputError("", "--export-start",
                       fmt::format("expected an ISO 8601 UTC time such as 2024-06-01T08:00:00Z, got '{}'", export_start));
    return *t;
  }
  if (scenario.start_utc) return *scenario.start_utc;
  if (warning)
    *warning =
        "usvplan: --export: the scenario has no start time (no NetCDF or AIS clock); track times count from "
        "1970-01-01T00:00:00Z. Give --export-start TIME for real ones.";
  return 0.0;
}

void exportSimulationRoute(const std::string& file, const Scenario& scenario, const SimResult& result,
                           UtcSeconds start_utc) {
  writeRoute(file, routeFromSimulation(scenario, result, start_utc));
}

}  // namespace usvplan
