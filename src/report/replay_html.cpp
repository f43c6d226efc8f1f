// usvplan simulate --html: one self-contained page that replays the run on a <canvas>. The run
// is embedded as JSON (the template's data slot); the page needs no network.
#include <fmt/format.h>

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/linestring.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "replay_template.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/report/canvas.hpp"
#include "usvplan/report/fleet_plot.hpp"
#include "usvplan/report/sim_plot.hpp"

namespace usvplan {

namespace {

using nlohmann::json;

constexpr double kShipSampleDt = 0.5;      // s between embedded ship positions (linear between)
constexpr double kMaxShipSamples = 60000;  // all ships together: a long voyage samples them sparser
constexpr double kOutlineDetail = 1.0 / 5000.0;  // of the map's longer side (a fifth of a pixel on a 1000 px page)
constexpr double kSnapshotPeriod = 5.0;    // s between current snapshots of a time-varying field
constexpr int kMaxSnapshots = 120;         // longer runs space their snapshots further apart
constexpr int kCurrentGrid = 25;           // snapshot grid along the longer side

/// Rounds to `digits` decimals (smaller file); non-finite values become JSON null.
json num(double v, int digits) {
  if (!std::isfinite(v)) return nullptr;
  const double f = std::pow(10.0, digits);
  return std::round(v * f) / f;
}

json point(Vec2 p) { return json::array({num(p.x, 2), num(p.y, 2)}); }

json polyline(const std::vector<Vec2>& pts) {
  json a = json::array();
  for (const auto& p : pts)
    if (p.finite()) a.push_back(point(p));
  return a;
}

/// An outline as drawn: Douglas–Peucker to `tolerance` m first. A full-resolution chart with a
/// margin in metres (arcs round every vertex) is otherwise most of a replay page's size; on a
/// 1 km scene the tolerance is 20 cm. The page draws the whole map, never zoomed.
json drawnOutline(const std::vector<Vec2>& pts, double tolerance) {
  namespace bg = boost::geometry;
  using BPoint = bg::model::d2::point_xy<double>;
  bg::model::linestring<BPoint> line, kept;
  for (const auto& p : pts)
    if (p.finite()) line.emplace_back(p.x, p.y);
  if (line.size() < 4) return polyline(pts);
  bg::simplify(line, kept, tolerance);
  if (kept.size() < 3) return polyline(pts);  // an islet below the detail keeps its shape
  std::vector<Vec2> out;
  out.reserve(kept.size());
  for (const BPoint& q : kept) out.push_back({q.x(), q.y()});
  return polyline(out);
}

json currentSnapshots(const Scenario& s, double duration) {
  if (!s.current) return nullptr;
  const Bounds& b = s.bounds;
  const double longer = std::max(b.width(), b.height());
  const int nx = std::max(2, static_cast<int>(std::round(kCurrentGrid * b.width() / longer)));
  const int ny = std::max(2, static_cast<int>(std::round(kCurrentGrid * b.height() / longer)));
  const double dx = b.width() / nx, dy = b.height() / ny;
  std::vector<double> times{0.0};
  if (s.current->timeVarying()) {
    const double period = std::max(kSnapshotPeriod, duration / kMaxSnapshots);
    for (double t = period; t <= duration + 1e-9; t += period) times.push_back(t);
  }
  json us = json::array(), vs = json::array();
  double vmax = 0.0;
  for (double t : times) {
    json u = json::array(), v = json::array();
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        const Vec2 p{b.min.x + (i + 0.5) * dx, b.min.y + (j + 0.5) * dy};
        Vec2 c = s.current->hasData(p, t) ? s.current->at(p, t) : Vec2{};
        if (!c.finite()) c = {};
        vmax = std::max(vmax, c.norm());
        u.push_back(num(c.x, 3));
        v.push_back(num(c.y, 3));
      }
    }
    us.push_back(std::move(u));
    vs.push_back(std::move(v));
  }
  if (!(vmax > 1e-9)) return nullptr;  // calm water
  json times_j = json::array();
  for (double t : times) times_j.push_back(num(t, 3));
  return {{"nx", nx}, {"ny", ny}, {"x0", num(b.min.x + dx / 2, 3)}, {"y0", num(b.min.y + dy / 2, 3)},
          {"dx", num(dx, 4)}, {"dy", num(dy, 4)}, {"times", times_j}, {"u", us}, {"v", vs},
          {"vmax", num(niceCeil(vmax), 3)}};
}

