#pragma once
// The simulator: clock, own ship, traffic, live current, global + local planner, replanning,
// swept collision detection, metrics and an event log. Replaces the paper's Unity simulation.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "usvplan/global/planner.hpp"
#include "usvplan/local/planner.hpp"
#include "usvplan/scenario/scenario.hpp"
#include "usvplan/vessel/model.hpp"

namespace usvplan {

struct SimRequest {
  const Scenario* scenario{nullptr};
  std::string global_planner{"coc-rrtstar"};
  std::string local_planner{"proposed"};
  std::uint64_t seed{1};
  PlanBudget global_budget;  ///< default: the planner's default
};

struct TrajectorySample {
  double t, x, y, heading, u, r;
};

struct CollisionEvent {
  double t{0};
  std::string with;   ///< ship name, or "island[3]"
  bool ship{false};
  Vec2 position;
};

struct EncounterRecord {
  std::string ship;
  std::string type;      ///< head-on, crossing-give-way, crossing-stand-on, overtaking, overtaken, none
  double cpa{0};         ///< m, closest distance between hulls' centres over the run
  double t_cpa{0};       ///< s, when it happened
  std::string side;      ///< which side of own ship the other passed: port / starboard / ahead / astern
  bool compliant{true};
  std::string reason;    ///< why not compliant (empty when compliant)
};

struct SimResult {
  std::string global_planner, local_planner;
  std::uint64_t seed{0};
  bool reached_goal{false};
  double path_length{0};   ///< distance sailed, m
  double sailing_time{0};  ///< s until the goal (or the time limit)
  int collisions{0};
  double compute_time{0};         ///< CPU s: global + local
  double global_compute_time{0};  ///< CPU s
  double local_compute_time{0};   ///< CPU s
  int replans{0};
  std::vector<TrajectorySample> trajectory;
  std::vector<EncounterRecord> encounters;
  std::vector<CollisionEvent> collision_events;
  std::vector<std::vector<Vec2>> global_paths;  ///< first plan, then each replan
  PlanResult first_plan;
  std::vector<std::pair<std::string, double>> closest_ship_distance;  ///< per ship, m
  std::string message;
};

/// Runs one simulation. Throws InputError for unknown planner names; an unreachable goal ends
/// with reached_goal = false and a message.
SimResult simulate(const SimRequest& request);

}  // namespace usvplan
