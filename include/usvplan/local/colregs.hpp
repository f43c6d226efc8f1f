#pragma once
// COLREGs for the local planner (paper 3.2.1, eq. 17; DESIGN.md "Eq. 17"; docs/local-planners.md):
// encounter classification from relative bearing, course difference and CPA/TCPA (Rules 7, 13,
// 14, 15, 17), per-ship latching so a type does not flicker, and a judge of finished encounters
// for the simulator's compliance metric.
//
// Frame: x east, y north, angles counter-clockwise from east. A positive relative bearing is on
// the port side, a negative one on the starboard side, and a starboard turn is a negative yaw rate.
#include <map>
#include <string>
#include <vector>

#include "usvplan/core/params.hpp"
#include "usvplan/core/vec2.hpp"

namespace usvplan {

enum class EncounterType {
  None,             ///< no risk of collision, or out of range
  HeadOn,           ///< Rule 14: both alter to starboard, pass port to port
  CrossingGiveWay,  ///< Rule 15: the other ship is on our starboard side: we keep out of its way
  CrossingStandOn,  ///< Rules 15/17: the other ship is on our port side: we keep course and speed
  Overtaking,       ///< Rule 13: we come up from more than 22.5 deg abaft its beam: we keep clear
  Overtaken,        ///< Rules 13/17: it overtakes us: we keep course and speed
};

/// The names used in results (EncounterRecord::type): none, head-on, crossing-give-way,
/// crossing-stand-on, overtaking, overtaken.
const char* encounterTypeName(EncounterType type);

/// Every threshold of the COLREGs logic in one place, each with its rule. The first five come
/// from PlannerParams (scenario-tunable); the others are fixed defaults documented here.
struct ColregsThresholds {
  double range{200};              ///< m, ships farther away are not classified (params.colregs_range)
  double tcpa_max{60};            ///< s, Rule 7: risk only when 0 < TCPA < tcpa_max (params.colregs_tcpa_max)
  double dcpa_safe{40};           ///< m, Rule 7: risk when DCPA < dcpa_safe (params.colregs_dcpa_safe)
  double headon_sector{0.2618};   ///< rad, Rule 14: half-width about dead ahead and about the reciprocal course
  double overtaking_sector{1.1781};  ///< rad, Rule 13: half-width of the astern sector (67.5 deg: 22.5 deg abaft the beam)
  /// rad (30 deg), Rule 14(c) "in any doubt ... assume that it does exist": a ship on a course
  /// within headon_sector of our reciprocal is head-on out to this bearing. On near-reciprocal
  /// courses each ship sees the other on the same side, so the crossing rule would make both
  /// give way (or both stand on): ill-posed, which is why Rule 14 covers them.
  double headon_doubt_sector{0.5236};
  /// s, Rule 17(b): the stand-on ship acts once TCPA drops below this while DCPA is below the
  /// hull radii sum plus standon_act_margin (the give-way ship alone can no longer avoid collision).
  double standon_act_tcpa{12};
  double standon_act_margin{10};  ///< m, Rule 17(b): see standon_act_tcpa
  double turn_tolerance{0.02};    ///< rad/s: |r| below this is "no turn" (Rule 15/14 starboard-only filter)
  double min_ship_speed{0.2};     ///< m/s: slower ships are static obstacles, not classified (Rule 3: not under way)
  /// rad (15 deg), Rule 8(b): the planner's avoidance course alters by at least this from the
  /// latched heading ("large enough to be readily apparent", no succession of small alterations).
  double min_alteration{0.2618};
  // The judge (judgeEncounter) only:
  double min_passing_distance{20};  ///< m, Rule 8(d)/16: a pass closer than this is not "well clear"
  double min_apparent_turn{0.1745}; ///< rad (10 deg), Rule 8(b): the smallest alteration that counts as a turn
  double course_tolerance{0.0873};  ///< rad (5 deg), Rule 17(a)(i): "kept her course" within this
  double speed_tolerance{0.5};      ///< m/s, Rule 17(a)(i): "kept her speed" within this