/// A run's track for the page: t, x, y, heading, u and the speed over ground per step; `sog_max`
/// gets the fastest.
json trackJson(const SimResult& r, double& sog_max) {
  json own = {{"t", json::array()}, {"x", json::array()}, {"y", json::array()}, {"heading", json::array()},
              {"u", json::array()}, {"sog", json::array()}};
  for (const auto& p : r.trajectory) {
    if (!std::isfinite(p.t) || !std::isfinite(p.x) || !std::isfinite(p.y)) continue;
    own["t"].push_back(num(p.t, 3));
    own["x"].push_back(num(p.x, 2));
    own["y"].push_back(num(p.y, 2));
    own["heading"].push_back(num(std::isfinite(p.heading) ? p.heading : 0.0, 4));
    own["u"].push_back(num(p.u, 3));
  }
  for (double v : speedOverGround(r.trajectory)) {
    own["sog"].push_back(num(v, 3));
    if (std::isfinite(v)) sog_max = std::max(sog_max, v);
  }
  return own;
}

json shipsJson(const Scenario& s, double duration) {
  json ships = json::array();
  // 0.5 s between samples, or sparser when the ships would hold more than kMaxShipSamples in all
  // (the archipelago's 20 ships over 9182 s: 1.6 s, 9.5 -> 2.9 MB of the page).
  const double dt = std::max(kShipSampleDt, duration * static_cast<double>(s.ships.size()) / kMaxShipSamples);
  for (const auto& ship : s.ships) {
    json x = json::array(), y = json::array(), h = json::array();
    for (const auto& smp : shipSamples(ship, duration, dt)) {
      x.push_back(num(smp.position.x, 2));
      y.push_back(num(smp.position.y, 2));
      h.push_back(num(smp.heading, 4));
    }
    ships.push_back({{"name", ship.name}, {"radius", num(ship.radius, 2)}, {"dt", dt},
                     {"x", x}, {"y", y}, {"heading", h}});
  }
  return ships;
}

/// The page's map for a run of `duration` s: name, bounds, islands and their inflated outlines,
/// the scenario's start and goal (the same for one vessel's run and a fleet's).
json mapData(const Scenario& s, double duration) {
  json d;
  d["format"] = 1;
  d["name"] = s.name.empty() ? std::string{"scenario"} : s.name;
  d["description"] = s.description;
  d["duration"] = num(duration, 3);
  d["bounds"] = {{"min", point(s.bounds.min)}, {"max", point(s.bounds.max)}};
  const double detail = kOutlineDetail * std::max(s.bounds.width(), s.bounds.height());
  d["islands"] = json::array();
  for (const auto& p : s.islands.polygons()) d["islands"].push_back(drawnOutline(p, detail));
  d["inflated"] = json::array();
  for (const auto& p : s.inflated_islands.polygons()) d["inflated"].push_back(drawnOutline(p, detail));
  d["inflated_label"] = planningOutlineLabel(s.inflation, s.island_margins);
  d["start"] = {{"position", point(s.start.position)}, {"heading", num(s.start.heading, 4)}};
  d["goal"] = {{"position", point(s.goal.position)}, {"tolerance", num(s.goal.tolerance, 2)}};
  return d;
}

