#pragma once
// The `mission` object of `plan --json` and `simulate --json` (docs/missions.md, "Outputs").
#include <nlohmann/json.hpp>

#include "usvplan/mission/voyage.hpp"
#include "usvplan/sim/sim_result.hpp"

namespace usvplan {

/// {order: [names], legs: [{from, to, sailing_time, path_length, arrival_time, departure_time}],
///  total_time, order_lower_bound, order_estimate, order_method, proven_optimal, (matrix_cpu, order_cpu)}.
nlohmann::json missionPlanToJson(const MissionPlan& plan, bool timings = true);
/// The sailed mission: the same fields, the legs as sailed (times from the simulation clock).
nlohmann::json missionRunToJson(const MissionRun& run);

}  // namespace usvplan
