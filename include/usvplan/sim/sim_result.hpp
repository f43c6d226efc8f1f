#pragma once
// What a simulated voyage reports (docs/simulation.md): the track, every metric of the paper's
// Tables 6-8, the encounters with their COLREGs verdicts and the event log. The JSON writer
// (report/sim_json.hpp), the pictures and the Python module read it.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "usvplan/core/vec2.hpp"
#include "usvplan/global/planner.hpp"

namespace usvplan {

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

}  // namespace usvplan
