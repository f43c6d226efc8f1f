// Pictures of a simulation run (usvplan simulate --svg/--png): the global path(s), the own
// track coloured by speed over ground, the threat ships' tracks with time ticks, the closest
// approaches and the collisions, over the current and the islands.
#include "usvplan/report/sim_plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "picture_files.hpp"

namespace usvplan {

double runDuration(const SimResult& r) {
  if (!r.trajectory.empty() && std::isfinite(r.trajectory.back().t)) return std::max(0.0, r.trajectory.back().t);
  if (std::isfinite(r.sailing_time)) return std::max(0.0, r.sailing_time);
  return 0.0;
}

std::optional<Vec2> ownPositionAt(const std::vector<TrajectorySample>& tr, double t) {
  if (tr.empty() || !std::isfinite(t) || t < tr.front().t || t > tr.back().t) return std::nullopt;
  const auto it = std::lower_bound(tr.begin(), tr.end(), t, [](const TrajectorySample& s, double v) { return s.t < v; });
  if (it == tr.begin()) return Vec2{it->x, it->y};
  const auto& b = *it;
  const auto& a = *(it - 1);
  const double f = b.t > a.t ? (t - a.t) / (b.t - a.t) : 1.0;
  return Vec2{a.x + (b.x - a.x) * f, a.y + (b.y - a.y) * f};
}

std::vector<double> speedOverGround(const std::vector<TrajectorySample>& tr) {
  std::vector<double> v;
  for (std::size_t i = 1; i < tr.size(); ++i) {
    const double dt = tr[i].t - tr[i - 1].t;
    v.push_back(dt > 0 ? std::hypot(tr[i].x - tr[i - 1].x, tr[i].y - tr[i - 1].y) / dt : NAN);
  }
  return v;
}

std::vector<ShipSample> shipSamples(const Ship& ship, double t_end, double dt) {
  std::vector<ShipSample> out;
  if (!std::isfinite(t_end) || t_end < 0 || !(dt > 0)) return out;
  double heading = 0.0;
  bool have_heading = false;
  const auto n = static_cast<std::size_t>(std::ceil(t_end / dt - 1e-9));
  for (std::size_t k = 0; k <= n; ++k) {
    const double t = std::min(t_end, k * dt);
    const ShipState st = ship.at(t);
    if (st.velocity.norm() > 1e-9) {
      heading = st.velocity.angle();
      if (!have_heading)  // a ship that stands still at first takes its first course
        for (auto& o : out) o.heading = heading;
      have_heading = true;
    }
    out.push_back({t, st.position, heading});
  }
  return out;
}

const Ship* findShip(const Scenario& s, const std::string& name) {
  for (const auto& ship : s.ships)
    if (ship.name == name) return &ship;
  return nullptr;
}

namespace {

/// s between time ticks on every track: 10 s on the paper's ~2 min runs, else the first of
/// 10, 20, 30, 60 s, 2, 5, 10, 15, 30 min, 1, 2, 3, 6, 12 h giving at most 15 ticks (a 4 h coast run
/// ticked every 10 s is a smear of labels). Every third tick is labelled.
double tickPeriod(double t_end) {
  for (double p : {10.0, 20.0, 30.0, 60.0, 120.0, 300.0, 600.0, 900.0, 1800.0, 3600.0, 7200.0, 10800.0, 21600.0, 43200.0})
    if (t_end / p <= 15.0) return p;
  return 86400.0;
}
constexpr int kSogLevels = 48;         // colour steps of the own track (runs of one colour share a path)

void drawTicks(Canvas& canvas, const std::function<std::optional<Vec2>(double)>& at, double t_end,
               const Rgba& colour, bool label_left) {
  const MapLayout& L = canvas.layout();
  const double fs = std::max(12.0, L.options().font_size * 0.8);
  const double period = tickPeriod(t_end), label_period = 3.0 * period;
  for (double t = period; t <= t_end + 1e-9; t += period) {
    const auto p = at(t);
    const auto q = at(std::min(t + 0.5, t_end));
    const auto r = at(std::max(t - 0.5, 0.0));
    if (!p || !q || !r) continue;
    const Vec2 pp = L.toPixel(*p);
    Vec2 dir = L.toPixel(*q) - L.toPixel(*r);
    if (!(dir.norm() > 1e-9)) continue;  // not moving: no direction for a tick
    dir = dir.normalized();
    const Vec2 n = dir.perp();
    canvas.polylinePx({pp - n * 6, pp + n * 6}, Stroke{colour, 2.0, {}, false});
    const bool labelled = std::fmod(t + 1e-6, label_period) < 1e-3;
    if (labelled) {
      const Vec2 side = label_left ? n * -1.0 : n;
      const Vec2 at_px = pp + side * 16 + Vec2{0, fs * 0.35};
      canvas.text(at_px, formatNumber(t, 0) + " s", TextStyle{fs, palette::kText, false, Align::Centre, true});
    }
  }
}

void drawRun(Canvas& canvas, const Scenario& s, const SimResult& r) {
  const MapLayout& L = canvas.layout();
  const auto& opt = L.options();
  const double t_end = runDuration(r);
  const CurrentSummary current = drawCurrentLayer(canvas, s.current.get(), opt.current_time);
  drawIslandLayers(canvas, s.islands.polygons(), s.inflated_islands.polygons());

  // Global paths, faint: the first plan, then each replan fainter still.
  canvas.beginLayer("paths", true);
  for (std::size_t i = r.global_paths.size(); i-- > 0;) {
    const bool first = i == 0;
    canvas.polyline(r.global_paths[i], Stroke{first ? Rgba{0.05, 0.15, 0.55, 0.55} : Rgba{0.05, 0.15, 0.55, 0.28},
                                              first ? 2.5 : 1.5, {10, 6}});
  }
  canvas.endLayer();

  // Threat ships: track over the run, ticks every 10 s, hull at the end, name at the entry.
  canvas.beginLayer("ships", true);
  for (const auto& ship : s.ships) {
    const auto samples = shipSamples(ship, t_end, 1.0);
    std::vector<Vec2> pts;
    for (const auto& smp : samples) pts.push_back(smp.position);
    canvas.polyline(pts, Stroke{palette::kShipEdge.withAlpha(0.8), 4.5});
    canvas.polyline(pts, Stroke{palette::kShip, 2.5});
    drawTicks(canvas, [&](double t) { return std::optional<Vec2>{ship.at(t).position}; }, t_end, palette::kShipEdge, true);
    if (!samples.empty()) {
      const auto& last = samples.back();
      const double hull = std::max(9.0, ship.radius * L.pixelsPerMetre() * 1.6);
      canvas.polygonPx(hullTrianglePx(L.toPixel(last.position), last.heading, hull), palette::kShip,
                       Stroke{palette::kShipEdge, 1.5});
      canvas.circle(samples.front().position, std::max(ship.radius, 2.0 / L.pixelsPerMetre()), palette::kShip,
                    Stroke{palette::kShipEdge, 1.0});
      // Name where the ship is first seen in the map (ships often sail in from outside) and
      // beside its hull at the end; kept inside the map.
      const TextStyle name_style{opt.font_size, palette::kShipEdge, true, Align::Left, true};
      const double w = canvas.textWidth(ship.name, name_style);
      const auto& m = L.mapBox();
      auto putName = [&](Vec2 world) {
        if (!L.bounds().contains(world)) return;
        Vec2 p = L.toPixel(world) + Vec2{12, -10};
        p.x = std::clamp(p.x, m.x + 4, m.x + m.w - w - 4);
        p.y = std::clamp(p.y, m.y + opt.font_size + 4, m.y + m.h - 6);
        canvas.text(p, ship.name, name_style);
      };
      for (const auto& smp : samples) {
        if (L.bounds().contains(smp.position)) {
          putName(smp.position);
          break;
        }
      }
      if (distance(samples.front().position, last.position) * L.pixelsPerMetre() > 60) putName(last.position);
    }
  }
  canvas.endLayer();

  // Own track, coloured by speed over ground between successive samples.
  const auto sog = speedOverGround(r.trajectory);
  double sog_max = 0.0;
  for (double v : sog) if (std::isfinite(v)) sog_max = std::max(sog_max, v);
  const double sog_top = sog_max > 0 ? niceCeil(sog_max) : 1.0;
  canvas.beginLayer("track", true);
  {
    std::vector<Vec2> all;
    for (const auto& p : r.trajectory) all.push_back({p.x, p.y});
    canvas.polyline(all, Stroke{{0.05, 0.05, 0.05, 0.85}, 6.5});
    std::size_t i = 1;
    while (i < r.trajectory.size()) {
      const int level = std::isfinite(sog[i - 1]) ? std::clamp(static_cast<int>(sog[i - 1] / sog_top * kSogLevels), 0, kSogLevels - 1) : -1;
      std::vector<Vec2> run{{r.trajectory[i - 1].x, r.trajectory[i - 1].y}};
      std::size_t j = i;
      while (j < r.trajectory.size()) {
        const int lj = std::isfinite(sog[j - 1]) ? std::clamp(static_cast<int>(sog[j - 1] / sog_top * kSogLevels), 0, kSogLevels - 1) : -1;
        if (lj != level) break;
        run.push_back({r.trajectory[j].x, r.trajectory[j].y});
        ++j;
      }
      canvas.polyline(run, Stroke{level < 0 ? Rgba{0.5, 0.5, 0.5, 1} : plasma((level + 0.5) / kSogLevels), 3.5});
      i = j;
    }
    drawTicks(canvas, [&](double t) { return ownPositionAt(r.trajectory, t); }, t_end, {1, 1, 1, 1}, false);
    if (!r.trajectory.empty()) {
      const auto& last = r.trajectory.back();
      const double hull = std::max(10.0, s.vessel.radius * L.pixelsPerMetre() * 1.6);
      canvas.polygonPx(hullTrianglePx(L.toPixel({last.x, last.y}), last.heading, hull), plasma(0.5),
                       Stroke{{0.05, 0.05, 0.05, 1}, 1.5});
    }
  }
  canvas.endLayer();

  // Closest approaches and collisions.
  canvas.beginLayer("encounters", true);
  const TextStyle label{std::max(12.0, opt.font_size * 0.87), palette::kText, false, Align::Left, true};
  for (const auto& e : r.encounters) {
    const Ship* ship = findShip(s, e.ship);
    const auto own = ownPositionAt(r.trajectory, e.t_cpa);
    if (!ship || !own || !std::isfinite(e.t_cpa)) continue;
    const Vec2 other = ship->at(e.t_cpa).position;
    canvas.segment(*own, other, Stroke{palette::kCpa, 1.5, {4, 3}});
    canvas.circle(*own, std::max(s.vessel.radius, 3.0 / L.pixelsPerMetre()), std::nullopt, Stroke{palette::kCpa, 1.5});
    canvas.circle(other, std::max(ship->radius, 3.0 / L.pixelsPerMetre()), std::nullopt, Stroke{palette::kCpa, 1.5});
    const Vec2 mid = L.toPixel((*own + other) * 0.5);
    canvas.text(mid + Vec2{10, -8}, fmt::format("{} CPA {} m @ {} s", e.ship, formatNumber(e.cpa, 1), formatNumber(e.t_cpa, 1)), label);
  }
  for (const auto& c : r.collision_events) {
    if (!c.position.finite()) continue;
    const Vec2 p = L.toPixel(c.position);
    canvas.circlePx(p, 11, palette::kCollision.withAlpha(0.2), Stroke{palette::kCollision, 2.5});
    canvas.polylinePx({p + Vec2{-7, -7}, p + Vec2{7, 7}}, Stroke{palette::kCollision, 3.0});
    canvas.polylinePx({p + Vec2{-7, 7}, p + Vec2{7, -7}}, Stroke{palette::kCollision, 3.0});
    canvas.text(p + Vec2{14, 16}, fmt::format("collision: {} @ {} s", c.with, formatNumber(c.t, 1)),
                TextStyle{label.size, palette::kCollision, true, Align::Left, true});
  }
  canvas.endLayer();

  drawStartGoal(canvas, s.start.position, s.start.heading, s.goal.position, s.goal.tolerance);
  if (s.mission) drawMissionTargets(canvas, *s.mission, r.mission ? r.mission->order : std::vector<std::string>{});
  drawFrame(canvas);

  const std::string name = s.name.empty() ? std::string{"scenario"} : s.name;
  std::vector<std::string> lines;
  lines.push_back(fmt::format("{} \u00b7 sailing time {} s \u00b7 sailed {} m \u00b7 collisions {} \u00b7 replans {} \u00b7 compute {} s",
                              r.reached_goal ? "goal reached" : "goal NOT reached", formatNumber(r.sailing_time, 1),
                              formatNumber(r.path_length, 1), r.collisions, r.replans, formatNumber(r.compute_time, 2)));
  std::string second;
  for (const auto& [ship, d] : r.closest_ship_distance)
    second += fmt::format("{}{} closest {} m", second.empty() ? "" : " \u00b7 ", ship, formatNumber(d, 1));
  if (!r.message.empty()) second += (second.empty() ? "" : " \u00b7 ") + r.message;
  if (!second.empty()) lines.push_back(second);
  drawTitle(canvas, fmt::format("{} \u2014 simulation: global {}, local {}, seed {}", name, r.global_planner, r.local_planner, r.seed),
            lines);

  if (opt.legend_width <= 0) return;
  canvas.beginLayer("legend");
  LegendWriter legend(canvas);
  legend.heading("Run");
  legend.lineEntry(Stroke{{0.05, 0.15, 0.55, 0.55}, 2.5, {10, 6}}, fmt::format("global path (global: {})", r.global_planner),
                   r.global_paths.size() > 1 ? fmt::format("fainter: {} replans", r.global_paths.size() - 1) : std::string{});
  legend.lineEntry(Stroke{plasma(0.6), 3.5}, fmt::format("own track (local: {}), ticks every {} s", r.local_planner, formatNumber(tickPeriod(t_end), 0)));
  legend.colourBar("own speed over ground (m/s)", sog_top, plasma, 1.0);
  legend.lineEntry(Stroke{palette::kShip, 2.5}, fmt::format("threat ship track, ticks every {} s", formatNumber(tickPeriod(t_end), 0)), "hull at the end of the run");
  legend.lineEntry(Stroke{palette::kCpa, 1.5, {4, 3}}, "closest point of approach (CPA)");
  legend.markerEntry("collision", [](Canvas& c, Vec2 p) {
    c.circlePx(p, 9, palette::kCollision.withAlpha(0.2), Stroke{palette::kCollision, 2.0});
  });
  if (!r.encounters.empty()) {
    legend.gap(4);
    legend.heading("Encounters");
    for (const auto& e : r.encounters)
      legend.text(fmt::format("{} {}: CPA {} m @ {} s{}{}", e.ship, e.type, formatNumber(e.cpa, 1), formatNumber(e.t_cpa, 1),
                              e.side.empty() ? "" : ", " + e.side, e.compliant ? "" : " \u2716 not compliant"),
                  true);
  }
  legend.gap(8);
  legend.mapKey(current, s.goal.tolerance, opt.current_time, planningOutlineLabel(s.inflation, s.island_margins));
  canvas.endLayer();
}

}  // namespace

void drawSimulationPictures(const Scenario& s, const SimResult& r, const std::string& svg, const std::string& png,
                            const PictureOptions& options) {
  detail::drawToFiles(MapLayout(s.bounds, options), svg, png, [&](Canvas& canvas) { drawRun(canvas, s, r); });
}

void drawSimulationPictures(const Scenario& s, const SimResult& r, const std::string& svg, const std::string& png) {
  drawSimulationPictures(s, r, svg, png, PictureOptions{});
}

}  // namespace usvplan
