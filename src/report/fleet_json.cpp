#include "usvplan/report/fleet_json.hpp"

#include <cmath>

#include "usvplan/cost/sailing_time.hpp"
#include "usvplan/report/mission_json.hpp"

namespace usvplan {
namespace {

using nlohmann::json;

json pathJson(const std::vector<Vec2>& path) {
  json out = json::array();
  for (const Vec2& p : path) out.push_back(pointToJson(p));
  return out;
}

const char* objectiveName(mission::FleetObjective o) {
  return o == mission::FleetObjective::Total ? "total" : "makespan";
}

}  // namespace

json fleetAllocationToJson(const FleetAllocation& a, bool timings) {
  const mission::FleetResult& r = a.result;
  json j{{"method", mission::methodName(r.method)},
         {"objective", objectiveName(r.objective)},
         {"status", mission::statusName(r.status)},
         {"makespan", numberOrNull(r.makespan)},
         {"total", numberOrNull(r.total)},
         {"lower_bound", numberOrNull(r.lower_bound)},
         {"gap", numberOrNull(r.gap())},
         {"proven_optimal", r.proven_optimal},
         {"message", r.message},
         {"note", a.note}};
  json times = json::array();
  for (const mission::VesselPlan& v : r.vessels) times.push_back(numberOrNull(v.time));
  j["vessel_times"] = std::move(times);
  if (timings) {
    j["matrix_cpu"] = a.matrix_cpu;
    j["allocation_cpu"] = r.cpu_seconds;
  }
  return j;
}

json fleetPlanToJson(const Scenario& s, const FleetPlan& plan, const PlanJsonOptions& options) {
  // The fleet as one record with the single-vessel keys: sums over the vessels, no common path.
  PlanResult whole;
  whole.planner = plan.vessels.empty() ? std::string{} : plan.vessels.front().voyage.planner;
  whole.feasible = plan.feasible;
  whole.compute_time = plan.compute_time;
  whole.message = plan.message;
  for (const FleetVesselPlan& v : plan.vessels) {
    whole.path_length += v.voyage.path_length;
    whole.sailing_time += v.voyage.feasible ? v.voyage.sailing_time : kInfinity;
    whole.iterations += v.voyage.iterations;
    whole.tree_size += v.voyage.tree_size;
  }
  PlanJsonOptions top = options;
  top.origin.reset();
  json j = planResultToJson(whole, top);
  json fleet = json::array();
  for (std::size_t v = 0; v < plan.vessels.size(); ++v) {
    const FleetVesselPlan& vp = plan.vessels[v];
    json order = json::array();
    for (std::size_t t : vp.order) order.push_back(s.mission->targets[t].name);
    json e = planResultToJson(vp.voyage, options);
    e.erase("tree");
    json entry{{"name", vp.name},
               {"order", std::move(order)},
               {"sails", vp.sails},
               {"feasible", vp.voyage.feasible},
               {"sailing_time", numberOrNull(vp.voyage.sailing_time)},
               {"total_time", numberOrNull(vp.total_time)},
               {"path_length", numberOrNull(vp.voyage.path_length)},
               {"path", pathJson(vp.voyage.path)},
               {"message", vp.voyage.message},
               {"iterations", vp.voyage.iterations}};
    if (options.timings) entry["compute_time"] = numberOrNull(vp.voyage.compute_time);
    if (e.contains("path_geo")) entry["path_geo"] = e["path_geo"];
    if (vp.mission) entry["mission"] = missionPlanToJson(*vp.mission, /*timings=*/false);
    fleet.push_back(std::move(entry));
  }
  j["fleet"] = std::move(fleet);
  j["makespan"] = numberOrNull(plan.makespan);
  j["total_time"] = numberOrNull(plan.total_time);
  j["allocation"] = fleetAllocationToJson(plan.allocation, options.timings);
  return j;
}

json fleetSimToJson(const FleetSimResult& r, const Scenario* scenario, const SimJsonOptions& options) {
  json j;
  j["global"] = r.global_planner;
  j["local"] = r.local_planner;
  j["seed"] = r.seed;
  j["scenario"] = scenario ? json(scenario->name) : json(nullptr);
  j["scenario_file"] = scenario ? json(scenario->file.string()) : json(nullptr);
  j["reached_goal"] = r.reached_goal;
  j["message"] = r.message;
  double length = 0.0, sailing = 0.0;
  int replans = 0, failed = 0;
  for (const FleetVesselRun& v : r.vessels) {
    length += v.result.path_length;
    sailing += v.result.sailing_time;
    replans += v.result.replans;
    failed += v.result.failed_replans;
  }
  j["path_length"] = finiteOrNull(length);
  j["sailing_time"] = finiteOrNull(sailing);
  j["collisions"] = r.collisions;
  j["fleet_collisions"] = r.fleet_collisions;
  if (options.timings) j["compute_time"] = finiteOrNull(r.compute_time);
  j["replans"] = replans;
  j["failed_replans"] = failed;
  j["makespan"] = finiteOrNull(r.makespan);
  j["total_time"] = finiteOrNull(r.total_time);
  j["allocation"] = fleetAllocationToJson(r.allocation, options.timings);

  json fleet = json::array();
  for (const FleetVesselRun& v : r.vessels) {
    // The vessel's run as `simulate --json` writes one, then the fleet's keys over it.
    json e = simResultToJson(v.result, scenario, options);
    for (const char* key : {"global", "local", "scenario", "scenario_file", "origin"}) e.erase(key);
    json path = json::array();
    for (const TrajectorySample& p : v.result.trajectory) path.push_back({p.x, p.y});
    e["name"] = v.name;
    e["order"] = v.order;
    e["sails"] = v.sails;
    e["total_time"] = finiteOrNull(v.total_time);
    e["targets_reached"] = v.result.mission ? v.result.mission->targets_reached : 0;
    e["path"] = std::move(path);
    e["fleet_collisions"] = v.fleet_collisions;
    fleet.push_back(std::move(e));
  }
  j["fleet"] = std::move(fleet);
  return j;
}

}  // namespace usvplan
