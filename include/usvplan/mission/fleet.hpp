#pragma once
// A scenario's fleet (`fleet:`, docs/fleet.md): the mission's targets shared out among several
// vessels and each vessel's share planned as a single-vessel mission.
//
//  1. one sailing-time matrix per vessel (its own start, speed and end) from the mission
//     matrix code (voyage.hpp, missionMatrix: one lattice search per departure point);
//  2. allocateTargets (allocation.hpp): every target to one vessel, an order per vessel, least
//     makespan or total time, with a lower bound;
//  3. per vessel a single-vessel scenario (vesselScenario): its start, vessel, goal (or the end
//     at its last target) and its share in the allocated order (`order: given`), whose legs
//     planMission plans as for one vessel.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "usvplan/global/planner.hpp"
#include "usvplan/mission/allocation.hpp"
#include "usvplan/mission/voyage.hpp"
#include "usvplan/scenario/scenario.hpp"

namespace usvplan {

struct FleetAllocation {
  mission::FleetResult result;                   ///< the allocation as solved (targets numbered 1..k)
  std::vector<std::vector<std::size_t>> orders;  ///< per vessel: indices into mission->targets, in visiting order
  double matrix_cpu{0};                          ///< CPU s: every vessel's matrix rows
  /// Per vessel the matrix over [its start, the k targets, its goal (absent when it ends at its
  /// last target or returns to its start)], s, departing at t0.
  std::vector<std::vector<std::vector<double>>> matrices;
  /// In a time-varying current the matrices are taken at t0 (no re-timing for a fleet), so the
  /// bound holds for that matrix only; this then says so.
  std::string note;
};

/// The allocation of `scenario`'s mission among its fleet, departing at t0. InputError for a
/// scenario without a fleet. A fleet without a mission gets an empty allocation (each vessel
/// sails to its goal). An allocation that no assignment can sail comes back with
/// result.status != Solved and empty orders.
FleetAllocation allocateFleet(const Scenario& scenario, double t0 = 0.0);

/// The single-vessel scenario of fleet vessel `v` visiting `order` (indices into
/// mission->targets) in that order: its start (heading re-aimed at its first point when the
/// file gave none), vessel, goal; its targets as an `order: given` mission that ends at its
/// goal, at its start (return_to_start) or at its last target (no goal); without targets
/// and with a goal, no mission. The fleet is cleared; the scenario's ships, islands, current,
/// parameters and sensing (its seed derived from the vessel's index) are kept.
Scenario vesselScenario(const Scenario& scenario, std::size_t v, const std::vector<std::size_t>& order);

/// Whether vessel v has anything to sail with this share: targets, or a goal.
bool vesselSails(const Scenario& scenario, std::size_t v, const std::vector<std::size_t>& order);

/// A seed of its own for fleet vessel `v` from the run's seed (SplitMix64 streams): the vessels'
/// generators are independent and each reproducible.
std::uint64_t fleetVesselSeed(std::uint64_t seed, std::size_t v);

struct FleetVesselPlan {
  std::string name;
  std::vector<std::size_t> order;     ///< indices into mission->targets
  bool sails{true};                   ///< false: no target and no goal: it stays at its start
  std::optional<MissionPlan> mission; ///< with targets: its voyage, leg by leg
  PlanResult voyage;                  ///< the whole voyage (a direct start -> goal plan without targets)
  double total_time{0};               ///< s: from t0 to the end of the voyage, dwells included
};

struct FleetPlan {
  FleetAllocation allocation;
  std::vector<FleetVesselPlan> vessels;  ///< in fleet order
  bool feasible{false};                  ///< every vessel's voyage is
  double makespan{0};                    ///< s: the latest vessel's total_time (+inf when one is infeasible)
  double total_time{0};                  ///< s: the vessels' total_time summed
  double compute_time{0};                ///< CPU s: matrices + allocation + every leg's plan
  std::string message;
};

/// Allocates, then plans every vessel's voyage with its own planner object (built by name from
/// the scenario's parameters) and its own generator (fleetVesselSeed(seed, v)). `request` is the
/// voyage's (its budget and record_tree are used; start, goal and t0 are each vessel's).
FleetPlan planFleet(const Scenario& scenario, const std::string& planner, const PlanRequest& request, std::uint64_t seed);

}  // namespace usvplan