  /// The two sides' sector from dead ahead to 22.5 deg abaft the beam (112.5 deg, Rule 21(b)'s
  /// sidelight arc): the complement of the astern sector, so every bearing falls in exactly one.
  double sideSector() const { return kPi - overtaking_sector; }
};

/// The thresholds, with the scenario-tunable ones taken from params.
ColregsThresholds colregsThresholds(const PlannerParams& params);

struct ClosestApproach {
  double dcpa{0};  ///< m, distance between the centres at the closest point of approach
  double tcpa{0};  ///< s, when (negative: already past; 0 when the relative velocity is zero)
};
/// CPA of two points moving at constant velocity; rel_position = other - own, rel_velocity likewise.
ClosestApproach closestApproach(Vec2 rel_position, Vec2 rel_velocity);

struct EncounterGeometry {
  double range{0};             ///< m
  double relative_bearing{0};  ///< rad, the other ship from our bow: > 0 port, < 0 starboard
  double aspect{0};            ///< rad, we from the other ship's bow (its course over ground)
  double course_difference{0}; ///< rad, its course minus our heading
  ClosestApproach cpa;
  bool risk{false};            ///< Rule 7: in range, DCPA < dcpa_safe and 0 < TCPA < tcpa_max
};

struct EncounterAssessment {
  EncounterType type{EncounterType::None};         ///< sector_type when there is a risk, else None
  EncounterType sector_type{EncounterType::None};  ///< what the geometry alone says (None for a static ship)
  EncounterGeometry geometry;
};

/// Classifies one ship. own_velocity and other_velocity are over ground (CPA); the bearings are
/// taken from own_heading (the bow) and from the other ship's course over ground.
/// Precedence: overtaking (Rule 13(a) applies "notwithstanding" the others), overtaken,
/// head-on (bearing within headon_sector, or headon_doubt_sector in doubt, and course within
/// headon_sector of reciprocal), then crossing by side.
EncounterAssessment classifyEncounter(Vec2 own_position, double own_heading, Vec2 own_velocity, Vec2 other_position,
                                      Vec2 other_velocity, const ColregsThresholds& th);
EncounterAssessment classifyEncounter(Vec2 own_position, double own_heading, Vec2 own_velocity, Vec2 other_position,
                                      Vec2 other_velocity, const PlannerParams& params);

/// Rule 17(b): the give-way ship alone can no longer avoid collision.
bool rule17bApplies(const ClosestApproach& cpa, double radii_sum, const ColregsThresholds& th);
/// The encounter is over: range opening (TCPA <= 0) or out of range.
bool encounterOver(const EncounterGeometry& g, const ColregsThresholds& th);

/// What the latch remembers about one ship.
struct LatchedEncounter {
  EncounterType type{EncounterType::None};
  double t_latched{0};
  double held_heading{0};  ///< own heading when latched (stand-on keeps it)
  double held_speed{0};    ///< own surge speed when latched (stand-on keeps it)
  bool acting{false};      ///< stand-on: Rule 17(b) has applied (stays set until released)
  /// stand-on: course-keeping is suspended by a duty to act for another ship; when it resumes,
  /// the course and speed to keep are taken afresh.
  bool suspended{false};
  EncounterGeometry last;  ///< the latest geometry
};

/// Latches each ship's type at its first classification with a risk of collision and releases
/// it only when the encounter is over, so a wobbling geometry does not flip the rule applied.
class EncounterLatch {
 public:
  explicit EncounterLatch(ColregsThresholds th) : th_(th) {}

  /// Updates one ship and returns its latched state (type None when not latched).
  const LatchedEncounter& update(const std::string& ship, double t, Vec2 own_position, double own_heading,
                                 double own_speed, Vec2 own_velocity, Vec2 other_position, Vec2 other_velocity,
                                 double radii_sum);
  const LatchedEncounter* find(const std::string& ship) const;
  /// Mutable access for the planner (suspending and resuming course-keeping); null if unknown.
  LatchedEncounter* find(const std::string& ship);
  const std::map<std::string, LatchedEncounter>& all() const { return latched_; }
  const ColregsThresholds& thresholds() const { return th_; }

 private:
  ColregsThresholds th_;
  std::map<std::string, LatchedEncounter> latched_;
};

/// One instant of a finished encounter: both ships sampled at the same time.
struct EncounterSample {
  double t{0};
  Vec2 own_position;
  double own_heading{0};  ///< rad
  double own_u{0};        ///< own surge speed, m/s
  Vec2 other_position;
  Vec2 other_velocity;
};

struct ComplianceVerdict {
  std::string type;  ///< encounterTypeName of the latched type ("none" when never a risk)
  bool compliant{true};
  std::string reason;  ///< why not (empty when compliant), or a short note
  double cpa{0};       ///< m, closest distance between the centres
  double t_cpa{0};     ///< s
  std::string side;    ///< the other ship's side of us at the CPA: port / starboard / ahead / astern
};

/// Judges a finished encounter from the two trajectories (samples in time order, same times).
/// Own ground velocity is taken from finite differences of own_position. Verdicts:
///  - head-on: turned to starboard (Rule 8(b) apparent), never to port, passed port to port, CPA >= min_passing_distance;
///  - crossing-give-way: turned to starboard, did not cross ahead of the other ship, CPA >= min_passing_distance;
///  - crossing-stand-on / overtaken: kept course and speed until Rule 17(b) applied (then, for a
///    crossing, no turn to port: Rule 17(c)), and no collision (CPA > hull radii sum);
///  - overtaking: CPA >= min_passing_distance (kept clear).
/// `excused`: time intervals [from, to] in which a duty to act for another ship suspends this
/// ship's stand-on course-keeping (Rule 17 yields to Rules 13-16 toward others); the course
/// and speed to keep are taken afresh after each. Head-on "port to port" is judged in the frame
/// of the latched heading (the ship ends on the port side of our original course line), so a
/// wide starboard turn that lets it pass astern still counts.
ComplianceVerdict judgeEncounter(const std::vector<EncounterSample>& samples, double own_radius, double other_radius,
                                 const ColregsThresholds& th,
                                 const std::vector<std::pair<double, double>>& excused = {});

/// Judges every ship of one run together: per_ship[i] are own and ship i sampled at the same
/// times, radii[i] ship i's hull radius. Each ship's latched give-way, head-on or overtaking
/// duty (from latching until the encounter is over) excuses the others' stand-on duties.
std::vector<ComplianceVerdict> judgeEncounters(const std::vector<std::vector<EncounterSample>>& per_ship,
                                               double own_radius, const std::vector<double>& radii,
                                               const ColregsThresholds& th);

}  // namespace usvplan
