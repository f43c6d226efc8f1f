#pragma once
// A fleet sailed (docs/fleet.md, "Simulation"): the allocation (mission/fleet.hpp), then one
// Simulation per vessel, each with its own global and local planner objects (built from the
// same names) and its own generator, stepped in lockstep. To each vessel the others are ships:
// its scenario carries them as ships whose true states the fleet sets every cycle
// (Simulation::setShipStates), so the sense stage (with `sensing:` too: AIS class B reports),
// the local planner's COLREGs, the collision sweep, the encounter metrics and the judge treat
// them as any other ship.
//
// One control cycle: every vessel's beginStep() (replan, sense, decide, advance) on the states
// at t, in fleet order; then every vessel is given the others' states at t + dt and runs
// endStep() (collisions, arrival, clock). A vessel's decision reads only its own state and the
// others' states at t, so the order of the vessels within a cycle does not change the result;
// they run in series (deterministic by seed). A vessel that has finished (reached its end, or
// failed its first plan), or has nothing to sail, stays where it is as a stationary ship.
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "usvplan/mission/fleet.hpp"
#include "usvplan/sim/simulator.hpp"

namespace usvplan {

struct FleetSimOptions {
  std::uint64_t seed{1};  ///< vessel v runs with fleetVesselSeed(seed, v)
  PlanBudget global_budget;
  /// Called about once per simulated second with (t, the longest vessel time limit).
  std::function<void(double t, double t_limit)> progress;
};

struct FleetVesselRun {
  std::string name;
  std::vector<std::string> order;  ///< its targets' names, in visiting order
  bool sails{true};                ///< false: no target and no goal (not simulated; stays at its start)
  /// Its run; the other vessels appear in it as ships (encounters, collisions, closest distances).
  SimResult result;
  /// s: from t = 0 to the end of its voyage, dwells included (the last target's too when it
  /// ends there); +inf when it did not get there.
  double total_time{std::numeric_limits<double>::infinity()};
  int fleet_collisions{0};  ///< its collisions with other fleet vessels
};

struct FleetSimResult {
  std::string global_planner, local_planner;
  std::uint64_t seed{0};
  FleetAllocation allocation;
  std::vector<FleetVesselRun> vessels;  ///< in fleet order
  bool reached_goal{false};             ///< every vessel reached its end
  double makespan{std::numeric_limits<double>::infinity()};    ///< s: the latest vessel's total_time
  double total_time{std::numeric_limits<double>::infinity()};  ///< s: the vessels' total_time summed
  /// Distinct collisions: every vessel's with ships and islands, plus every contact between two
  /// fleet vessels counted once (both vessels' runs record it).
  int collisions{0};
  int fleet_collisions{0};  ///< the contacts between fleet vessels among them
  double compute_time{0};   ///< CPU s: allocation + every vessel's global and local planning
  std::string message;
};

/// Allocates and sails the fleet of `scenario` (InputError without a fleet or for an unknown
/// planner name). The scenario must outlive nothing: the result holds no reference to it.
FleetSimResult simulateFleet(const Scenario& scenario, const std::string& global_planner, const std::string& local_planner,
                             const FleetSimOptions& options = {});

}  // namespace usvplan
