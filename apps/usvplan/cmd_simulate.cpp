// usvplan simulate SCENARIO [--global NAME] [--local NAME] [--seed N] [--iterations N]
//                           [--start x,y] [--goal x,y] [--json F|-] [--csv F|-] [--svg F] [--png F] [--html F]
//                           [--export F.gpx|.kml|.geojson|.plan|.waypoints [--export-start TIME]]
// Runs one simulation (docs/simulation.md): global plan, line-of-sight guidance, local planner,
// vessel model, ships, live current, replanning; writes DESIGN.md's JSON record, the trajectory
// as CSV and pictures. Exit 0 when the goal was reached, 1 when not, 2 for bad input.
#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "commands.hpp"
#include "options.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/data/scenario_loader.hpp"
#include "usvplan/report/fleet_json.hpp"
#include "usvplan/report/fleet_plot.hpp"
#include "usvplan/report/sim_json.hpp"
#include "usvplan/report/sim_plot.hpp"
#include "usvplan/report/route_from_run.hpp"
#include "usvplan/sim/fleet.hpp"
#include "usvplan/sim/simulator.hpp"

namespace usvplan::cli {
namespace {

struct SimulateOptions {
  std::string scenario;
  std::string global{"coc-rrtstar"};
  std::string local{"proposed"};
  std::uint64_t seed{1};
  std::optional<std::uint64_t> iterations;
  std::string start, goal;
  std::string json, csv, svg, png, html;
  std::string export_file, export_start;
  bool no_timings{false};
};

/// Writes `text` to file `name`, or to stdout for "-".
void writeText(const std::string& name, const char* option, const std::string& text) {
  if (name == "-") {
    std::cout << text;
    std::cout.flush();
    return;
  }
  std::ofstream out(name, std::ios::binary);
  if (!out) throw InputError("", option, fmt::format("cannot write '{}'", name));
  out << text;
  if (!out) throw InputError("", option, fmt::format("error while writing '{}'", name));
}

std::string summary(const SimResult& r) {
  std::string s = fmt::format("{} / {} (seed {}, {} model): {}\n", r.global_planner, r.local_planner, r.seed,
                              r.vessel_model, r.message);
  if (r.global_paths.empty()) return s;
  s += fmt::format("  sailed {:.1f} m in {:.2f} s (plan: {:.1f} m, {:.2f} s); {} collision(s); {} replan(s)\n",
                   r.path_length, r.sailing_time, r.first_plan.path_length, r.first_plan.sailing_time, r.collisions,
                   r.replans);
  s += fmt::format("  CPU: global {:.3f} s, local {:.3f} s\n", r.global_compute_time, r.local_compute_time);
  if (r.mission) {
    std::string order = "start";
    for (const std::string& n : r.mission->order) order += " -> " + n;
    s += fmt::format("  mission: {} ({} of {} targets reached; {} s with dwells)\n", order, r.mission->targets_reached,
                     r.mission->order.size(), std::isfinite(r.mission->total_time) ? fmt::format("{:.2f}", r.mission->total_time) : "-");
  }
  for (const CollisionEvent& e : r.collision_events)
    s +=
        fmt::format("  collision with {} at t = {:.2f} s, ({:.1f}, {:.1f})\n", e.with, e.t, e.position.x, e.position.y);
  for (const EncounterRecord& e : r.encounters)
    s += fmt::format("  {}: {}, CPA {:.1f} m at t = {:.1f} s ({} of the own ship), {}\n", e.ship, e.type, e.cpa,
                     e.t_cpa, e.side, e.compliant ? "compliant" : "NOT compliant: " + e.reason);
  return s;
}

/// A fleet's run: the allocation, then per vessel its order, time, collisions and encounters.
std::string fleetSummary(const Scenario& sc, const FleetSimResult& r) {
  const auto num = [](double v) { return std::isfinite(v) ? fmt::format("{:.2f}", v) : std::string("-"); };
  std::string s = fmt::format("{} / {} (seed {}), fleet of {}: {}\n", r.global_planner, r.local_planner, r.seed,
                              r.vessels.size(), r.message);
  const mission::FleetResult& a = r.allocation.result;
  if (sc.mission && !a.vessels.empty())
    s += fmt::format("  allocation by {}: {} {} s on the matrices, lower bound {} s, gap {:.2f}%{}\n", mission::methodName(a.method),
                     a.objective == mission::FleetObjective::Total ? "total" : "makespan", num(a.objectiveValue()),
                     num(a.lower_bound), 100.0 * a.gap(), a.proven_optimal ? ", proven optimal" : "");
  s += fmt::format("  makespan {} s, total {} s; {} collision(s), {} between fleet vessels\n", num(r.makespan), num(r.total_time),
                   r.collisions, r.fleet_collisions);
  for (std::size_t i = 0; i < r.vessels.size(); ++i) {
    const FleetVesselRun& v = r.vessels[i];
    std::string order = "start";
    for (const std::string& n : v.order) order += " -> " + n;
    if (sc.fleet[i].goal) order += " -> goal";
    else if (sc.mission && sc.mission->return_to_start) order += " -> start";
    const SimResult& res = v.result;
    s += fmt::format("  {}: {}; {} s ({} s sailing, {:.1f} m), {} collision(s), {} replan(s): {}\n", v.name,
                     v.sails ? order : "stays at its start", num(v.total_time), num(res.sailing_time), res.path_length,
                     res.collisions, res.replans, res.message);
    for (const CollisionEvent& e : res.collision_events)
      s += fmt::format("    collision with {} at t = {:.2f} s, ({:.1f}, {:.1f})\n", e.with, e.t, e.position.x, e.position.y);
    for (const EncounterRecord& e : res.encounters)
      s += fmt::format("    {}: {}, CPA {:.1f} m at t = {:.1f} s ({} of {}), {}\n", e.ship, e.type, e.cpa, e.t_cpa, e.side,
                       v.name, e.compliant ? "compliant" : "NOT compliant: " + e.reason);
  }
  return s;
}

/// The seed, the iteration budget and a progress line on a terminal, for one vessel's run
/// (SimOptions) or a fleet's (FleetSimOptions). Returns whether progress is shown.
template <class RunOptions>
bool applyRunOptions(const SimulateOptions& o, RunOptions& req, const char* what) {
  req.seed = o.seed;
  if (o.iterations) {
    if (*o.iterations == 0) throw InputError("", "--iterations", "must be at least 1");
    req.global_budget.iterations = *o.iterations;
  }
  const bool progress = isatty(STDERR_FILENO) != 0;
  if (progress)
    req.progress = [what](double t, double limit) {
      std::cerr << fmt::format("\r\33[2K{}: t = {:.0f}", what, t)
                << (limit > 0.0 ? fmt::format(" / {:.0f} s", limit) : std::string(" s")) << std::flush;
    };
  return progress;
}

int runFleet(const SimulateOptions& o, const Scenario& scenario) {
  if (!o.csv.empty()) throw InputError("", "--csv", "writes one vessel's trajectory; a fleet's are in the JSON (fleet[i].trajectory)");
  if (!o.export_file.empty()) throw InputError("", "--export", "exports one vessel's route; a fleet's is not exported yet");
  FleetSimOptions req;
  const bool progress = applyRunOptions(o, req, "simulating the fleet");
  const FleetSimResult result = simulateFleet(scenario, o.global, o.local, req);
  if (progress) std::cerr << "\r\33[2K" << std::flush;
  SimJsonOptions jo;
  jo.timings = !o.no_timings;
  if (!o.json.empty()) writeText(o.json, "--json", fleetSimToJson(result, &scenario, jo).dump(2) + "\n");
  if (!o.svg.empty() || !o.png.empty()) drawFleetSimulationPictures(scenario, result, o.svg, o.png);
  if (!o.html.empty()) writeFleetReplayHtml(scenario, result, o.html);
  (o.json == "-" ? std::cerr : std::cout) << fleetSummary(scenario, result);
  return result.reached_goal ? 0 : 1;
}

int run(const SimulateOptions& o) {
  if (o.json == "-" && o.csv == "-") throw InputError("", "--csv", "only one of --json and --csv can go to stdout (-)");
  const Scenario loaded = loadScenario(o.scenario);
  const std::optional<Vec2> start = o.start.empty() ? std::nullopt : std::optional(parsePoint(o.start, "--start"));
  const std::optional<Vec2> goal = o.goal.empty() ? std::nullopt : std::optional(parsePoint(o.goal, "--goal"));
  const Scenario scenario = (start || goal) ? loaded.withStartGoal(start, goal) : loaded;
  if (!scenario.fleet.empty()) return runFleet(o, scenario);
  std::string export_warning;
  UtcSeconds export_t0 = 0;
  if (!o.export_file.empty()) {
    checkRouteExport(o.export_file, scenario);
    export_t0 = trackStartTime(o.export_start, scenario, &export_warning);
  }

  // Names are resolved here, at the edge; the simulator takes the planner objects.
  auto global = makeGlobalPlanner(o.global, scenario.params);
  auto local = makeLocalPlanner(o.local, scenario);
  SimOptions req;
  const bool progress = applyRunOptions(o, req, "simulating");

  const SimResult result = simulate(scenario, *global, *local, req);
  if (progress) std::cerr << "\r\33[2K" << std::flush;

  SimJsonOptions jo;
  jo.timings = !o.no_timings;
  if (!o.json.empty()) writeText(o.json, "--json", simResultToJson(result, &scenario, jo).dump(2) + "\n");
  if (!o.csv.empty()) {
    std::ostringstream csv;
    writeTrajectoryCsv(result, csv, scenario.origin);
    writeText(o.csv, "--csv", csv.str());
  }
  if (!o.svg.empty() || !o.png.empty()) drawSimulationPictures(scenario, result, o.svg, o.png);
  if (!o.html.empty()) writeReplayHtml(scenario, result, o.html);
  if (!o.export_file.empty()) {
    exportSimulationRoute(o.export_file, scenario, result, export_t0);
    if (!export_warning.empty()) std::cerr << export_warning << '\n';
  }
  // The human summary goes where the data does not.
  (o.json == "-" || o.csv == "-" ? std::cerr : std::cout) << summary(result);
  return result.reached_goal ? 0 : 1;
}

}  // namespace

Runner registerSimulate(CLI::App& app) {
  auto opts = std::make_shared<SimulateOptions>();
  CLI::App* sub = app.add_subcommand("simulate", "Simulate a voyage: global plan, local planner, ships, current");
  addScenarioArgument(*sub, opts->scenario);
  addGlobalPlannerOption(*sub, "--global", opts->global);
  sub->add_option("--local", opts->local,
                  "Local planner: " + joinNames(localPlannerNames()) + ", or one the scenario defines (local_planners:)")
      ->capture_default_str();
  addSeedOption(*sub, opts->seed);
  addIterationsOption(*sub, opts->iterations);
  addStartGoalOptions(*sub, opts->start, opts->goal);
  sub->add_option("--json", opts->json, "Write the result as JSON to F (- for stdout)");
  sub->add_flag("--no-timings", opts->no_timings,
                "Leave the CPU-time fields out of the JSON: the same seed then gives byte-identical output");
  sub->add_option("--csv", opts->csv, "Write the trajectory t,x,y,heading,u,r as CSV to F (- for stdout)");
  sub->add_option("--svg", opts->svg, "Draw the run as SVG");
  sub->add_option("--png", opts->png, "Draw the run as PNG");
  sub->add_option("--html", opts->html, "Write a self-contained HTML replay");
  CLI::Option* export_file = sub->add_option(
      "--export", opts->export_file,
      "Write the first global plan as a route and the sailed track in degrees to F, the format by extension: .gpx "
      ".kml .geojson .plan (QGroundControl) .waypoints (Mission Planner); needs the scenario's origin "
      "(docs/routes.md)");
  sub->add_option("--export-start", opts->export_start,
                  "UTC instant of t = 0 for the exported track's times, ISO 8601 (default: the scenario's start time "
                  "from its NetCDF/AIS data, else 1970-01-01T00:00:00Z)")
      ->needs(export_file);
  return [opts] { return run(*opts); };
}

}  // namespace usvplan::cli
