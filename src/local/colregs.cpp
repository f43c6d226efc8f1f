#include "usvplan/local/colregs.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace usvplan {
namespace {

bool standOnType(EncounterType t) { return t == EncounterType::CrossingStandOn || t == EncounterType::Overtaken; }

}  // namespace

const char* encounterTypeName(EncounterType type) {
  switch (type) {
    case EncounterType::None: return "none";
    case EncounterType::HeadOn: return "head-on";
    case EncounterType::CrossingGiveWay: return "crossing-give-way";
    case EncounterType::CrossingStandOn: return "crossing-stand-on";
    case EncounterType::Overtaking: return "overtaking";
    case EncounterType::Overtaken: return "overtaken";
  }
  return "none";
}

// Every threshold has its row in the sources table (a new field without one would stay 0).
#define USVPLAN_COUNT_SOURCE(field, planner, judge) +1
static_assert(sizeof(ColregsThresholds) == (0 USVPLAN_COLREGS_THRESHOLD_SOURCES(USVPLAN_COUNT_SOURCE)) * sizeof(double));
#undef USVPLAN_COUNT_SOURCE

#define USVPLAN_FROM_PLANNER(field, planner, judge) t.field = p.planner;
USVPLAN_DEFINE_THRESHOLDS_FROM(colregsThresholds, ColregsParams, USVPLAN_FROM_PLANNER)
#undef USVPLAN_FROM_PLANNER

ClosestApproach closestApproach(Vec2 rel_position, Vec2 rel_velocity) {
  const double w2 = rel_velocity.squaredNorm();
  if (w2 < 1e-12) return {rel_position.norm(), 0.0};  // no relative motion: the range never changes
  const double tcpa = -rel_position.dot(rel_velocity) / w2;
  return {(rel_position + rel_velocity * tcpa).norm(), tcpa};
}

double tcpaSigma(Vec2 rel_position, Vec2 rel_velocity, double position_sigma, double velocity_sigma) {
  const double w = std::max(rel_velocity.norm(), 0.1);
  const ClosestApproach cpa = closestApproach(rel_position, rel_velocity);
  // d tcpa / d r = -w / |w|^2;  d tcpa / d w = -(r + 2 tcpa w) / |w|^2, whose norm is
  // sqrt(tcpa^2 |w|^2 + dcpa^2) / |w|^2 (r = -tcpa w + the CPA offset, perpendicular to w).
  const double from_position = position_sigma / w;
  const double from_velocity = velocity_sigma * std::hypot(cpa.tcpa * w, cpa.dcpa) / (w * w);
  return std::hypot(from_position, from_velocity);
}

double dcpaSigma(Vec2 rel_position, Vec2 rel_velocity, double position_sigma, double velocity_sigma) {
  const double tcpa = std::max(0.0, closestApproach(rel_position, rel_velocity).tcpa);
  return std::hypot(position_sigma, velocity_sigma * tcpa);
}

EncounterAssessment classifyEncounter(Vec2 own_position, double own_heading, Vec2 own_velocity, Vec2 other_position,
                                      Vec2 other_velocity, const ColregsThresholds& th) {
  EncounterAssessment a;
  EncounterGeometry& g = a.geometry;
  const Vec2 rel = other_position - own_position;
  const double speed = other_velocity.norm();
  const double course = speed > 0.0 ? other_velocity.angle() : own_heading;
  g.range = rel.norm();
  g.relative_bearing = g.range > 0.0 ? angleDiff(rel.angle(), own_heading) : 0.0;
  g.aspect = g.range > 0.0 ? angleDiff((-rel).angle(), course) : 0.0;
  g.course_difference = angleDiff(course, own_heading);
  g.cpa = closestApproach(rel, other_velocity - own_velocity);
  g.risk = g.range <= th.range && g.cpa.dcpa < th.dcpa_safe && g.cpa.tcpa > 0.0 && g.cpa.tcpa < th.tcpa_max;

  if (speed < th.min_ship_speed) {
    a.sector_type = EncounterType::None;  // not under way: a static obstacle for the dist critics
  } else if (std::abs(g.aspect) > th.sideSector()) {
    a.sector_type = EncounterType::Overtaking;  // we are more than 22.5 deg abaft its beam (Rule 13(b))
  } else if (std::abs(g.relative_bearing) > th.sideSector()) {
    a.sector_type = EncounterType::Overtaken;
  } else if (std::abs(g.relative_bearing) <= std::max(th.headon_sector, th.headon_doubt_sector) &&
             std::abs(wrapAngle(g.course_difference - kPi)) <= th.headon_sector) {
    // (Nearly) ahead on a (nearly) reciprocal course: Rule 14(b), and 14(c) when in doubt.
    a.sector_type = EncounterType::HeadOn;
  } else {
    // Rule 15: a ship on our starboard side (dead ahead included: in doubt, give way).
    a.sector_type = g.relative_bearing <= 0.0 ? EncounterType::CrossingGiveWay : EncounterType::CrossingStandOn;
  }
  a.type = g.risk ? a.sector_type : EncounterType::None;
  return a;
}

