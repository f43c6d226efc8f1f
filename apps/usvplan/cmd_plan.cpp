// usvplan plan SCENARIO [--planner NAME[,NAME...]] [--seed N] [--iterations N] [--time-limit S]
//                       [--start x,y] [--goal x,y] [--json F|-] [--gap] [--tree] [--svg F] [--png F]
//                       [--export F.gpx|.kml|.geojson|.plan|.waypoints]
// Plans with one or more global planners (each from a fresh generator seeded with --seed, so a
// planner's result does not depend on the others listed) and reports DESIGN.md's JSON record
// per planner: one object for one planner, an array for several. Exit 1 when any planner finds
// no feasible path, 2 for bad input.
#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "options.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/sim/parameter_catalog.hpp"
#include "usvplan/sim/simulator.hpp"
#include "usvplan/cost/sailing_time.hpp"
#include "usvplan/global/planner.hpp"
#include "usvplan/mission/fleet.hpp"
#include "usvplan/report/fleet_json.hpp"
#include "usvplan/report/fleet_plot.hpp"
#include "usvplan/report/mission_json.hpp"
#include "usvplan/report/plan_json.hpp"
#include "usvplan/report/plot.hpp"
#include "usvplan/data/scenario_loader.hpp"
#include "usvplan/report/route_from_run.hpp"

