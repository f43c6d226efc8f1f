#pragma once
// What a simulated voyage reports (docs/simulation.md): the track, every metric of the paper's
// Tables 6-8, the encounters with their COLREGs verdicts and the event log. The JSON writer
// (report/sim_json.hpp), the pictures and the Python module read it.
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "usvplan/core/vec2.hpp"
#include "usvplan/global/planner.hpp"
#include "usvplan/local/tracker_params.hpp"
#include "usvplan/scenario/sensing.hpp"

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
  /// s, the judge's window: type latched, encounter over, Rule 17(b)'s onset (stand-on types);
  /// NaN where there is none (sim/colregs_judge.hpp, ComplianceVerdict).
  double t_latched{std::numeric_limits<double>::quiet_NaN()};
  double t_released{std::numeric_limits<double>::quiet_NaN()};
  double t_rule17b{std::numeric_limits<double>::quiet_NaN()};
};

/// One leg of a sailed mission, as the simulation clock measured it.
struct MissionRunLeg {
  std::string from, to;     ///< voyage point names ("start", a target's, "goal")
  double departure_time{0}; ///< s
  double arrival_time{std::numeric_limits<double>::infinity()};  ///< s (+inf: not reached)
  double sailing_time{std::numeric_limits<double>::infinity()};  ///< s, arrival - departure
  double path_length{0};    ///< m sailed on the leg
};

/// A sailed mission (docs/missions.md, "Sailing a mission").
struct MissionRun {
  std::vector<std::string> order;  ///< targets in visiting order
  std::vector<MissionRunLeg> legs; ///< the legs begun, in order
  double total_time{std::numeric_limits<double>::infinity()};  ///< s: arrival at the end, dwells included
  int targets_reached{0};
  std::string order_method;
  double order_estimate{0}, order_lower_bound{0};  ///< s, from the order's matrix (NaN for a given order)
};

/// One ship as the sensors saw it and the tracker followed it (docs/simulation.md, "Sensing").
/// The errors compare the track the local planner was given with the truth, over the control
/// cycles in which the ship had a track (NaN when it never had one).
struct ShipSensingRecord {
  std::string ship;
  bool ais{true};               ///< transmits AIS
  long reports{0};              ///< AIS reports received
  long lost{0};                 ///< AIS reports lost (dropout)
  long radar_detections{0};
  long late_reports{0};         ///< reports older than the track's newest, filtered in their place
  long discarded_reports{0};    ///< reports too late for track_reorder_window
  long tracked_cycles{0};       ///< control cycles with a track
  long track_drops{0};          ///< tracks dropped for silence
  double position_rmse{0};      ///< m, root mean square of |track - truth| over tracked cycles
  double velocity_rmse{0};      ///< m/s, likewise
  double max_position_error{0}; ///< m
};

/// What `sensing:` did over a run.
struct SensingSummary {
  SensingSpec spec;
  TrackerParams tracker;
  long cycles{0};  ///< control cycles sensed
  std::vector<ShipSensingRecord> ships;
  double compute_time{0};  ///< CPU s of the sensors and the tracker together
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
  /// With a mission: its order and legs as sailed. sailing_time is then the whole voyage's,
  /// dwells excluded.
  std::optional<MissionRun> mission;
  /// Only when the scenario has `sensing:`.
  std::optional<SensingSummary> sensing;
  std::string message;
};

}  // namespace usvplan