bool rule17bApplies(const ClosestApproach& cpa, double range, double radii_sum, const ColregsThresholds& th) {
  return cpa.tcpa > 0.0 && cpa.dcpa < radii_sum + th.standon_act_margin &&
         (cpa.tcpa < th.standon_act_tcpa || range - radii_sum < th.standon_act_range);
}

bool encounterOver(const EncounterGeometry& g, const ColregsThresholds& th) {
  return g.cpa.tcpa <= 0.0 || g.range > th.range;
}

const LatchedEncounter& EncounterLatch::update(const std::string& ship, double t, Vec2 own_position,
                                                 double own_heading, double own_speed, Vec2 own_velocity,
                                                 Vec2 other_position, Vec2 other_velocity, double radii_sum,
                                                 const LatchMargins& margins) {
  LatchedEncounter& e = latched_[ship];
  ColregsThresholds in_doubt = th_;  // Rule 7(a): a risk within the track's doubt is deemed to exist
  in_doubt.dcpa_safe += std::max(0.0, margins.latch_dcpa);
  const EncounterAssessment a = classifyEncounter(own_position, own_heading, own_velocity, other_position,
                                                  other_velocity, e.type == EncounterType::None ? in_doubt : th_);
  const double release_after = margins.release_after;
  bool over = encounterOver(a.geometry, th_) &&
              (a.geometry.cpa.tcpa < -release_after || release_after <= 0.0 || a.geometry.range > th_.range);
  const bool give_way = e.type == EncounterType::HeadOn || e.type == EncounterType::CrossingGiveWay;
  if (over && give_way && margins.resume_velocity && a.geometry.range <= th_.range) {
    const Vec2 v = *margins.resume_velocity;
    const double course = v.squaredNorm() > 0.0 ? v.angle() : own_heading;
    over = !classifyEncounter(own_position, course, v, other_position, other_velocity, th_).geometry.risk;
  }
  if (e.type != EncounterType::None && over) e = LatchedEncounter{};  // released
  auto latch = [&](EncounterType type, double heading) {
    e.type = type;
    e.t_latched = t;
    e.held_heading = heading;
    e.held_speed = own_speed;
    e.acting = false;
  };
  if (e.type == EncounterType::None && a.type != EncounterType::None) latch(a.type, own_heading);
  if (e.type == EncounterType::None && margins.stopping_course) {
    const auto& [heading, velocity] = *margins.stopping_course;
    const EncounterType at_stop =
        classifyEncounter(own_position, heading, velocity, other_position, other_velocity, in_doubt).type;
    if (at_stop != EncounterType::None) latch(at_stop, heading);  // and stop the swing there
  }
  if (standOnType(e.type) && !e.acting) {
    ColregsThresholds sure = th_;  // Rule 17(b) crossed beyond the track's doubt
    sure.standon_act_tcpa -= margins.act_tcpa;
    sure.standon_act_range -= margins.act_range;
    ColregsThresholds near = sure;  // "so close": the DCPA margin without the doubt
    near.standon_act_tcpa = 0.0;
    sure.standon_act_margin -= margins.act_dcpa;
    if (rule17bApplies(a.geometry.cpa, a.geometry.range, radii_sum, sure) ||
        rule17bApplies(a.geometry.cpa, a.geometry.range, radii_sum, near))
      e.acting = true;
  }
  e.last = a.geometry;
  return e;
}

const LatchedEncounter* EncounterLatch::find(const std::string& ship) const {
  auto it = latched_.find(ship);
  return it == latched_.end() ? nullptr : &it->second;
}

LatchedEncounter* EncounterLatch::find(const std::string& ship) {
  auto it = latched_.find(ship);
  return it == latched_.end() ? nullptr : &it->second;
}

}  // namespace usvplan
