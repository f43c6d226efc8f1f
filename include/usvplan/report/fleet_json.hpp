#pragma once
// A fleet's plan and run as JSON (docs/fleet.md, "Outputs"): the record of `plan --json` and
// `simulate --json` on a scenario with `fleet:`. Non-finite numbers are null.
#include <nlohmann/json.hpp>

#include "usvplan/mission/fleet.hpp"
#include "usvplan/report/plan_json.hpp"
#include "usvplan/report/sim_json.hpp"
#include "usvplan/sim/fleet.hpp"

namespace usvplan {

/// {method, objective, status, makespan, total, lower_bound, gap, proven_optimal, message, note,
///  (matrix_cpu, allocation_cpu)}: the allocation as solved on the vessels' matrices.
nlohmann::json fleetAllocationToJson(const FleetAllocation& allocation, bool timings = true);

/// The planResultToJson fields for the fleet as a whole (planner, feasible, path: [] , path_length
/// and sailing_time summed over the vessels, iterations, tree_size, message, extra), then
/// `fleet: [{name, order, sailing_time, path_length, path, total_time, feasible, mission}]`,
/// `makespan`, `total_time` and `allocation`.
nlohmann::json fleetPlanToJson(const Scenario& scenario, const FleetPlan& plan, const PlanJsonOptions& options = {});

/// The run: global, local, seed, scenario, scenario_file, reached_goal, message, path_length and
/// sailing_time summed, collisions (distinct), fleet_collisions, replans, makespan, total_time,
/// allocation, and `fleet: [{name, order, reached_goal, targets_reached, sailing_time,
/// total_time, path_length, path, collisions, fleet_collisions, encounters, collision_events,
/// closest_ship_distance, replans, global_path, trajectory, events, mission}]`.
nlohmann::json fleetSimToJson(const FleetSimResult& result, const Scenario* scenario, const SimJsonOptions& options = {});

}  // namespace usvplan
