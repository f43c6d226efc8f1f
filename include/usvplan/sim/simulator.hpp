#pragma once
// The simulator: clock, own ship, traffic, live current, global + local planner, replanning,
// swept collision detection, metrics and an event log. Replaces the paper's Unity simulation.
#include <cstdint>
#include <functional>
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
  /// When set, sail this path (start ... goal) instead of planning at t = 0: a saved plan, or a
  /// test's exact track. first_plan then reports planner "given" with its eq. 4/eq. 6 figures;
  /// replanning (if any) still uses global_planner.
  std::optional<std::vector<Vec2>> global_path;
  /// Called about once per simulated second with (t, sim_time_limit); for a progress line.
  /// Must not influence the run (it only sees the clock).
  std::function<void(double t, double t_limit)> progress;
  /// The COLREGs thresholds the after-run compliance judge uses (colregsThresholds of these);
  /// unset: the scenario's own. `usvplan tune` pins them to the untuned values, so a candidate
  /// that loosens colregs_dcpa_safe cannot also loosen the judge that scores it.
  std::optional<PlannerParams> judge_params;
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

/// One line of the run's event log: replans (and why), failed replans, collisions, arrival,
/// and the local planner's note whenever it changes ("local: give-way TS3").
struct SimEvent {
  double t{0};
  std::string what;
};

struct EncounterRecord {
  std::string ship;
  std::string type;      ///< head-on, crossing-give-way, crossing-stand-on, overtaking, overtaken, none
  double cpa{0};         ///< m, closest distance between hulls' centres over the run
  double t_cpa{0};       ///< s, when it happened
  std::string side;      ///< which side of own ship the other passed: port / starboard / ahead / astern
  double bearing{0};     ///< rad, relative bearing of the other ship off the own bow at the CPA (CCW +)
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
  int replans{0};          ///< successful replans (each adds to global_paths)
  int failed_replans{0};   ///< replans that found no feasible path (the old path was kept)
  std::vector<TrajectorySample> trajectory;
  std::vector<EncounterRecord> encounters;
  std::vector<CollisionEvent> collision_events;
  std::vector<std::vector<Vec2>> global_paths;  ///< first plan, then each replan
  PlanResult first_plan;
  /// Per ship, m: the smallest hull-to-hull gap over the run (centre distance minus both radii;
  /// negative while hulls overlap).
  std::vector<std::pair<std::string, double>> closest_ship_distance;
  std::vector<double> replan_times;  ///< s, when each successful replan happened
  std::string vessel_model;          ///< "kinematic" or "3dof"
  std::vector<SimEvent> events;      ///< the event log, in time order
  std::string message;
};

/// Limits of one run (docs/reliability.md), refused with InputError before anything is
/// allocated: the trajectory holds one sample per control step (sim_time_limit x control_rate),
/// and the COLREGs judge keeps one sample per ship per step.
inline constexpr double kMaxSimSteps = 1.0e7;
inline constexpr double kMaxShipSteps = 1.0e7;

/// Runs one simulation. Throws InputError for unknown planner names; an unreachable goal ends
/// with reached_goal = false and a message.
SimResult simulate(const SimRequest& request);

}  // namespace usvplan
