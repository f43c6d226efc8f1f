// usvplan check SCENARIO [--json F|-]: validates a scenario (exit 2 with one line naming the key
// when it is bad) and summarises what a planner will face: map, islands, ships, the strongest
// current and the straight line from start to goal.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/cost/sailing_time.hpp"
#include "usvplan/data/scenario_loader.hpp"

namespace usvplan::cli {
namespace {

using nlohmann::json;

constexpr double kCurrentGridSpacing = 5.0;     ///< m: the strongest-current scan's grid...
constexpr double kCurrentGridMaxPoints = 1e6;  ///< ...coarsened (doubling) on maps larger than this

/// 5 m, doubled until the grid over `b` has at most kCurrentGridMaxPoints nodes: a 50 km chart
/// at 5 m would be 10^8 field evaluations, a minute of work for a summary.
double currentGridSpacing(const Bounds& b) {
  double h = kCurrentGridSpacing;
  while ((std::floor(b.width() / h) + 1) * (std::floor(b.height() / h) + 1) > kCurrentGridMaxPoints) h *= 2.0;
  return h;
}

struct ShipSummary {
  std::string name;
  double radius{0}, speed{0};
  bool constant_velocity{true};
  std::size_t waypoints{0};
};

struct CurrentSummary {
  std::string kind;  ///< none, uniform, eddies, time-varying eddies, field
  std::size_t eddies{0};
  double grid_spacing{kCurrentGridSpacing};  ///< m, of the strongest-current scan
  std::vector<std::string> models;  ///< distinct eddy models, in order of first use
  FieldMaximum strongest;
  bool exceeds_vessel{false};
  std::optional<CurrentVariation> variation;
};

struct StraightLine {
  double length{0}, still_water_time{0}, sailing_time{0};
  std::vector<int> blocking_islands;  ///< inflated islands the line touches
};

struct Summary {
  CurrentSummary current;
  std::vector<ShipSummary> ships;
  StraightLine line;
  std::vector<std::string> warnings;
};

void addModels(CurrentSummary& c, const std::vector<Eddy>& eddies) {
  c.eddies = eddies.size();
  for (const Eddy& e : eddies)
    if (std::find(c.models.begin(), c.models.end(), eddyModelName(e.model)) == c.models.end())
      c.models.emplace_back(eddyModelName(e.model));
}

CurrentSummary summariseCurrent(const Scenario& s) {
  CurrentSummary c;
  const CurrentField& field = *s.current;
  if (const auto* tv = dynamic_cast<const TimeVaryingEddyField*>(&field)) {
    c.kind = "time-varying eddies";
    addModels(c, tv->home());
    c.variation = tv->variation();
  } else if (const auto* ef = dynamic_cast<const EddyField*>(&field)) {
    c.kind = !ef->eddies().empty() ? "eddies" : ef->uniform() == Vec2{} ? "none" : "uniform";
    addModels(c, ef->eddies());
  } else if (dynamic_cast<const UniformField*>(&field)) {
    c.kind = field.at({}, 0.0) == Vec2{} ? "none" : "uniform";
  } else {
    c.kind = "field";
  }
  // At t = 0: for a time-varying field that is the first epoch, the one the planner starts on.
  c.grid_spacing = currentGridSpacing(s.bounds);
  c.strongest = strongestCurrent(field, s.bounds, c.grid_spacing, 0.0);
  c.exceeds_vessel = c.strongest.speed > s.vessel.speed;
  return c;
}

Summary summarise(const Scenario& s) {
  Summary sum;
  sum.current = summariseCurrent(s);
  for (const Ship& ship : s.ships) {
    ShipSummary sh{ship.name, ship.radius, ship.at(0.0).velocity.norm(), ship.track.extrapolates(), 0};
    if (!sh.constant_velocity) {
      // A route holds still before t = 0, so its speed is read off the first leg.
      const auto& t = ship.track.times();
      const auto& p = ship.track.points();
      sh.waypoints = p.size();
      sh.speed = p.size() >= 2 ? distance(p[0], p[1]) / (t[1] - t[0]) : 0.0;
    }
    sum.ships.push_back(sh);
  }
  const Vec2 a = s.start.position, b = s.goal.position;
  sum.line.length = distance(a, b);
  sum.line.still_water_time = sum.line.length / s.vessel.speed;
  sum.line.sailing_time = pathTime(*s.current, {a, b}, s.vessel.speed);
  if (!s.inflated_islands.segmentFree(a, b)) sum.line.blocking_islands = s.inflated_islands.within(a, b, 0.0);

  if (sum.current.exceeds_vessel)
    sum.warnings.push_back(fmt::format(
        "the current reaches {:.2f} m/s at ({}, {}), faster than the vessel's {} m/s: some tracks there cannot be held",
        sum.current.strongest.speed, sum.current.strongest.where.x, sum.current.strongest.where.y, s.vessel.speed));
  if (sum.current.variation && sum.current.variation->peak_hi > s.vessel.speed)
    sum.warnings.push_back(fmt::format("current.variation.peak_speed reaches {} m/s, faster than the vessel's {} m/s",
                                       sum.current.variation->peak_hi, s.vessel.speed));
  if (sum.line.length <= s.goal.tolerance && !(s.mission && s.mission->return_to_start) && s.fleet.empty())
    sum.warnings.push_back("the start is already within the goal tolerance");
  return sum;
}

json numberOrNull(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
json point(Vec2 p) { return json::array({p.x, p.y}); }

/// The mission as the scenario gives it (null without one).
json missionJson(const Scenario& s) {
  if (!s.mission) return nullptr;
  json targets = json::array();
  for (const MissionTarget& t : s.mission->targets)
    targets.push_back({{"name", t.name}, {"position", point(t.position)}, {"tolerance", t.tolerance}, {"dwell", t.dwell}});
  return {{"targets", targets}, {"order", s.mission->optimise ? "optimise" : "given"},
          {"return_to_start", s.mission->return_to_start}};
}

/// The fleet as the scenario gives it (docs/fleet.md), and the mission's objective.
json fleetJson(const Scenario& s) {
  json vessels = json::array();
  for (const FleetVessel& f : s.fleet)
    vessels.push_back({{"name", f.name},
                       {"start", {{"position", point(f.start.position)}, {"heading", f.start.heading}, {"heading_given", f.heading_given}}},
                       {"vessel", {{"speed", f.vessel.speed}, {"model", f.vessel.model.enabled ? "3dof" : "kinematic"}, {"radius", f.vessel.radius}}},
                       {"goal", f.goal ? json{{"position", point(f.goal->position)}, {"tolerance", f.goal->tolerance}} : json(nullptr)}});
  return {{"vessels", vessels},
          {"objective", s.mission && s.mission->objective == MissionObjective::Total ? "total" : "makespan"}};
}

json toJson(const Scenario& s, const Summary& sum) {
  json ships = json::array();
  for (const ShipSummary& sh : sum.ships) {
    json j = {{"name", sh.name}, {"radius", sh.radius}, {"speed", sh.speed},
              {"motion", sh.constant_velocity ? "constant velocity" : "waypoints"}};
    if (!sh.constant_velocity) j["waypoints"] = sh.waypoints;
    ships.push_back(j);
  }
  json current = {{"kind", sum.current.kind},
                  {"eddies", sum.current.eddies},
                  {"eddy_models", sum.current.models},
                  {"grid_spacing", sum.current.grid_spacing},
                  {"strongest", {{"speed", sum.current.strongest.speed}, {"where", point(sum.current.strongest.where)}, {"t", 0.0}}},
                  {"exceeds_vessel_speed", sum.current.exceeds_vessel}};
  if (const auto& v = sum.current.variation)
    current["variation"] = {{"center_jitter", v->center_jitter}, {"peak_speed", {v->peak_lo, v->peak_hi}},
                            {"period", v->period}, {"seed", v->seed}};
  json j = {
      {"valid", true},
      {"file", s.file.string()},
      {"name", s.name},
      {"description", s.description},
      {"bounds", {point(s.bounds.min), point(s.bounds.max)}},
      {"start", {{"position", point(s.start.position)}, {"heading", s.start.heading}}},
      {"goal", {{"position", point(s.goal.position)}, {"tolerance", s.goal.tolerance}}},
      {"vessel", {{"speed", s.vessel.speed}, {"model", s.vessel.model.enabled ? "3dof" : "kinematic"}, {"radius", s.vessel.radius}}},
      {"islands", s.islands.size()},
      {"inflation", s.inflation},
      {"margin", s.margin},
      {"ships", ships},
      {"current", current},
      {"straight_line",
       {{"length", sum.line.length},
        {"still_water_time", sum.line.still_water_time},
        {"sailing_time", numberOrNull(sum.line.sailing_time)},
        {"feasible", std::isfinite(sum.line.sailing_time)},
        {"blocked", !sum.line.blocking_islands.empty()},
        {"blocking_islands", sum.line.blocking_islands}}},
      {"mission", missionJson(s)},
      {"start_utc", s.start_utc ? json(*s.start_utc) : json(nullptr)},
      {"notes", s.notes},
      {"warnings", sum.warnings},
  };
  if (!s.fleet.empty()) j["fleet"] = fleetJson(s);
  return j;
}

void printText(std::ostream& out, const Scenario& s, const Summary& sum) {
  out << fmt::format("scenario  {} ({}): valid\n", s.name, s.file.string());
  if (!s.description.empty()) out << fmt::format("          {}\n", s.description);
  out << fmt::format("bounds    x [{}, {}], y [{}, {}] m ({} x {} m)\n", s.bounds.min.x, s.bounds.max.x, s.bounds.min.y,
                     s.bounds.max.y, s.bounds.width(), s.bounds.height());
  out << fmt::format("start     ({}, {}), heading {:.4f} rad\n", s.start.position.x, s.start.position.y, s.start.heading);
  out << fmt::format("goal      ({}, {}), tolerance {} m\n", s.goal.position.x, s.goal.position.y, s.goal.tolerance);
  out << fmt::format("vessel    {} m/s, {} model, hull radius {} m\n", s.vessel.speed,
                     s.vessel.model.enabled ? "3-DOF" : "kinematic", s.vessel.radius);
  out << fmt::format("islands   {}, inflation {}", s.islands.size(), s.inflation);
  const auto [least, most] = std::minmax_element(s.island_margins.begin(), s.island_margins.end());
  if (least != s.island_margins.end() && *most > 0.0)
    out << (*least == *most ? fmt::format(", margin {} m", *most) : fmt::format(", margins {} to {} m", *least, *most));
  out << "\n";
  if (sum.ships.empty()) out << "ships     none\n";
  for (std::size_t i = 0; i < sum.ships.size(); ++i) {
    const ShipSummary& sh = sum.ships[i];
    out << fmt::format("{}{} {:.2f} m/s, radius {} m, {}\n", i == 0 ? "ships     " : "          ", sh.name, sh.speed,
                       sh.radius, sh.constant_velocity ? "constant velocity" : fmt::format("{} waypoints", sh.waypoints));
  }
  if (s.mission) {
    const MissionSpec& m = *s.mission;
    if (s.fleet.empty())
      out << fmt::format("mission   {} targets, order {}, ends {}\n", m.targets.size(), m.optimise ? "optimise" : "given",
                         m.return_to_start ? "back at the start" : "at the goal");
    else
      out << fmt::format("mission   {} targets shared by the fleet, objective {}{}\n", m.targets.size(),
                         m.objective == MissionObjective::Total ? "total" : "makespan",
                         m.return_to_start ? ", every vessel back at its start" : "");
    for (const MissionTarget& t : m.targets)
      out << fmt::format("          {} ({}, {}), tolerance {} m{}\n", t.name, t.position.x, t.position.y, t.tolerance,
                         t.dwell > 0 ? fmt::format(", dwell {} s", t.dwell) : "");
  }
  for (std::size_t i = 0; i < s.fleet.size(); ++i) {
    const FleetVessel& f = s.fleet[i];
    const std::string end = f.goal ? fmt::format("goal ({}, {}) tolerance {} m", f.goal->position.x, f.goal->position.y,
                                                 f.goal->tolerance)
                                   : (s.mission && s.mission->return_to_start ? "back at its start" : "ends at its last target");
    out << fmt::format("{}{}: ({}, {}), heading {:.4f} rad{}, {} m/s, {} model, radius {} m, {}\n", i == 0 ? "fleet     " : "          ",
                       f.name, f.start.position.x, f.start.position.y, f.start.heading, f.heading_given ? "" : " (default)",
                       f.vessel.speed, f.vessel.model.enabled ? "3-DOF" : "kinematic", f.vessel.radius, end);
  }
  const CurrentSummary& c = sum.current;
  std::string kind = c.kind;
  if (c.eddies > 0) {
    std::string models;
    for (const std::string& m : c.models) models += (models.empty() ? "" : ", ") + m;
    kind = fmt::format("{} {} ({})", c.eddies, c.kind, models);
  }
  if (c.variation)
    kind += fmt::format(" (peak speeds in [{}, {}] m/s, redrawn every {} s)", c.variation->peak_lo, c.variation->peak_hi,
                        c.variation->period);
  out << fmt::format("current   {}\n", kind);
  if (c.strongest.speed > 0.0)
    out << fmt::format("          strongest {:.3f} m/s at ({}, {}) on a {} m grid{}; {} the vessel's {} m/s\n",
                       c.strongest.speed, c.strongest.where.x, c.strongest.where.y, c.grid_spacing,
                       c.variation ? " at t = 0" : "", c.exceeds_vessel ? "EXCEEDS" : "below", s.vessel.speed);
  else
    out << fmt::format("          zero everywhere on a {} m grid\n", c.grid_spacing);
  const StraightLine& l = sum.line;
  if (!s.fleet.empty()) {  // each vessel has its own start and end: no one straight line to show
    for (const std::string& n : s.notes) out << "note      " << n << '\n';
    for (const std::string& w : sum.warnings) out << "warning   " << w << '\n';
    return;
  }
  out << fmt::format("straight  start -> goal {:.2f} m, still water {:.2f} s, in the current {}\n", l.length,
                     l.still_water_time, std::isfinite(l.sailing_time) ? fmt::format("{:.2f} s", l.sailing_time) : "infeasible");
  if (l.blocking_islands.empty()) {
    out << "          clear of the inflated islands\n";
  } else {
    std::string list;
    constexpr std::size_t kShown = 20;  // 1e5 islands on the line would make a 600 kB line
    for (std::size_t k = 0; k < l.blocking_islands.size() && k < kShown; ++k)
      list += (list.empty() ? "" : ", ") + std::to_string(l.blocking_islands[k]);
    if (l.blocking_islands.size() > kShown) list += fmt::format(" and {} more", l.blocking_islands.size() - kShown);
    out << fmt::format("          blocked by inflated island{} {}\n", l.blocking_islands.size() > 1 ? "s" : "", list);
  }
  for (const std::string& n : s.notes) out << "note      " << n << '\n';
  for (const std::string& w : sum.warnings) out << "warning   " << w << '\n';
}

}  // namespace

Runner registerCheck(CLI::App& app) {
  struct Options {
    std::string scenario, json;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("check", "Validate a scenario file and summarise it");
  sub->add_option("scenario", opt->scenario, "Scenario YAML file")->required();
  sub->add_option("--json", opt->json, "Also write the summary as JSON to F ('-': to stdout, instead of the text)");
  return [opt]() {
    const Scenario s = loadScenario(opt->scenario);
    const Summary sum = summarise(s);
    if (opt->json == "-") {
      std::cout << toJson(s, sum).dump(2) << '\n';
      return 0;
    }
    printText(std::cout, s, sum);
    if (!opt->json.empty()) {
      std::ofstream out(opt->json);
      if (!out) throw InputError("", "--json", "cannot open " + opt->json + " for writing");
      out << toJson(s, sum).dump(2) << '\n';
      if (!out) throw InputError("", "--json", "could not write " + opt->json);
    }
    return 0;
  };
}

}  // namespace usvplan::cli
