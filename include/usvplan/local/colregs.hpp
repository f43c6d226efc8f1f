#pragma once
// COLREGs rules for the local planner (paper 3.2.1, eq. 17; DESIGN.md "Eq. 17";
// docs/local-planners.md): encounter classification from relative bearing, course difference
// and CPA/TCPA (Rules 7, 13, 14, 15, 17), and per-ship latching so a type does not flicker. The
// judge of finished encounters, which classifies by the same rules with its own thresholds,
// is the simulator's (sim/colregs_judge.hpp).
//
// Frame: x east, y north, angles counter-clockwise from east. A positive relative bearing is on
// the port side, a negative one on the starboard side, and a starboard turn is a negative yaw rate.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "usvplan/local/colregs_params.hpp"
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

/// The thresholds of the classification and of Rule 17(b), as the planner's COLREGs critic
/// (colregsThresholds) and the judge (judgeThresholds in sim/colregs_judge.hpp) each set them
/// from their own parameters. No defaults here: the parameter tables hold them.
struct ColregsThresholds {
  double range;                ///< m, ships farther away are not classified
  double tcpa_max;             ///< s, Rule 7: risk only when 0 < TCPA < tcpa_max
  double dcpa_safe;            ///< m, Rule 7: risk when DCPA < dcpa_safe
  double headon_sector;        ///< rad, Rule 14: half-width about dead ahead and about the reciprocal course
  double overtaking_sector;    ///< rad, Rule 13: half-width of the astern sector (67.5 deg: 22.5 deg abaft the beam)
  /// rad, Rule 14(c) "in any doubt ... assume that it does exist": a ship on a course within
  /// headon_sector of our reciprocal is head-on out to this bearing. On near-reciprocal courses
  /// each ship sees the other on the same side, so the crossing rule would make both give way
  /// (or both stand on): ill-posed, which is why Rule 14 covers them.
  double headon_doubt_sector;
  /// s, Rule 17(b): the stand-on ship acts once TCPA drops below this while DCPA is below the
  /// hull radii sum plus standon_act_margin (the give-way ship alone can no longer avoid collision).
  double standon_act_tcpa;
  double standon_act_margin;   ///< m, Rule 17(b): see standon_act_tcpa
  /// m, hull to hull, Rule 17(b) "so close": on a collision course (DCPA as above) a ship this
  /// near calls for action whatever the TCPA; a slowly converging ship at 25 m may have a TCPA
  /// of 20 s (Imazu problem 13).
  double standon_act_range;
  double min_ship_speed;       ///< m/s: slower ships are static obstacles, not classified (Rule 3: not under way)

  /// The two sides' sector from dead ahead to 22.5 deg abaft the beam (112.5 deg, Rule 21(b)'s
  /// sidelight arc): the complement of the astern sector, so every bearing falls in exactly one.
  double sideSector() const { return kPi - overtaking_sector; }
};

/// Where each threshold comes from: X(field, the planner's parameter, the judge's parameter).
/// The planner and the judge read the same rules with their own values; this one table maps both.
#define USVPLAN_COLREGS_THRESHOLD_SOURCES(X)                                 \
  X(range, colregs_range, judge_range)                                       \
  X(tcpa_max, colregs_tcpa_max, judge_tcpa_max)                              \
  X(dcpa_safe, colregs_dcpa_safe, judge_dcpa_safe)                           \
  X(headon_sector, headon_sector, judge_headon_sector)                       \
  X(overtaking_sector, overtaking_sector, judge_overtaking_sector)           \
  X(headon_doubt_sector, colregs_headon_doubt_sector, judge_headon_doubt_sector) \
  X(standon_act_tcpa, colregs_standon_act_tcpa, judge_standon_act_tcpa)      \
  X(standon_act_margin, colregs_standon_act_margin, judge_standon_act_margin) \
  X(standon_act_range, colregs_standon_act_range, judge_standon_act_range)   \
  X(min_ship_speed, colregs_min_ship_speed, judge_min_ship_speed)

/// Defines `ColregsThresholds function(const Params& p)` that reads one column of the table:
/// the column macro is X(field, planner, judge) -> `t.field = p.<its column>;`.
#define USVPLAN_DEFINE_THRESHOLDS_FROM(function, Params, column) \
  ColregsThresholds function(const Params& p) {                   \
    ColregsThresholds t{};                                        \
    USVPLAN_COLREGS_THRESHOLD_SOURCES(column)                     \
    return t;                                                     \
  }

/// The planner's thresholds, from its COLREGs parameters.
ColregsThresholds colregsThresholds(const ColregsParams& params);