json replayData(const Scenario& s, const SimResult& r) {
  const double duration = runDuration(r);
  json d = mapData(s, duration);
  // A mission's targets, numbered in visiting order (as the pictures number them).
  d["targets"] = json::array();
  if (s.mission)
    for (const MissionTarget& t : s.mission->targets) {
      int number = 0;
      if (r.mission)
        for (std::size_t k = 0; k < r.mission->order.size(); ++k)
          if (r.mission->order[k] == t.name) number = static_cast<int>(k) + 1;
      d["targets"].push_back({{"name", t.name}, {"position", point(t.position)}, {"tolerance", num(t.tolerance, 2)},
                              {"dwell", num(t.dwell, 1)}, {"number", number}});
    }
  d["vessel_radius"] = num(s.vessel.radius, 2);

  double sog_max = 0.0;
  d["own"] = trackJson(r, sog_max);
  d["sog_max"] = num(sog_max > 0 ? niceCeil(sog_max) : 1.0, 3);
  d["ships"] = shipsJson(s, duration);
  d["global_paths"] = json::array();
  for (const auto& p : r.global_paths) d["global_paths"].push_back(polyline(p));
  d["current"] = currentSnapshots(s, duration);

  d["encounters"] = json::array();
  for (const auto& e : r.encounters) {
    const Ship* ship = findShip(s, e.ship);
    const auto own_at = ownPositionAt(r.trajectory, e.t_cpa);
    d["encounters"].push_back({{"ship", e.ship}, {"type", e.type}, {"cpa", num(e.cpa, 2)}, {"t_cpa", num(e.t_cpa, 3)},
                               {"side", e.side}, {"compliant", e.compliant}, {"reason", e.reason},
                               {"own", own_at ? point(*own_at) : json(nullptr)},
                               {"other", ship && std::isfinite(e.t_cpa) ? point(ship->at(e.t_cpa).position) : json(nullptr)}});
  }
  d["collisions"] = json::array();
  for (const auto& c : r.collision_events)
    d["collisions"].push_back({{"t", num(c.t, 3)}, {"with", c.with}, {"ship", c.ship},
                               {"position", c.position.finite() ? point(c.position) : json(nullptr)}});
  json closest = json::array();
  for (const auto& [name, dist] : r.closest_ship_distance) closest.push_back({name, num(dist, 2)});
  d["metrics"] = {{"global_planner", r.global_planner}, {"local_planner", r.local_planner}, {"seed", r.seed},
                  {"reached_goal", r.reached_goal}, {"sailing_time", num(r.sailing_time, 3)},
                  {"path_length", num(r.path_length, 2)}, {"collisions", r.collisions},
                  {"compute_time", num(r.compute_time, 4)}, {"global_compute_time", num(r.global_compute_time, 4)},
                  {"local_compute_time", num(r.local_compute_time, 4)}, {"replans", r.replans},
                  {"closest_ship_distance", closest}, {"message", r.message}};
  d["palette"] = {{"viridis", viridisStops()}, {"plasma", plasmaStops()}, {"island", cssHex(palette::kIslandFill)},
                  {"current_alpha", kCurrentAlpha}};
  return d;
}

