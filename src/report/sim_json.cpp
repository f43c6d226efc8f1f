#include "usvplan/report/sim_json.hpp"

#include "usvplan/report/mission_json.hpp"

#include <cmath>
#include <ostream>

#include <fmt/format.h>

#include "usvplan/data/geo.hpp"
#include "usvplan/report/plan_json.hpp"

namespace usvplan {

nlohmann::json finiteOrNull(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

namespace {

nlohmann::json pathJson(const std::vector<Vec2>& path) {
  nlohmann::json out = nlohmann::json::array();
  for (const Vec2& p : path) out.push_back({p.x, p.y});
  return out;
}

std::vector<Vec2> trackPositions(const SimResult& r) {
  std::vector<Vec2> track;
  track.reserve(r.trajectory.size());
  for (const TrajectorySample& s : r.trajectory) track.push_back({s.x, s.y});
  return track;
}

/// The `sensing` object (docs/simulation.md, "Sensing"): the settings echoed, then per ship the
/// counts and the errors of the track the planner used.
nlohmann::json sensingJson(const SensingSummary& s, const SimJsonOptions& options) {
  const AisSensingSpec& a = s.spec.ais;
  nlohmann::json ais{{"interval", a.interval ? nlohmann::json(*a.interval) : nlohmann::json("auto")},
                     {"latency", a.latency},
                     {"position_sigma", a.position_sigma},
                     {"velocity_sigma", a.velocity_sigma},
                     {"dropout", a.dropout}};
  nlohmann::json radar = nullptr;
  if (s.spec.radar)
    radar = {{"range", s.spec.radar->range}, {"sweep", s.spec.radar->sweep}, {"position_sigma", s.spec.radar->position_sigma}};
  nlohmann::json tracker = nlohmann::json::object();
  ParamValues values;
  TrackerParams::table().store(s.tracker, values);
  for (const auto& [name, value] : values.all()) tracker[name] = value;
  nlohmann::json ships = nlohmann::json::array();
  for (const ShipSensingRecord& r : s.ships)
    ships.push_back({{"ship", r.ship},
                     {"ais", r.ais},
                     {"reports", r.reports},
                     {"lost", r.lost},
                     {"radar_detections", r.radar_detections},
                     {"late_reports", r.late_reports},
                     {"discarded_reports", r.discarded_reports},
                     {"tracked_cycles", r.tracked_cycles},
                     {"track_drops", r.track_drops},
                     {"position_rmse", finiteOrNull(r.position_rmse)},
                     {"velocity_rmse", finiteOrNull(r.velocity_rmse)},
                     {"max_position_error", finiteOrNull(r.max_position_error)}});
  nlohmann::json j{{"settings", {{"ais", std::move(ais)}, {"radar", std::move(radar)}, {"seed", s.spec.seed},
                                 {"tracker", std::move(tracker)}}},
                   {"cycles", s.cycles},
                   {"ships", std::move(ships)}};
  if (options.timings) j["compute_time"] = finiteOrNull(s.compute_time);
  return j;
}

}  // namespace

nlohmann::json simResultToJson(const SimResult& r, const Scenario* scenario, const SimJsonOptions& options) {
  nlohmann::json j;
  j["global"] = r.global_planner;
  j["local"] = r.local_planner;
  j["seed"] = r.seed;
  j["scenario"] = scenario ? nlohmann::json(scenario->name) : nlohmann::json(nullptr);
  j["scenario_file"] = scenario ? nlohmann::json(scenario->file.string()) : nlohmann::json(nullptr);
  j["vessel_model"] = r.vessel_model;
  j["reached_goal"] = r.reached_goal;
  j["message"] = r.message;
  j["path_length"] = finiteOrNull(r.path_length);
  j["sailing_time"] = finiteOrNull(r.sailing_time);
  j["collisions"] = r.collisions;
  if (options.timings) {
    j["compute_time"] = finiteOrNull(r.compute_time);
    j["global_compute_time"] = finiteOrNull(r.global_compute_time);
    j["local_compute_time"] = finiteOrNull(r.local_compute_time);
  }
  j["replans"] = r.replans;
  j["failed_replans"] = r.failed_replans;
  j["replan_times"] = r.replan_times;

  nlohmann::json traj = nlohmann::json::array();
  for (const TrajectorySample& s : r.trajectory) traj.push_back({s.t, s.x, s.y, s.heading, s.u, s.r});
  j["trajectory"] = std::move(traj);

  nlohmann::json enc = nlohmann::json::array();
  for (const EncounterRecord& e : r.encounters)
    enc.push_back({{"ship", e.ship},
                   {"type", e.type},
                   {"cpa", finiteOrNull(e.cpa)},
                   {"t_cpa", finiteOrNull(e.t_cpa)},
                   {"side", e.side},
                   {"bearing", finiteOrNull(e.bearing)},
                   {"compliant", e.compliant},
                   {"reason", e.reason},
                   {"t_latched", finiteOrNull(e.t_latched)},
                   {"t_released", finiteOrNull(e.t_released)},
                   {"t_rule17b", finiteOrNull(e.t_rule17b)}});
  j["encounters"] = std::move(enc);

  nlohmann::json gaps = nlohmann::json::object();
  for (const auto& [name, gap] : r.closest_ship_distance) gaps[name] = finiteOrNull(gap);
  j["closest_ship_distance"] = std::move(gaps);

  nlohmann::json events = nlohmann::json::array();
  for (const CollisionEvent& e : r.collision_events)
    events.push_back({{"t", e.t}, {"with", e.with}, {"ship", e.ship}, {"position", {e.position.x, e.position.y}}});
  j["collision_events"] = std::move(events);

  nlohmann::json log = nlohmann::json::array();
  for (const SimEvent& e : r.events) log.push_back({{"t", e.t}, {"what", e.what}});
  j["events"] = std::move(log);

  j["global_path"] = pathJson(r.global_paths.empty() ? std::vector<Vec2>{} : r.global_paths.front());
  nlohmann::json paths = nlohmann::json::array();
  for (const auto& p : r.global_paths) paths.push_back(pathJson(p));
  j["global_paths"] = std::move(paths);

  const PlanResult& fp = r.first_plan;
  nlohmann::json plan{{"planner", fp.planner},
                      {"feasible", fp.feasible},
                      {"path_length", finiteOrNull(fp.path_length)},
                      {"sailing_time", finiteOrNull(fp.sailing_time)},
                      {"iterations", fp.iterations},
                      {"message", fp.message}};
  if (options.timings) plan["compute_time"] = finiteOrNull(fp.compute_time);
  j["first_plan"] = std::move(plan);
  if (r.mission) j["mission"] = missionRunToJson(*r.mission);
  if (r.sensing) j["sensing"] = sensingJson(*r.sensing, options);

  if (scenario && scenario->origin) {
    // The same positions in WGS84 degrees, through the projection the loader used.
    const LocalProjection proj(*scenario->origin);
    j["origin"] = {{"lat", scenario->origin->lat}, {"lon", scenario->origin->lon}};
    j["trajectory_geo"] = geoPathToJson(proj, trackPositions(r));
    j["global_path_geo"] = geoPathToJson(proj, r.global_paths.empty() ? std::vector<Vec2>{} : r.global_paths.front());
    nlohmann::json geo_paths = nlohmann::json::array();
    for (const auto& path : r.global_paths) geo_paths.push_back(geoPathToJson(proj, path));
    j["global_paths_geo"] = std::move(geo_paths);
  }
  return j;
}

void writeTrajectoryCsv(const SimResult& r, std::ostream& out, const std::optional<GeoOrigin>& origin) {
  if (!origin) {
    out << "t,x,y,heading,u,r\n";
    for (const TrajectorySample& s : r.trajectory)
      out << fmt::format("{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n", s.t, s.x, s.y, s.heading, s.u, s.r);
    return;
  }
  const std::vector<LatLon> geo = LocalProjection(*origin).toLatLon(trackPositions(r));
  out << "t,x,y,heading,u,r,lat,lon\n";
  for (std::size_t i = 0; i < r.trajectory.size(); ++i) {
    const TrajectorySample& s = r.trajectory[i];
    out << fmt::format("{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n", s.t, s.x, s.y, s.heading,
                       s.u, s.r, geo[i].lat, geo[i].lon);
  }
}

}  // namespace usvplan