struct ClosestApproach {
  double dcpa{0};  ///< m, distance between the centres at the closest point of approach
  double tcpa{0};  ///< s, when (negative: already past; 0 when the relative velocity is zero)
};
/// CPA of two points moving at constant velocity; rel_position = other - own, rel_velocity likewise.
ClosestApproach closestApproach(Vec2 rel_position, Vec2 rel_velocity);

/// 1-sigma uncertainty of the TCPA of a tracked ship (first-order propagation): its position
/// error over the closing speed, and its velocity error over the time to the CPA, which for a
/// radar-only track (velocity sigma of metres per second) is the larger part. rel_position and
/// rel_velocity as for closestApproach; sigmas per axis; the closing speed floored at 0.1 m/s.
double tcpaSigma(Vec2 rel_position, Vec2 rel_velocity, double position_sigma, double velocity_sigma);
/// 1-sigma uncertainty of its DCPA: the position error, and the velocity error over the time to
/// the CPA (0 once it is past).
double dcpaSigma(Vec2 rel_position, Vec2 rel_velocity, double position_sigma, double velocity_sigma);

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

/// Rule 17(b): the give-way ship alone can no longer avoid collision: on a collision course
/// (DCPA < radii_sum + standon_act_margin, closing) with TCPA < standon_act_tcpa or, nearer than
/// standon_act_range hull to hull, at any TCPA. `range` is centre to centre.
bool rule17bApplies(const ClosestApproach& cpa, double range, double radii_sum, const ColregsThresholds& th);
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
  /// head-on, crossing give-way: the largest alteration to starboard of held_heading made so far
  /// (rad). Until it reaches colregs_min_alteration the action is not yet "readily apparent"
  /// (Rule 8(b)), and a present course that happens to pass clear does not end it.
  double altered{0};
  EncounterGeometry last;  ///< the latest geometry
};

/// What a track's uncertainty asks of the latch (all 0 on the truth). A tracked ship's TCPA and
/// range are noisy: near the CPA the noise would end a duty early and let the vessel turn back
/// before it has passed; near Rule 17(b)'s thresholds it would have a stand-on vessel act
/// before they are really crossed.
struct LatchMargins {
  double release_after{0};  ///< s: the encounter is over only once TCPA < -release_after
  double act_tcpa{0};       ///< s: Rule 17(b)'s TCPA threshold is lowered by this
  double act_range{0};      ///< m: and its range threshold
  /// m: and its DCPA margin (standon_act_margin), except once "so close" (standon_act_range):
  /// a track whose DCPA is within its doubt of the margin is not yet surely on a collision
  /// course, and holding on keeps the course the other ship expects; near, in doubt, act.
  double act_dcpa{0};
  /// m: Rule 7(a), "if there is any doubt such risk shall be deemed to exist": a ship not yet
  /// latched is latched once its DCPA is below dcpa_safe plus this (the track's DCPA doubt).
  double latch_dcpa{0};
  /// Rule 8(d), "until the other vessel is finally past and clear": the ground velocity the
  /// vessel would take to resume its route. When given, a head-on or give-way duty is not over while that
  /// velocity would make the ship a risk of collision again (the resumed course would close on
  /// it: BELT FERRY in the coast demo).
  std::optional<Vec2> resume_velocity;
  /// The heading the vessel's present yaw would stop at, and the ground velocity there: a ship
  /// not yet latched is latched (with its type there) once that course would make it a risk,
  /// as the hull cannot stop its swing within the course tolerance once the risk begins.
  std::optional<std::pair<double, Vec2>> stopping_course;
};

/// Latches each ship's type at its first classification with a risk of collision and releases
/// it only when the encounter is over, so a wobbling geometry does not flip the rule applied.
class EncounterLatch {
 public:
  explicit EncounterLatch(ColregsThresholds th) : th_(th) {}

  /// Updates one ship and returns its latched state (type None when not latched).
  const LatchedEncounter& update(const std::string& ship, double t, Vec2 own_position, double own_heading,
                                 double own_speed, Vec2 own_velocity, Vec2 other_position, Vec2 other_velocity,
                                 double radii_sum, const LatchMargins& margins = {});
  const LatchedEncounter* find(const std::string& ship) const;
  /// Mutable access for the planner (suspending and resuming course-keeping); null if unknown.
  LatchedEncounter* find(const std::string& ship);
  const std::map<std::string, LatchedEncounter>& all() const { return latched_; }
  const ColregsThresholds& thresholds() const { return th_; }

 private:
  ColregsThresholds th_;
  std::map<std::string, LatchedEncounter> latched_;
};

}  // namespace usvplan
