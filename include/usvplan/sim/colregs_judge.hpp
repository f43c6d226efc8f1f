#pragma once
// The COLREGs judge of finished encounters (docs/simulation.md, "COLREGs compliance"): from both
// ships' recorded tracks it latches the encounter type as the planner would (the rules of
// local/colregs.hpp) and checks what the type demands (Rules 8, 13-17). It sits with the
// simulator's metrics and reads its own thresholds (sim/judge_params.hpp), never the planner's.
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "usvplan/core/vec2.hpp"
#include "usvplan/local/colregs.hpp"
#include "usvplan/sim/judge_params.hpp"

namespace usvplan {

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
  /// s, when the judge latched the type (first risk of collision) and when the encounter ended;
  /// NaN for "none". Rule 17(b)'s onset for a stand-on type (NaN: it never applied, or another type).
  double t_latched{std::numeric_limits<double>::quiet_NaN()};
  double t_released{std::numeric_limits<double>::quiet_NaN()};
  double t_rule17b{std::numeric_limits<double>::quiet_NaN()};
};

/// The judge's classification thresholds, from its own parameters.
ColregsThresholds judgeThresholds(const JudgeParams& params);

/// Judges a finished encounter from the two trajectories (samples in time order, same times).
/// Own ground velocity is taken from finite differences of own_position. Verdicts:
///  - head-on: turned to starboard (by judge_min_apparent_turn, Rule 8(b)), never to port, passed port to port, CPA >= judge_min_passing_distance;
///  - crossing-give-way: turned to starboard, did not cross ahead of the other ship, CPA >= judge_min_passing_distance;
///  - crossing-stand-on / overtaken: kept course and speed until Rule 17(b) applied (then, for a
///    crossing, no turn to port: Rule 17(c)), and no collision (CPA > hull radii sum);
///  - overtaking: CPA >= judge_min_passing_distance (kept clear).
/// `excused`: time intervals [from, to] in which a duty to act for another ship suspends this
/// ship's stand-on course-keeping (Rule 17 yields to Rules 13-16 toward others); the course
/// and speed to keep are taken afresh after each. Head-on "port to port" is judged in the frame
/// of the latched heading (the ship ends on the port side of our original course line), so a
/// wide starboard turn that lets it pass astern still counts.
ComplianceVerdict judgeEncounter(const std::vector<EncounterSample>& samples, double own_radius, double other_radius,
                                 const JudgeParams& params,
                                 const std::vector<std::pair<double, double>>& excused = {});

/// Judges every ship of one run together: per_ship[i] are own and ship i sampled at the same
/// times, radii[i] ship i's hull radius. Each ship's latched give-way, head-on or overtaking
/// duty (from latching until the encounter is over) excuses the others' stand-on duties.
std::vector<ComplianceVerdict> judgeEncounters(const std::vector<std::vector<EncounterSample>>& per_ship,
                                               double own_radius, const std::vector<double>& radii,
                                               const JudgeParams& params);

}  // namespace usvplan
