// Pictures of a fleet (fleet_plot.hpp): the map layers shared with the single-vessel pictures
// (canvas.hpp), then every vessel in its colour, its targets numbered in its order.
#include "usvplan/report/fleet_plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "picture_files.hpp"
#include "usvplan/report/sim_plot.hpp"

namespace usvplan {
namespace {

/// A vessel's start (hull triangle along its heading, in its colour, named) and goal (a star).
void drawVesselMarkers(Canvas& canvas, const FleetVessel& f, double heading, const Rgba& colour) {
  const MapLayout& L = canvas.layout();
  const double fs = L.options().font_size;
  if (f.goal) {
    canvas.circle(f.goal->position, f.goal->tolerance, colour.withAlpha(0.12), Stroke{colour, 1.5, {5, 3}});
    std::vector<Vec2> star;
    const Vec2 c = L.toPixel(f.goal->position);
    for (int k = 0; k < 10; ++k) star.push_back(c + Vec2::polar(k % 2 == 0 ? 11.0 : 4.5, -kPi / 2 + k * kPi / 5));
    canvas.polygonPx(star, colour, Stroke{{1, 1, 1, 1}, 1.2});
  }
  const Vec2 p = L.toPixel(f.start.position);
  canvas.polygonPx(hullTrianglePx(p, std::isfinite(heading) ? heading : 0.0, 26), colour, Stroke{{1, 1, 1, 1}, 1.5});
  canvas.text(p + Vec2{14, 20}, f.name, TextStyle{fs, colour, true, Align::Left, true});
}

std::vector<std::vector<std::string>> orderNames(const Scenario& s, const std::vector<std::vector<std::size_t>>& orders) {
  std::vector<std::vector<std::string>> out;
  for (const auto& o : orders) {
    out.emplace_back();
    for (std::size_t t : o) out.back().push_back(s.mission->targets[t].name);
  }
  return out;
}

std::string orderText(const std::vector<std::string>& order) {
  std::string s;
  for (const std::string& n : order) s += (s.empty() ? "" : " \u2192 ") + n;
  return s.empty() ? std::string("no target") : s;
}

std::string allocationLine(const FleetAllocation& a) {
  const mission::FleetResult& r = a.result;
  return fmt::format("allocation: {} ({}), lower bound {} s, gap {} %{}", mission::methodName(r.method),
                     r.objective == mission::FleetObjective::Total ? "total" : "makespan", formatNumber(r.lower_bound, 1),
                     formatNumber(100.0 * r.gap(), 2), r.proven_optimal ? ", proven optimal" : "");
}

void drawPlan(Canvas& canvas, const Scenario& s, const FleetPlan& plan) {
  const auto& opt = canvas.layout().options();
  const CurrentSummary current = drawCurrentLayer(canvas, s.current.get(), opt.current_time);
  drawIslandLayers(canvas, s.islands.polygons(), s.inflated_islands.polygons());
  canvas.beginLayer("paths", true);
  for (const FleetVesselPlan& v : plan.vessels)
    if (v.voyage.path.size() >= 2) canvas.polyline(v.voyage.path, Stroke{{1, 1, 1, 0.9}, 6.0});
  for (std::size_t v = 0; v < plan.vessels.size(); ++v) {
    const PlanResult& p = plan.vessels[v].voyage;
    if (p.path.size() < 2) continue;
    const Rgba c = palette::fleetColour(v);
    canvas.polyline(p.path, Stroke{p.feasible ? c : c.withAlpha(0.5), 3.0, p.feasible ? std::vector<double>{} : std::vector<double>{8, 6}});
  }
  canvas.endLayer();
  canvas.beginLayer("markers", true);
  for (std::size_t v = 0; v < s.fleet.size(); ++v) {
    const FleetVesselPlan& vp = plan.vessels[v];
    double heading = s.fleet[v].start.heading;
    if (!s.fleet[v].heading_given && vp.voyage.path.size() >= 2) heading = (vp.voyage.path[1] - vp.voyage.path[0]).angle();
    drawVesselMarkers(canvas, s.fleet[v], heading, palette::fleetColour(v));
  }
  canvas.endLayer();
  if (s.mission) drawFleetTargets(canvas, *s.mission, orderNames(s, plan.allocation.orders));
  drawFrame(canvas);

  const std::string name = s.name.empty() ? std::string{"scenario"} : s.name;
  std::vector<std::string> lines{fmt::format("{} vessels \u00b7 makespan {} s \u00b7 total {} s \u00b7 {}", s.fleet.size(),
                                             formatNumber(plan.makespan, 1), formatNumber(plan.total_time, 1),
                                             plan.feasible ? "every voyage feasible" : "NOT feasible: " + plan.message)};
  if (s.mission) lines.push_back(allocationLine(plan.allocation));
  drawTitle(canvas, fmt::format("{} \u2014 fleet plan ({})", name, plan.vessels.empty() ? "" : plan.vessels.front().voyage.planner),
            lines);

  if (opt.legend_width <= 0) return;
  canvas.beginLayer("legend");
  LegendWriter legend(canvas);
  legend.heading("Fleet");
  const auto names = s.mission ? orderNames(s, plan.allocation.orders) : std::vector<std::vector<std::string>>(s.fleet.size());
  for (std::size_t v = 0; v < plan.vessels.size(); ++v) {
    const FleetVesselPlan& vp = plan.vessels[v];
    legend.lineEntry(Stroke{palette::fleetColour(v), 3.0},
                     fmt::format("{}: {} s{}", vp.name, formatNumber(vp.total_time, 1), vp.voyage.feasible ? "" : " (infeasible)"),
                     orderText(names[v]));
  }
  legend.text("start, goal and targets in the vessel's colour,", true);
  legend.text("targets numbered in its order", true);
  legend.gap(8);
  legend.mapKey(current, s.goal.tolerance, opt.current_time, planningOutlineLabel(s.inflation, s.island_margins));
  canvas.endLayer();
}

void drawRun(Canvas& canvas, const Scenario& s, const FleetSimResult& r) {
  const MapLayout& L = canvas.layout();
  const auto& opt = L.options();
  double t_end = 0.0;
  for (const FleetVesselRun& v : r.vessels) t_end = std::max(t_end, runDuration(v.result));
  const CurrentSummary current = drawCurrentLayer(canvas, s.current.get(), opt.current_time);
  drawIslandLayers(canvas, s.islands.polygons(), s.inflated_islands.polygons());

  canvas.beginLayer("paths", true);  // each vessel's first plan, faint and dashed in its colour
  for (std::size_t v = 0; v < r.vessels.size(); ++v)
    if (!r.vessels[v].result.global_paths.empty())
      canvas.polyline(r.vessels[v].result.global_paths.front(), Stroke{palette::fleetColour(v).withAlpha(0.45), 2.0, {10, 6}});
  canvas.endLayer();

  canvas.beginLayer("ships", true);  // the threat ships over the run, hull at the end
  for (const Ship& ship : s.ships) {
    const auto samples = shipSamples(ship, t_end, 1.0);
    std::vector<Vec2> pts;
    for (const auto& smp : samples) pts.push_back(smp.position);
    canvas.polyline(pts, Stroke{palette::kShipEdge.withAlpha(0.8), 4.5});
    canvas.polyline(pts, Stroke{palette::kShip, 2.5});
    if (samples.empty()) continue;
    const auto& last = samples.back();
    canvas.polygonPx(hullTrianglePx(L.toPixel(last.position), last.heading, std::max(9.0, ship.radius * L.pixelsPerMetre() * 1.6)),
                     palette::kShip, Stroke{palette::kShipEdge, 1.5});
    if (L.bounds().contains(last.position))
      canvas.text(L.toPixel(last.position) + Vec2{12, -10}, ship.name,
                  TextStyle{opt.font_size, palette::kShipEdge, true, Align::Left, true});
  }
  canvas.endLayer();

  canvas.beginLayer("tracks", true);  // every vessel's track in its colour, over a dark rim
  for (std::size_t v = 0; v < r.vessels.size(); ++v) {
    const SimResult& res = r.vessels[v].result;
    std::vector<Vec2> track;
    for (const TrajectorySample& p : res.trajectory) track.push_back({p.x, p.y});
    canvas.polyline(track, Stroke{{0.05, 0.05, 0.05, 0.8}, 6.0});
    canvas.polyline(track, Stroke{palette::fleetColour(v), 3.5});
    if (!res.trajectory.empty()) {
      const auto& last = res.trajectory.back();
      canvas.polygonPx(hullTrianglePx(L.toPixel({last.x, last.y}), last.heading, std::max(10.0, s.fleet[v].vessel.radius * L.pixelsPerMetre() * 1.6)),
                       palette::fleetColour(v), Stroke{{0.05, 0.05, 0.05, 1}, 1.5});
    }
  }
  canvas.endLayer();

  canvas.beginLayer("encounters", true);
  const TextStyle label{std::max(12.0, opt.font_size * 0.8), palette::kText, false, Align::Left, true};
  for (std::size_t v = 0; v < r.vessels.size(); ++v) {
    const FleetVesselRun& run = r.vessels[v];
    for (const EncounterRecord& e : run.result.encounters) {
      if (!std::isfinite(e.t_cpa) || e.type == "none") continue;
      const auto own = ownPositionAt(run.result.trajectory, e.t_cpa);
      std::optional<Vec2> other;
      if (const Ship* ship = findShip(s, e.ship)) other = ship->at(e.t_cpa).position;
      for (std::size_t u = 0; u < r.vessels.size(); ++u)
        if (r.vessels[u].name == e.ship && u > v)  // a pair of vessels: drawn once, from the first
          other = ownPositionAt(r.vessels[u].result.trajectory, std::min(e.t_cpa, runDuration(r.vessels[u].result)));
      if (!own || !other) continue;
      canvas.segment(*own, *other, Stroke{palette::kCpa, 1.5, {4, 3}});
      canvas.text(L.toPixel((*own + *other) * 0.5) + Vec2{10, -8},
                  fmt::format("{}\u2013{} {} m{}", run.name, e.ship, formatNumber(e.cpa, 0), e.compliant ? "" : " \u2716"),
                  label);
    }
    for (const CollisionEvent& c : run.result.collision_events) {
      if (!c.position.finite()) continue;
      const Vec2 p = L.toPixel(c.position);
      canvas.circlePx(p, 11, palette::kCollision.withAlpha(0.2), Stroke{palette::kCollision, 2.5});
      canvas.text(p + Vec2{14, 16}, fmt::format("collision: {} / {} @ {} s", run.name, c.with, formatNumber(c.t, 1)),
                  TextStyle{label.size, palette::kCollision, true, Align::Left, true});
    }
  }
  canvas.endLayer();

  canvas.beginLayer("markers", true);
  for (std::size_t v = 0; v < s.fleet.size(); ++v) {
    const auto& tr = r.vessels[v].result.trajectory;
    drawVesselMarkers(canvas, s.fleet[v], tr.empty() ? s.fleet[v].start.heading : tr.front().heading, palette::fleetColour(v));
  }
  canvas.endLayer();
  if (s.mission) {
    std::vector<std::vector<std::string>> orders;
    for (const FleetVesselRun& v : r.vessels) orders.push_back(v.order);
    drawFleetTargets(canvas, *s.mission, orders);
  }
  drawFrame(canvas);

  int encounters = 0, compliant = 0;
  for (const FleetVesselRun& v : r.vessels)
    for (const EncounterRecord& e : v.result.encounters)
      if (e.type != "none") {
        ++encounters;
        compliant += e.compliant ? 1 : 0;
      }
  const std::string name = s.name.empty() ? std::string{"scenario"} : s.name;
  std::vector<std::string> lines{
      fmt::format("{} \u00b7 makespan {} s \u00b7 total {} s \u00b7 collisions {} ({} between vessels) \u00b7 encounters {} "
                  "compliant of {}",
                  r.reached_goal ? "every vessel at its end" : "NOT every vessel at its end", formatNumber(r.makespan, 1),
                  formatNumber(r.total_time, 1), r.collisions, r.fleet_collisions, compliant, encounters)};
  if (s.mission) lines.push_back(allocationLine(r.allocation));
  drawTitle(canvas, fmt::format("{} \u2014 fleet simulation: global {}, local {}, seed {}", name, r.global_planner,
                                r.local_planner, r.seed),
            lines);

  if (opt.legend_width <= 0) return;
  canvas.beginLayer("legend");
  LegendWriter legend(canvas);
  legend.heading("Fleet");
  for (std::size_t v = 0; v < r.vessels.size(); ++v) {
    const FleetVesselRun& run = r.vessels[v];
    legend.lineEntry(Stroke{palette::fleetColour(v), 3.5},
                     fmt::format("{}: {} s, {} collision(s){}", run.name, formatNumber(run.total_time, 1), run.result.collisions,
                                 run.result.reached_goal ? "" : ", end NOT reached"),
                     orderText(run.order));
  }
  legend.lineEntry(Stroke{palette::fleetColour(0).withAlpha(0.45), 2.0, {10, 6}}, "first plan (dashed, vessel's colour)");
  legend.text("start, goal and targets in the vessel's colour,", true);
  legend.text("targets numbered in its order", true);
  legend.lineEntry(Stroke{palette::kShip, 2.5}, "threat ship track", "hull at the end of the run");
  legend.lineEntry(Stroke{palette::kCpa, 1.5, {4, 3}}, "closest point of approach (\u2716: not compliant)");
  if (encounters > 0) {
    legend.gap(4);
    legend.heading("Encounters");
    for (const FleetVesselRun& v : r.vessels)
      for (const EncounterRecord& e : v.result.encounters)
        if (e.type != "none")
          legend.text(fmt::format("{}\u2013{} {}: CPA {} m @ {} s{}", v.name, e.ship, e.type, formatNumber(e.cpa, 1),
                                  formatNumber(e.t_cpa, 1), e.compliant ? "" : " \u2716 not compliant"),
                      true);
  }
  legend.gap(8);
  legend.mapKey(current, s.goal.tolerance, opt.current_time, planningOutlineLabel(s.inflation, s.island_margins));
  canvas.endLayer();
}

}  // namespace

void drawFleetPlanPictures(const Scenario& s, const FleetPlan& plan, const std::string& svg, const std::string& png,
                           const PictureOptions& options) {
  detail::drawToFiles(MapLayout(s.bounds, options), svg, png, [&](Canvas& canvas) { drawPlan(canvas, s, plan); });
}

void drawFleetSimulationPictures(const Scenario& s, const FleetSimResult& r, const std::string& svg, const std::string& png,
                                 const PictureOptions& options) {
  detail::drawToFiles(MapLayout(s.bounds, options), svg, png, [&](Canvas& canvas) { drawRun(canvas, s, r); });
}

}  // namespace usvplan