/// The page's data for a fleet's run: the single-run fields (own = the first vessel's track, so
/// the page's own-ship code has a track), and `fleet`: every vessel's track, planned voyage,
/// start, goal and colour; targets in their vessel's colour and order; encounters by vessel.
json fleetReplayData(const Scenario& s, const FleetSimResult& r) {
  double duration = 0.0;
  for (const FleetVesselRun& v : r.vessels) duration = std::max(duration, runDuration(v.result));
  json d = mapData(s, duration);
  d["targets"] = json::array();
  if (s.mission)
    for (const MissionTarget& t : s.mission->targets) {
      int number = 0;
      json colour = nullptr, vessel = nullptr;
      for (std::size_t v = 0; v < r.vessels.size(); ++v)
        for (std::size_t k = 0; k < r.vessels[v].order.size(); ++k)
          if (r.vessels[v].order[k] == t.name) {
            number = static_cast<int>(k) + 1;
            colour = cssHex(palette::fleetColour(v));
            vessel = r.vessels[v].name;
          }
      d["targets"].push_back({{"name", t.name}, {"position", point(t.position)}, {"tolerance", num(t.tolerance, 2)},
                              {"dwell", num(t.dwell, 1)}, {"number", number}, {"colour", colour}, {"vessel", vessel}});
    }
  d["vessel_radius"] = num(s.fleet.empty() ? s.vessel.radius : s.fleet.front().vessel.radius, 2);
  double sog_max = 0.0;
  json fleet = json::array();
  for (std::size_t v = 0; v < r.vessels.size(); ++v) {
    const FleetVesselRun& run = r.vessels[v];
    json track = trackJson(run.result, sog_max);
    if (v == 0) d["own"] = track;
    const FleetVessel& f = s.fleet[v];
    track["name"] = run.name;
    track["colour"] = cssHex(palette::fleetColour(v));
    track["radius"] = num(f.vessel.radius, 2);
    track["path"] = polyline(run.result.global_paths.empty() ? std::vector<Vec2>{} : run.result.global_paths.front());
    const TrajectorySample* first = run.result.trajectory.empty() ? nullptr : &run.result.trajectory.front();
    track["start"] = {{"position", point(f.start.position)}, {"heading", num(first ? first->heading : f.start.heading, 4)}};
    track["goal"] = f.goal ? json{{"position", point(f.goal->position)}, {"tolerance", num(f.goal->tolerance, 2)}} : json(nullptr);
    fleet.push_back(std::move(track));
  }
  if (!d.contains("own")) d["own"] = trackJson(SimResult{}, sog_max);
  d["sog_max"] = num(sog_max > 0 ? niceCeil(sog_max) : 1.0, 3);
  d["ships"] = shipsJson(s, duration);
  d["global_paths"] = json::array();
  d["current"] = currentSnapshots(s, duration);
  auto vesselAt = [&](const std::string& name, double t) -> std::optional<Vec2> {
    for (const FleetVesselRun& v : r.vessels)
      if (v.name == name) return ownPositionAt(v.result.trajectory, std::min(t, runDuration(v.result)));
    return std::nullopt;
  };
  d["encounters"] = json::array();
  d["collisions"] = json::array();
  json closest = json::array();
  for (const FleetVesselRun& v : r.vessels) {
    for (const auto& e : v.result.encounters) {
      if (e.type == "none") continue;  // never a risk: every pair of vessels would be listed twice
      const Ship* ship = findShip(s, e.ship);
      const auto own_at = ownPositionAt(v.result.trajectory, e.t_cpa);
      std::optional<Vec2> other;
      if (ship && std::isfinite(e.t_cpa)) other = ship->at(e.t_cpa).position;
      else if (std::isfinite(e.t_cpa)) other = vesselAt(e.ship, e.t_cpa);
      d["encounters"].push_back({{"vessel", v.name}, {"ship", e.ship}, {"type", e.type}, {"cpa", num(e.cpa, 2)},
                                 {"t_cpa", num(e.t_cpa, 3)}, {"side", e.side}, {"compliant", e.compliant},
                                 {"reason", e.reason}, {"own", own_at ? point(*own_at) : json(nullptr)},
                                 {"other", other ? point(*other) : json(nullptr)}});
    }
    for (const auto& c : v.result.collision_events)
      d["collisions"].push_back({{"t", num(c.t, 3)}, {"with", v.name + " / " + c.with}, {"ship", c.ship},
                                 {"position", c.position.finite() ? point(c.position) : json(nullptr)}});
    for (const auto& [name, dist] : v.result.closest_ship_distance) closest.push_back({v.name + " / " + name, num(dist, 2)});
  }
  const auto secs = [](double v) { return std::isfinite(v) ? formatNumber(v, 1) + " s" : std::string("\u2013"); };
  json rows = json::array();
  rows.push_back({"all vessels at their end", r.reached_goal ? "yes" : "no", !r.reached_goal});
  rows.push_back({"makespan", secs(r.makespan)});
  rows.push_back({"total time", secs(r.total_time)});
  rows.push_back({"collisions", std::to_string(r.collisions) + " (" + std::to_string(r.fleet_collisions) + " between vessels)",
                  r.collisions > 0});
  rows.push_back({"allocation", std::string(mission::methodName(r.allocation.result.method)) +
                                    (r.allocation.result.proven_optimal ? ", proven optimal" : "")});
  for (const FleetVesselRun& v : r.vessels) {
    std::string order;
    for (const std::string& n : v.order) order += (order.empty() ? "" : " \u2192 ") + n;
    rows.push_back({v.name, secs(v.total_time) + ", " + std::to_string(v.result.collisions) + " collision(s)" +
                                (order.empty() ? "" : ": " + order),
                    !v.result.reached_goal || v.result.collisions > 0});
  }
  d["metrics"] = {{"global_planner", r.global_planner}, {"local_planner", r.local_planner}, {"seed", r.seed},
                  {"reached_goal", r.reached_goal}, {"sailing_time", num(r.makespan, 3)}, {"collisions", r.collisions},
                  {"replans", 0}, {"closest_ship_distance", closest}, {"message", r.message}, {"rows", rows}};
  d["palette"] = {{"viridis", viridisStops()}, {"plasma", plasmaStops()}, {"island", cssHex(palette::kIslandFill)},
                  {"current_alpha", kCurrentAlpha}};
  d["fleet"] = std::move(fleet);
  return d;
}

/// The page: head, the data (escaped for a script element), tail.
void writePage(const json& page, const std::string& file) {
  // Invalid UTF-8 in a name is replaced rather than thrown on. '<' becomes \u003c and '/'
  // becomes \/ (both valid JSON), so neither "</script>" nor "<!--" nor URL-looking text can
  // appear inside the script element.
  std::string data = page.dump(-1, ' ', false, json::error_handler_t::replace);
  std::string escaped;
  escaped.reserve(data.size() + data.size() / 50);
  for (char c : data) {
    if (c == '/') escaped += "\\/";
    else if (c == '<') escaped += "\\u003c";
    else escaped += c;
  }
  std::ofstream out(file, std::ios::binary);
  if (out) out << replay::kReplayHead << escaped << replay::kReplayTail;
  if (!out) throw InputError(file, "", "cannot write the HTML replay");
}

}  // namespace

void writeReplayHtml(const Scenario& s, const SimResult& r, const std::string& file) { writePage(replayData(s, r), file); }

void writeFleetReplayHtml(const Scenario& s, const FleetSimResult& r, const std::string& file) {
  writePage(fleetReplayData(s, r), file);
}

}  // namespace usvplan
