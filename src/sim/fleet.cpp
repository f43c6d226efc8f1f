// A fleet sailed in lockstep (fleet.hpp).
#include "usvplan/sim/fleet.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <memory>

#include "usvplan/core/error.hpp"
#include "usvplan/core/timer.hpp"

namespace usvplan {
namespace {

/// What the others see of vessel v: its position and velocity over ground (surge and sway
/// turned by the heading, plus the current where it is), or standing still when it is not
/// under way (finished, or never sailing).
ShipState seenAs(const VesselState& s, const CurrentField& current, double t, bool under_way) {
  if (!under_way) return {s.position, Vec2{}};
  return {s.position, VesselModel::groundVelocity(s, current.at(s.position, t))};
}

/// The states of every vessel but v, in fleet order (as they were added to v's ships).
std::vector<ShipState> othersOf(std::size_t v, const std::vector<ShipState>& all) {
  std::vector<ShipState> out;
  out.reserve(all.size());
  for (std::size_t u = 0; u < all.size(); ++u)
    if (u != v) out.push_back(all[u]);
  return out;
}

}  // namespace

FleetSimResult simulateFleet(const Scenario& s, const std::string& global_name, const std::string& local_name,
                             const FleetSimOptions& options) {
  if (s.fleet.empty()) throw InputError(s.file.string(), "fleet", "the scenario has no fleet");
  // Every name is checked before any planning starts.
  (void)makeGlobalPlanner(global_name, s.params);
  (void)makeLocalPlanner(local_name, s);

  FleetSimResult out;
  out.global_planner = global_name;
  out.local_planner = local_name;
  out.seed = options.seed;
  out.allocation = allocateFleet(s, 0.0);
  out.compute_time = out.allocation.matrix_cpu + out.allocation.result.cpu_seconds;
  const std::size_t n = s.fleet.size();
  out.vessels.resize(n);
  for (std::size_t v = 0; v < n; ++v) {
    out.vessels[v].name = s.fleet[v].name;
    if (s.mission)
      for (std::size_t t : out.allocation.orders[v]) out.vessels[v].order.push_back(s.mission->targets[t].name);
  }
  if (s.mission && out.allocation.result.status != mission::SolveStatus::Solved) {
    out.message = "no allocation of the mission's targets can be sailed: " + out.allocation.result.message;
    for (FleetVesselRun& run : out.vessels) {
      run.sails = false;
      run.result.message = out.message;
    }
    return out;
  }

  // Each vessel's own scenario, with the other vessels appended to its ships (fleet order).
  std::vector<std::unique_ptr<Scenario>> scenes;
  for (std::size_t v = 0; v < n; ++v)
    scenes.push_back(std::make_unique<Scenario>(vesselScenario(s, v, out.allocation.orders[v])));
  const std::size_t first_vessel_ship = s.ships.size();
  for (std::size_t v = 0; v < n; ++v) {
    for (std::size_t u = 0; u < n; ++u) {
      if (u == v) continue;
      const Scenario& su = *scenes[u];
      VesselState at_start;
      at_start.position = su.start.position;
      at_start.heading = su.start.heading;
      at_start.u = su.vessel.speed;
      const bool sails = vesselSails(s, u, out.allocation.orders[u]);
      const ShipState st = seenAs(at_start, *s.current, 0.0, sails);
      // The track is a placeholder: the fleet sets the true state every cycle.
      scenes[v]->ships.push_back(
          Ship{s.fleet[u].name, s.fleet[u].vessel.radius, ShipTrack::constantVelocity(st.position, st.velocity), true, AisClass::B});
    }
  }

  // Own planner objects and generator per vessel.
  std::vector<std::unique_ptr<GlobalPlanner>> globals(n);
  std::vector<std::unique_ptr<LocalPlanner>> locals(n);
  std::vector<std::unique_ptr<Simulation>> sims(n);
  for (std::size_t v = 0; v < n; ++v) {
    out.vessels[v].sails = vesselSails(s, v, out.allocation.orders[v]);
    if (!out.vessels[v].sails) continue;
    globals[v] = makeGlobalPlanner(global_name, s.params);
    locals[v] = makeLocalPlanner(local_name, s);
    SimOptions so;
    so.seed = fleetVesselSeed(options.seed, v);
    so.global_budget = options.global_budget;
    sims[v] = std::make_unique<Simulation>(*scenes[v], *globals[v], *locals[v], so);
  }

  // Where each vessel is: a simulated one's own state, else its start.
  auto stateOf = [&](std::size_t v, bool next, double t) -> ShipState {
    if (!sims[v]) {
      VesselState st;
      st.position = scenes[v]->start.position;
      return seenAs(st, *s.current, t, false);
    }
    const Simulation& sim = *sims[v];
    if (next) return seenAs(sim.nextOwn(), *s.current, t, true);
    return seenAs(sim.own(), *s.current, t, !sim.done());
  };

  double t_limit = 0.0;
  for (const auto& sim : sims)
    if (sim) t_limit = std::max(t_limit, SimParams::from(s.params).sim_time_limit);
  long last_progress = -1;
  std::vector<ShipState> now(n), next(n);
  std::vector<bool> begun(n, false);
  for (;;) {
    double t = -1.0;
    for (const auto& sim : sims)
      if (sim && !sim->done()) t = sim->time();
    if (t < 0.0) break;  // every vessel done
    if (options.progress && static_cast<long>(t) != last_progress) {
      last_progress = static_cast<long>(t);
      options.progress(t, t_limit);
    }
    for (std::size_t v = 0; v < n; ++v) now[v] = stateOf(v, false, t);
    for (std::size_t v = 0; v < n; ++v) {
      begun[v] = sims[v] && !sims[v]->done();
      if (!begun[v]) continue;
      sims[v]->setShipStates(first_vessel_ship, othersOf(v, now));
      sims[v]->beginStep();
    }
    const double dt = 1.0 / SimParams::from(scenes.front()->params).control_rate;
    for (std::size_t v = 0; v < n; ++v) next[v] = begun[v] ? stateOf(v, true, t + dt) : now[v];
    for (std::size_t v = 0; v < n; ++v) {
      if (!begun[v]) continue;
      sims[v]->setShipStates(first_vessel_ship, othersOf(v, next));
      sims[v]->endStep();
    }
  }

  // Results, times and the collisions counted once.
  out.reached_goal = true;
  out.makespan = 0.0;
  out.total_time = 0.0;
  for (std::size_t v = 0; v < n; ++v) {
    FleetVesselRun& run = out.vessels[v];
    const Scenario& sc = *scenes[v];
    if (!sims[v]) {
      run.result.global_planner = global_name;
      run.result.local_planner = local_name;
      run.result.seed = fleetVesselSeed(options.seed, v);
      run.result.reached_goal = true;
      run.result.trajectory.push_back({0.0, sc.start.position.x, sc.start.position.y, sc.start.heading, 0.0, 0.0});
      run.result.message = "no target and no goal: stayed at its start";
      run.total_time = 0.0;
    } else {
      run.result = sims[v]->finish();
      if (run.result.reached_goal) {
        if (run.result.mission) {
          run.total_time = run.result.mission->total_time;
          if (sc.mission->end_at_last_target) run.total_time += sc.mission->targets.back().dwell;
        } else {
          run.total_time = run.result.sailing_time;
        }
      }
    }
    out.reached_goal = out.reached_goal && run.result.reached_goal;
    out.makespan = std::max(out.makespan, run.total_time);
    out.total_time += run.total_time;
    out.compute_time += run.result.compute_time;
  }
  auto contacts = [&](std::size_t v, const std::string& with) {
    int c = 0;
    for (const CollisionEvent& e : out.vessels[v].result.collision_events) c += e.with == with ? 1 : 0;
    return c;
  };
  for (std::size_t v = 0; v < n; ++v) {
    for (const CollisionEvent& e : out.vessels[v].result.collision_events) {
      bool with_vessel = false;
      for (const FleetVessel& f : s.fleet) with_vessel = with_vessel || e.with == f.name;
      if (with_vessel) ++out.vessels[v].fleet_collisions;
      else ++out.collisions;
    }
    for (std::size_t u = v + 1; u < n; ++u)
      out.fleet_collisions += std::max(contacts(v, s.fleet[u].name), contacts(u, s.fleet[v].name));
  }
  out.collisions += out.fleet_collisions;
  int reached = 0;
  for (const FleetVesselRun& run : out.vessels) reached += run.result.reached_goal ? 1 : 0;
  out.message = out.reached_goal ? fmt::format("every vessel reached its end; makespan {:.2f} s", out.makespan)
                                 : fmt::format("{} of {} vessels reached their end", reached, n);
  return out;
}

}  // namespace usvplan
