// A scenario's fleet (fleet.hpp): per-vessel matrices, the allocation, each vessel's share as a
// single-vessel mission.
#include "usvplan/mission/fleet.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "usvplan/core/error.hpp"
#include "usvplan/core/rng.hpp"
#include "usvplan/core/timer.hpp"
#include "usvplan/cost/sailing_time.hpp"

namespace usvplan {
namespace {

mission::EndMode vesselEnd(const Scenario& s, const FleetVessel& f) {
  if (s.mission->return_to_start) return mission::EndMode::ReturnToStart;
  return f.goal ? mission::EndMode::Goal : mission::EndMode::FreeEnd;
}

}  // namespace

std::uint64_t fleetVesselSeed(std::uint64_t seed, std::size_t v) {
  return splitmix64(seed ^ splitmix64(static_cast<std::uint64_t>(v) + 0x5DEECE66Dull));
}

bool vesselSails(const Scenario& s, std::size_t v, const std::vector<std::size_t>& order) {
  return !order.empty() || s.fleet.at(v).goal.has_value();
}

Scenario vesselScenario(const Scenario& s, std::size_t v, const std::vector<std::size_t>& order) {
  if (v >= s.fleet.size()) throw InputError(s.file.string(), "fleet", fmt::format("has no vessel {}", v));
  const FleetVessel& f = s.fleet[v];
  Scenario out = s;
  out.fleet.clear();
  out.name = s.name + "/" + f.name;
  out.start = f.start;
  out.vessel = f.vessel;
  if (out.sensing) out.sensing->seed = fleetVesselSeed(s.sensing->seed, v);
  if (f.goal) out.goal = *f.goal;
  if (order.empty()) {
    out.mission.reset();
    if (!f.goal) out.goal = GoalSpec{f.start.position, s.goal.tolerance};  // nowhere to go: it stays
  } else {
    MissionSpec m = *s.mission;
    m.targets.clear();
    for (std::size_t t : order) m.targets.push_back(s.mission->targets.at(t));
    m.optimise = false;  // the allocation's order
    m.end_at_last_target = !f.goal && !m.return_to_start;
    if (m.return_to_start) out.goal = GoalSpec{f.start.position, s.goal.tolerance};
    if (m.end_at_last_target) out.goal = GoalSpec{m.targets.back().position, m.targets.back().tolerance};
    out.mission = std::move(m);
  }
  if (!f.heading_given) {
    // As for one vessel: the bearing of the first point it makes for.
    const Vec2 aim = out.mission ? out.mission->targets.front().position : out.goal.position;
    if (distance(aim, f.start.position) > 0.0) out.start.heading = (aim - f.start.position).angle();
  }
  return out;
}

FleetAllocation allocateFleet(const Scenario& s, double t0) {
  if (s.fleet.empty()) throw InputError(s.file.string(), "fleet", "the scenario has no fleet");
  FleetAllocation out;
  out.orders.assign(s.fleet.size(), {});
  if (!s.mission) {
    out.result.vessels.assign(s.fleet.size(), {});
    out.result.message = "no mission: each vessel sails to its goal";
    return out;
  }
  const std::size_t k = s.mission->targets.size();
  std::vector<std::size_t> all(k);
  for (std::size_t t = 0; t < k; ++t) all[t] = t;
  std::vector<double> dwell;
  for (const MissionTarget& t : s.mission->targets) dwell.push_back(t.dwell);

  mission::FleetProblem problem;
  problem.objective =
      s.mission->objective == MissionObjective::Total ? mission::FleetObjective::Total : mission::FleetObjective::Makespan;
  for (std::size_t v = 0; v < s.fleet.size(); ++v) {
    // The vessel's own scenario with every target: its start, speed and end give its matrix.
    const Scenario own = vesselScenario(s, v, all);
    std::vector<std::vector<double>> m = missionMatrix(own, t0, out.matrix_cpu);
    problem.vessels.push_back({m, dwell, vesselEnd(s, s.fleet[v])});
    out.matrices.push_back(std::move(m));
  }
  if (s.current->timeVarying())
    out.note = "time-varying current: the vessels' matrices are taken at t0 and not re-timed; the bound is on them";
  out.result = mission::allocateTargets(problem);
  if (out.result.status == mission::SolveStatus::Solved)
    for (std::size_t v = 0; v < s.fleet.size(); ++v)
      for (int t : out.result.vessels[v].order) out.orders[v].push_back(static_cast<std::size_t>(t - 1));
  return out;
}

FleetPlan planFleet(const Scenario& s, const std::string& planner_name, const PlanRequest& request, std::uint64_t seed) {
  FleetPlan fp;
  fp.allocation = allocateFleet(s, request.t0);
  fp.compute_time = fp.allocation.matrix_cpu + fp.allocation.result.cpu_seconds;
  if (s.mission && fp.allocation.result.status != mission::SolveStatus::Solved) {
    fp.feasible = false;
    fp.makespan = fp.total_time = kInfinity;
    fp.message = "no allocation of the mission's targets can be sailed: " + fp.allocation.result.message;
    for (const FleetVessel& f : s.fleet) {
      FleetVesselPlan vp;
      vp.name = f.name;
      vp.voyage.planner = planner_name;
      vp.voyage.sailing_time = kInfinity;
      vp.total_time = kInfinity;
      fp.vessels.push_back(std::move(vp));
    }
    return fp;
  }
  fp.feasible = true;
  for (std::size_t v = 0; v < s.fleet.size(); ++v) {
    FleetVesselPlan vp;
    vp.name = s.fleet[v].name;
    vp.order = fp.allocation.orders[v];
    vp.sails = vesselSails(s, v, vp.order);
    const Scenario own = vesselScenario(s, v, vp.order);
    const auto planner = makeGlobalPlanner(planner_name, s.params);
    Rng rng(fleetVesselSeed(seed, v));
    PlanRequest r = request;
    r.scenario = &own;
    r.start = own.start.position;
    r.goal = own.goal.position;
    r.goal_tolerance = own.goal.tolerance;
    r.warm_start.clear();
    if (!vp.sails) {
      vp.voyage.planner = planner->name();
      vp.voyage.feasible = true;
      vp.voyage.path = {own.start.position};
      vp.voyage.message = "no target and no goal: stays at its start";
      vp.total_time = 0.0;
    } else if (own.mission) {
      vp.mission = planMission(own, *planner, r, rng);
      vp.voyage = vp.mission->voyage;
      vp.total_time = vp.mission->total_time;
    } else {
      vp.voyage = planner->plan(r, rng);
      vp.total_time = vp.voyage.feasible ? vp.voyage.sailing_time : kInfinity;
    }
    if (vp.mission) fp.compute_time += vp.voyage.compute_time - vp.mission->order.matrix_cpu - vp.mission->order.order_cpu;
    else fp.compute_time += vp.voyage.compute_time;
    if (!vp.voyage.feasible) {
      fp.feasible = false;
      if (fp.message.empty()) fp.message = fmt::format("{}: {}", vp.name, vp.voyage.message);
    }
    fp.makespan = std::max(fp.makespan, vp.voyage.feasible ? vp.total_time : kInfinity);
    fp.total_time += vp.voyage.feasible ? vp.total_time : kInfinity;
    fp.vessels.push_back(std::move(vp));
  }
  return fp;
}

}  // namespace usvplan