namespace usvplan::cli {
namespace {

using nlohmann::json;

struct PlanOptions {
  std::string scenario;
  std::string planners{"coc-rrtstar"};
  std::uint64_t seed{1};
  std::optional<std::uint64_t> iterations;
  std::optional<double> time_limit;
  std::string start, goal;
  std::string json;
  std::string svg, png;
  std::string export_file;
  bool gap{false};
  bool tree{false};
  bool no_timings{false};
};

std::vector<std::string> splitNames(const std::string& list) {
  std::vector<std::string> names;
  std::stringstream in(list);
  std::string name;
  while (std::getline(in, name, ',')) {
    if (name.empty()) throw InputError("", "--planner", fmt::format("empty planner name in '{}'", list));
    names.push_back(name);
  }
  if (names.empty()) throw InputError("", "--planner", "no planner named");
  return names;
}

std::string readFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// FNV-1a, 64 bits: a stable key across runs and machines (std::hash promises neither).
struct Fnv1a {
  std::uint64_t h{0xcbf29ce484222325ull};
  void add(const std::string& s) {
    for (unsigned char c : s) h = (h ^ c) * 0x100000001b3ull;
    h = (h ^ 0xff) * 0x100000001b3ull;  // separator, so ("ab","c") != ("a","bc")
  }
};

/// The reference planner's result for this scenario file, start, goal and parameters, cached
/// under out/.cache/ (it takes seconds; the key hashes everything it depends on).
PlanResult referenceResult(const std::string& scenario_file, const Scenario& s, const PlanRequest& base) {
  Fnv1a key;
  key.add("usvplan reference cache 2");
  key.add(readFile(scenario_file));
  key.add(fmt::format("{:.17g},{:.17g}>{:.17g},{:.17g}~{:.17g}@{:.17g}", base.start.x, base.start.y, base.goal.x,
                      base.goal.y, base.goal_tolerance, base.t0));
  for (const ParamInfo* p : allParameters()) key.add(fmt::format("{}={:.17g}", p->name, effectiveValue(*p, s.params)));
  const std::filesystem::path dir = "out/.cache";
  const std::filesystem::path file = dir / fmt::format("reference-{:016x}.json", key.h);

  PlanResult r;
  r.planner = "reference";
  if (std::ifstream in(file); in) {
    const json j = json::parse(in, nullptr, /*allow_exceptions=*/false);
    if (j.is_object() && j.contains("feasible") && j.contains("sailing_time") && j["feasible"].is_boolean()) {
      r.feasible = j["feasible"].get<bool>();
      r.sailing_time = j["sailing_time"].is_number() ? j["sailing_time"].get<double>() : kInfinity;
      if (!r.feasible || std::isfinite(r.sailing_time)) return r;
    }
  }
  Rng rng(0);  // the reference draws nothing; a fixed generator keeps the cache honest anyway
  r = makeGlobalPlanner("reference", s.params)->plan(base, rng);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (std::ofstream out(file); !ec && out) {
    out << planResultToJson(r).dump() << '\n';
  } else {
    std::cerr << "usvplan: warning: cannot write the reference cache " << file.string() << '\n';
  }
  return r;
}

std::string fixed(double v, int digits) { return std::isfinite(v) ? fmt::format("{:.{}f}", v, digits) : "-"; }

/// "coc-rrtstar mission: start -> S2 -> S1 -> goal ...": the order and the voyage's figures.
std::string missionSummary(const MissionPlan& m) {
  std::string order = "start";
  for (std::size_t t : m.order.order) order += " -> " + m.points[t + 1].name;
  order += m.points.back().name == "goal" ? " -> goal" : " -> start";
  std::string out = fmt::format("{} mission: {}\n  voyage {} s sailing, {} s with dwells; order by {}", m.voyage.planner,
                                order, fixed(m.voyage.sailing_time, 2), fixed(m.total_time, 2), m.order.method);
  if (m.order.optimised)
    out += fmt::format(" (lattice estimate {} s, lower bound {} s{})", fixed(m.order.estimate, 2),
                       fixed(m.order.lower_bound, 2), m.order.proven_optimal ? ", proven optimal" : "");
  return out + "\n";
}

void printSummary(const Scenario& s, const PlanOptions& o, const std::vector<PlanResult>& results,
                  const std::vector<std::optional<double>>& gaps) {
  std::cout << fmt::format("{}: ({}, {}) -> ({}, {}), seed {}\n", s.name, s.start.position.x, s.start.position.y,
                           s.goal.position.x, s.goal.position.y, o.seed);
  if (o.time_limit)
    std::cout << fmt::format("time limit {} s CPU: results depend on this machine's speed, not only on the seed\n",
                             *o.time_limit);
  std::cout << fmt::format("{:<22} {:>8} {:>10} {:>10} {:>10} {:>10} {:>8}{}\n", "planner", "feasible", "length_m",
                           "sailing_s", "compute_s", "iterations", "nodes", o.gap ? "      gap" : "");
  for (std::size_t i = 0; i < results.size(); ++i) {
    const PlanResult& r = results[i];
    std::string gap;
    if (o.gap) gap = gaps[i] ? fmt::format(" {:>+8.2f}%", 100.0 * *gaps[i]) : fmt::format(" {:>9}", "-");
    std::cout << fmt::format("{:<22} {:>8} {:>10} {:>10} {:>10} {:>10} {:>8}{}\n", r.planner, r.feasible ? "yes" : "no",
                             fixed(r.path_length, 1), fixed(r.sailing_time, 2), fixed(r.compute_time, 3), r.iterations,
                             r.tree_size, gap);
  }
}

/// The allocation and each vessel's voyage (docs/fleet.md, "Outputs").
std::string fleetSummary(const Scenario& s, const FleetPlan& f, std::uint64_t seed) {
  const mission::FleetResult& a = f.allocation.result;
  std::string out = fmt::format("{}: fleet of {}, {} target(s), seed {}\n", s.name, s.fleet.size(),
                                s.mission ? s.mission->targets.size() : 0, seed);
  for (const FleetVesselPlan& v : f.vessels) {
    std::string order = "start";
    for (std::size_t t : v.order) order += " -> " + s.mission->targets[t].name;
    if (v.mission && v.mission->points.back().name == "goal") order += " -> goal";
    else if (v.mission && s.mission->return_to_start) order += " -> start";
    else if (!v.mission && v.sails) order += " -> goal";
    out += fmt::format("  {:<10} {:>9} s ({} s sailing, {} m){}: {}\n", v.name, fixed(v.total_time, 2),
                       fixed(v.voyage.sailing_time, 2), fixed(v.voyage.path_length, 1),
                       v.voyage.feasible ? "" : " INFEASIBLE", v.sails ? order : "stays at its start");
  }
  out += fmt::format("  makespan {} s, total {} s (planned legs)\n", fixed(f.makespan, 2), fixed(f.total_time, 2));
  if (s.mission)
    out += fmt::format("  allocation by {} ({}): {} {} s on the matrices, lower bound {} s, gap {}%{}; CPU {} s matrices + {} s "
                       "allocation\n",
                       mission::methodName(a.method), a.objective == mission::FleetObjective::Total ? "total" : "makespan",
                       a.objective == mission::FleetObjective::Total ? "total" : "makespan", fixed(a.objectiveValue(), 2),
                       fixed(a.lower_bound, 2), fixed(100.0 * a.gap(), 2), a.proven_optimal ? ", proven optimal" : "",
                       fixed(f.allocation.matrix_cpu, 3), fixed(a.cpu_seconds, 4));
  if (!f.allocation.note.empty()) out += "  note: " + f.allocation.note + "\n";
  return out;
}

/// `plan` on a scenario with `fleet:`: one planner, the allocation, every vessel's voyage.
/// The fields every plan record carries about its run: seed, scenario, endpoints, time limit.
void addRunFields(json& j, const PlanOptions& o, const Scenario& scenario) {
  j["seed"] = o.seed;
  j["scenario"] = scenario.name;
  j["scenario_file"] = o.scenario;
  j["start"] = pointToJson(scenario.start.position);
  j["goal"] = pointToJson(scenario.goal.position);
  if (o.time_limit) j["time_limit"] = *o.time_limit;
}

int runFleetPlan(const PlanOptions& o, const Scenario& scenario, const std::vector<std::string>& names) {
  if (names.size() != 1) throw InputError("", "--planner", "a fleet is planned with one planner at a time");
  if (o.gap) throw InputError("", "--gap", "is not measured for a fleet");
  if (!o.export_file.empty()) throw InputError("", "--export", "exports one vessel's route; a fleet's is not exported yet");
  PlanRequest request = voyagePlanRequest(scenario);
  request.budget.iterations = o.iterations;
  request.budget.time_limit = o.time_limit;
  request.record_tree = o.tree;
  const FleetPlan plan = planFleet(scenario, names.front(), request, o.seed);
  PlanJsonOptions jo;
  jo.timings = !o.no_timings;
  jo.origin = scenario.origin;
  json j = fleetPlanToJson(scenario, plan, jo);
  addRunFields(j, o, scenario);
  if (o.json == "-") {
    std::cout << j.dump(2) << '\n';
  } else {
    std::cout << fleetSummary(scenario, plan, o.seed);
    if (!o.json.empty()) {
      std::ofstream file(o.json);
      if (!file) throw InputError("", "--json", "cannot open " + o.json + " for writing");
      file << j.dump(2) << '\n';
      if (!file) throw InputError("", "--json", "could not write " + o.json);
    }
  }
  if (!o.svg.empty() || !o.png.empty()) drawFleetPlanPictures(scenario, plan, o.svg, o.png);
  if (!plan.feasible) {
    std::cerr << "usvplan: " << names.front() << ": fleet not feasible: " << plan.message << '\n';
    return 1;
  }
  return 0;
}

int runPlan(const PlanOptions& o) {
  // Everything the user typed is checked before any planning starts.
  const std::optional<Vec2> start = o.start.empty() ? std::nullopt : std::optional(parsePoint(o.start, "--start"));
  const std::optional<Vec2> goal = o.goal.empty() ? std::nullopt : std::optional(parsePoint(o.goal, "--goal"));
  if (o.iterations && *o.iterations == 0) throw InputError("", "--iterations", "must be at least 1");
  if (o.time_limit && !(*o.time_limit > 0.0 && std::isfinite(*o.time_limit)))
    throw InputError("", "--time-limit", "must be a positive number of seconds");
  const std::vector<std::string> names = splitNames(o.planners);

  const Scenario scenario = loadScenario(o.scenario).withStartGoal(start, goal);
  if (!scenario.fleet.empty()) return runFleetPlan(o, scenario, names);
  if (!o.export_file.empty()) checkRouteExport(o.export_file, scenario);
  std::vector<std::unique_ptr<GlobalPlanner>> planners;
  for (const std::string& n : names) planners.push_back(makeGlobalPlanner(n, scenario.params));

  PlanRequest request = voyagePlanRequest(scenario);
  request.budget.iterations = o.iterations;
  request.budget.time_limit = o.time_limit;
  request.record_tree = o.tree;

  std::vector<PlanResult> results;
  std::vector<std::optional<MissionPlan>> missions;  // with a mission: each planner's voyage
  if (scenario.mission && o.gap) throw InputError("", "--gap", "is not measured for missions (one gap per leg would be)");
  for (auto& planner : planners) {
    Rng rng(o.seed);
    if (scenario.mission) {
      missions.push_back(planMission(scenario, *planner, request, rng));
      results.push_back(missions.back()->voyage);
    } else {
      missions.emplace_back();
      results.push_back(planner->plan(request, rng));
    }
  }

  std::vector<std::optional<double>> gaps(results.size());
  if (o.gap) {
    std::optional<PlanResult> reference;
    for (const PlanResult& r : results)
      if (r.planner == "reference" && !o.iterations && !o.time_limit) reference = r;
    if (!reference) reference = referenceResult(o.scenario, scenario, voyagePlanRequest(scenario));
    for (std::size_t i = 0; i < results.size(); ++i)
      if (results[i].feasible && reference->feasible && reference->sailing_time > 0.0)
        gaps[i] = results[i].sailing_time / reference->sailing_time - 1.0;
  }

  json records = json::array();
  for (std::size_t i = 0; i < results.size(); ++i) {
    PlanJsonOptions jo;
    jo.timings = !o.no_timings;
    jo.origin = scenario.origin;
    json j = planResultToJson(results[i], jo);
    if (missions[i]) j["mission"] = missionPlanToJson(*missions[i], jo.timings);
    addRunFields(j, o, scenario);
    if (o.gap) j["optimality_gap"] = gaps[i] ? json(*gaps[i]) : json(nullptr);
    records.push_back(std::move(j));
  }
  const json out = records.size() == 1 ? records.front() : records;
  if (o.json == "-") {
    std::cout << out.dump(2) << '\n';
  } else {
    printSummary(scenario, o, results, gaps);
    for (const auto& m : missions)
      if (m) std::cout << missionSummary(*m);
    if (!o.json.empty()) {
      std::ofstream file(o.json);
      if (!file) throw InputError("", "--json", "cannot open " + o.json + " for writing");
      file << out.dump(2) << '\n';
      if (!file) throw InputError("", "--json", "could not write " + o.json);
    }
  }
  if (!o.svg.empty() || !o.png.empty()) {
    PictureOptions po;
    if (!missions.empty() && missions.front())  // the first planner's order numbers the targets
      for (std::size_t t : missions.front()->order.order) po.visit_order.push_back(scenario.mission->targets[t].name);
    drawPlanPictures(scenario, results, o.svg, o.png, po);
  }
  if (!o.export_file.empty()) {
    std::vector<std::string> order;  // with a mission, the first planner's: its vertices at the targets are named
    if (!missions.empty() && missions.front())
      for (std::size_t t : missions.front()->order.order) order.push_back(scenario.mission->targets[t].name);
    if (const std::string warning = exportPlanRoute(o.export_file, scenario, results.front(), order); !warning.empty())
      std::cerr << warning << '\n';
  }

  int code = 0;
  for (const PlanResult& r : results)
    if (!r.feasible) {
      std::cerr << "usvplan: " << r.planner << ": no feasible path: " << r.message << '\n';
      code = 1;
    }
  return code;
}

}  // namespace

Runner registerPlan(CLI::App& app) {
  auto* sub = app.add_subcommand("plan", "Plan a global path with one or more planners");
  auto opt = std::make_shared<PlanOptions>();
  addScenarioArgument(*sub, opt->scenario);
  sub->add_option("--planner", opt->planners,
                  "Planner name, or several comma-separated (" + joinNames(globalPlannerNames()) + ")")
      ->capture_default_str();
  addSeedOption(*sub, opt->seed);
  addIterationsOption(*sub, opt->iterations);
  sub->add_option("--time-limit", opt->time_limit, "CPU-time budget in s (the run then depends on the machine)");
  addStartGoalOptions(*sub, opt->start, opt->goal);
  sub->add_option("--json", opt->json, "Write the result as JSON to F ('-': to stdout, instead of the summary)");
  sub->add_flag("--gap", opt->gap, "Add optimality_gap = sailing_time / reference sailing time - 1 (reference cached in out/.cache/)");
  sub->add_flag("--tree", opt->tree, "Record the sampling planners' tree edges (JSON \"tree\", pictures)");
  sub->add_flag("--no-timings", opt->no_timings,
                "Leave compute_time out of the JSON: the same seed then gives byte-identical output");
  sub->add_option("--svg", opt->svg, "Draw the plans into an SVG picture");
  sub->add_option("--png", opt->png, "Draw the plans into a PNG picture");
  sub->add_option("--export", opt->export_file,
                  "Write the route (start, path vertices, goal; the first --planner's) in degrees to F, the format by "
                  "extension: .gpx .kml .geojson .plan (QGroundControl) .waypoints (Mission Planner); needs the "
                  "scenario's origin (docs/routes.md)");
  return [opt]() { return runPlan(*opt); };
}

}  // namespace usvplan::cli
