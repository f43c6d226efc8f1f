// The COLREGs judge (colregs_judge.hpp): latches each recorded encounter as the planner would and
// checks what its type demands.
#include "usvplan/sim/colregs_judge.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace usvplan {
namespace {

constexpr double kRad2Deg = 180.0 / kPi;

/// The other ship's side of us: ahead / astern within `sector` of the bow / stern.
const char* sideName(double relative_bearing, double sector) {
  const double a = std::abs(relative_bearing);
  if (a <= sector) return "ahead";
  if (a >= kPi - sector) return "astern";
  return relative_bearing > 0.0 ? "port" : "starboard";
}

/// Own ground velocity at sample i from finite differences (central inside, one-sided at the ends).
Vec2 ownVelocity(const std::vector<EncounterSample>& s, std::size_t i) {
  const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 < s.size() ? i + 1 : i;
  const double dt = s[b].t - s[a].t;
  return dt > 0.0 ? (s[b].own_position - s[a].own_position) / dt : Vec2{};
}

/// Own ground velocity that brought the vessel to sample i (backward difference; forward at the
/// start): the velocity the planner saw when it decided at i, before its manoeuvre shows.
Vec2 ownVelocityInto(const std::vector<EncounterSample>& s, std::size_t i) {
  const std::size_t a = i == 0 ? 0 : i - 1, b = i == 0 ? std::min<std::size_t>(1, s.size() - 1) : i;
  const double dt = s[b].t - s[a].t;
  return dt > 0.0 ? (s[b].own_position - s[a].own_position) / dt : Vec2{};
}

/// The heading change into sample i from the one before (> 0: to port), 0 at `from`, where a sum
/// begins. Turns are summed step by step, not wrapped: a round turn to starboard past 180 deg is a
/// starboard alteration of more than 180 deg, not a port turn. Wrapped, random encounter 305 of
/// seed 1 (3-DOF), a 262 deg starboard round turn under Rule 17(b), was judged "turned to port
/// by 179.4 deg". (The samples are one control cycle apart, far below half a turn.)
double turnedStep(const std::vector<EncounterSample>& s, std::size_t from, std::size_t i) {
  return i > from ? angleDiff(s[i].own_heading, s[i - 1].own_heading) : 0.0;
}

void addReason(ComplianceVerdict& v, const std::string& why) {
  v.compliant = false;
  v.reason += (v.reason.empty() ? "" : "; ") + why;
}

}  // namespace

namespace {

/// The type the planner would latch for a recorded encounter, where, and until when.
struct LatchWindow {
  EncounterType type{EncounterType::None};
  std::size_t latch{0}, end{0};
};

LatchWindow latchWindow(const std::vector<EncounterSample>& s, const ColregsThresholds& th) {
  LatchWindow w;
  w.end = s.empty() ? 0 : s.size() - 1;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const EncounterAssessment a = classifyEncounter(s[i].own_position, s[i].own_heading, ownVelocity(s, i),
                                                    s[i].other_position, s[i].other_velocity, th);
    if (w.type == EncounterType::None && a.type != EncounterType::None) w.type = a.type, w.latch = i;
    if (w.type != EncounterType::None && i > w.latch && encounterOver(a.geometry, th)) {
      w.end = i;
      break;
    }
  }
  return w;
}

/// The first sample in [from, to] at which Rule 17(b) applies, or to + 1. On the velocity before
/// the sample's own action: a central difference would already see the turn the vessel makes
/// there and could push the onset past it.
std::size_t rule17bOnset(const std::vector<EncounterSample>& s, std::size_t from, std::size_t to, double radii,
                         const ColregsThresholds& th) {
  for (std::size_t i = from; i <= to && i < s.size(); ++i) {
    const Vec2 rel = s[i].other_position - s[i].own_position;
    if (rule17bApplies(closestApproach(rel, s[i].other_velocity - ownVelocityInto(s, i)), rel.norm(), radii, th)) return i;
  }
  return to + 1;
}

bool inAny(const std::vector<std::pair<double, double>>& intervals, double t) {
  return std::any_of(intervals.begin(), intervals.end(), [t](const auto& iv) { return t >= iv.first && t <= iv.second; });
}

}  // namespace

#define USVPLAN_FROM_JUDGE(field, planner, judge) t.field = p.judge;
USVPLAN_DEFINE_THRESHOLDS_FROM(judgeThresholds, JudgeParams, USVPLAN_FROM_JUDGE)
#undef USVPLAN_FROM_JUDGE

ComplianceVerdict judgeEncounter(const std::vector<EncounterSample>& s, double own_radius, double other_radius,
                                 const JudgeParams& params, const std::vector<std::pair<double, double>>& excused) {
  const ColregsThresholds th = judgeThresholds(params);
  ComplianceVerdict v;
  v.type = encounterTypeName(EncounterType::None);
  if (s.size() < 2) {
    v.reason = "too few samples to judge";
    return v;
  }
  // Closest approach over the whole run, and the other ship's side of us there.
  std::size_t i_cpa = 0;
  v.cpa = distance(s[0].own_position, s[0].other_position);
  for (std::size_t i = 1; i < s.size(); ++i) {
    const double d = distance(s[i].own_position, s[i].other_position);
    if (d < v.cpa) v.cpa = d, i_cpa = i;
  }
  v.t_cpa = s[i_cpa].t;
  const Vec2 rel_cpa = s[i_cpa].other_position - s[i_cpa].own_position;
  const double bearing_cpa = rel_cpa.squaredNorm() > 0.0 ? angleDiff(rel_cpa.angle(), s[i_cpa].own_heading) : 0.0;
  v.side = sideName(bearing_cpa, params.judge_ahead_astern_sector);

  // Latch as the planner does: the type at the first risk of collision, until the encounter is over.
  const LatchWindow w = latchWindow(s, th);
  const EncounterType type = w.type;
  const std::size_t i_latch = w.latch, i_end = w.end;
  v.type = encounterTypeName(type);
  if (type == EncounterType::None) {
    v.reason = "no risk of collision";
    return v;  // nothing to comply with
  }
  v.t_latched = s[i_latch].t;
  v.t_released = s[i_end].t;
  const double held_heading = s[i_latch].own_heading, held_u = s[i_latch].own_u;
  const std::size_t i_last = std::max(i_latch, std::min(i_end, std::max(i_cpa, i_latch)));
  double max_port = 0.0, max_starboard = 0.0;  // heading deviations from the latched heading
  double dev = 0.0;  // unwrapped (turnedStep)
  for (std::size_t i = i_latch; i <= i_last; ++i) {
    dev += turnedStep(s, i_latch, i);
    max_port = std::max(max_port, dev);
    max_starboard = std::max(max_starboard, -dev);
  }
  const double radii = own_radius + other_radius;

  auto judgeAs = [&](EncounterType t) {
    ComplianceVerdict r = v;
    r.type = encounterTypeName(t);
    switch (t) {
      case EncounterType::HeadOn:
      case EncounterType::CrossingGiveWay: {
        if (max_starboard < params.judge_min_apparent_turn)
          addReason(r, fmt::format("no apparent starboard turn (largest {:.1f} deg)", max_starboard * kRad2Deg));
        if (max_port > params.judge_min_apparent_turn) addReason(r, fmt::format("turned to port by {:.1f} deg", max_port * kRad2Deg));
        // Port to port: at the CPA it lies on the port side of our course line as latched.
        if (t == EncounterType::HeadOn && rel_cpa.dot(Vec2::polar(1.0, held_heading).perp()) <= 0.0)
          addReason(r, "did not pass port to port");
        if (t == EncounterType::CrossingGiveWay) {
          // Crossing its track line (its lateral side of us changes sign) while ahead of its bow.
          for (std::size_t i = i_latch; i < i_last; ++i) {
            const Vec2 d0 = s[i].other_velocity.normalized(), d1 = s[i + 1].other_velocity.normalized();
            const Vec2 r0 = s[i].own_position - s[i].other_position, r1 = s[i + 1].own_position - s[i + 1].other_position;
            const double l0 = r0.dot(d0.perp()), l1 = r1.dot(d1.perp());
            if ((l0 > 0.0) == (l1 > 0.0)) continue;
            const double f = l0 / (l0 - l1);
            const double along = (1.0 - f) * r0.dot(d0) + f * r1.dot(d1);
            if (along > 0.0) {
              addReason(r, fmt::format("crossed ahead of its bow ({:.0f} m ahead) at t = {:.1f} s", along, s[i].t));
              break;
            }
          }
        }
        if (r.cpa < params.judge_min_passing_distance)
          addReason(r, fmt::format("CPA {:.1f} m < {:.1f} m", r.cpa, params.judge_min_passing_distance));
        break;
      }
      case EncounterType::CrossingStandOn:
      case EncounterType::Overtaken: {
        const std::size_t i_act = rule17bOnset(s, i_latch, i_last, radii, th);
        if (i_act <= i_last) r.t_rule17b = s[i_act].t;
        // Course and speed to keep: as latched, and afresh after each excused interval.
        double worst_course = 0.0, worst_speed = 0.0, ref_u = held_u;
        double turned = 0.0;  // since the reference, unwrapped (turnedStep)
        bool was_excused = false;
        for (std::size_t i = i_latch; i < i_act && i <= i_last; ++i) {
          if (inAny(excused, s[i].t)) {
            was_excused = true;
            continue;
          }
          turned += turnedStep(s, i_latch, i);
          if (was_excused) turned = 0.0, ref_u = s[i].own_u, was_excused = false;
          worst_course = std::max(worst_course, std::abs(turned));
          worst_speed = std::max(worst_speed, std::abs(s[i].own_u - ref_u));
        }
        if (worst_course > params.judge_course_tolerance)
          addReason(r, fmt::format("did not keep course before Rule 17(b) (off by {:.1f} deg)", worst_course * kRad2Deg));
        if (worst_speed > params.judge_speed_tolerance)
          addReason(r, fmt::format("did not keep speed before Rule 17(b) (off by {:.2f} m/s)", worst_speed));
        if (t == EncounterType::CrossingStandOn && i_act <= i_last) {
          double port_after = 0.0, turned_after = 0.0;  // Rule 17(c): no turn to port for a ship on the port side
          for (std::size_t i = i_act; i <= i_last; ++i)
            port_after = std::max(port_after, turned_after += turnedStep(s, i_act, i));
          if (port_after > params.judge_min_apparent_turn)
            addReason(r, fmt::format("turned to port by {:.1f} deg under Rule 17(b)", port_after * kRad2Deg));
        }
        if (r.cpa <= radii) addReason(r, fmt::format("collision (CPA {:.1f} m)", r.cpa));
        break;
      }
      case EncounterType::Overtaking:
        if (r.cpa < params.judge_min_passing_distance)
          addReason(r, fmt::format("did not keep clear: CPA {:.1f} m < {:.1f} m", r.cpa, params.judge_min_passing_distance));
        break;
      case EncounterType::None: break;
    }
    return r;
  };
  v = judgeAs(type);
  if (v.compliant) return v;
  // At a sector boundary the planner, measuring its own velocity, may have latched the
  // neighbouring type: judge under the readings a small margin either side, and accept one
  // that complies (the benefit of the doubt, as Rule 14(c) gives it).
  for (const double margin : {params.judge_boundary_margin, -params.judge_boundary_margin}) {
    ColregsThresholds alt = th;
    alt.headon_sector += margin;
    alt.headon_doubt_sector += margin;
    alt.overtaking_sector -= margin;
    const EncounterType other = classifyEncounter(s[i_latch].own_position, s[i_latch].own_heading,
                                                  ownVelocity(s, i_latch), s[i_latch].other_position,
                                                  s[i_latch].other_velocity, alt)
                                    .sector_type;
    if (other == type || other == EncounterType::None) continue;
    ComplianceVerdict r = judgeAs(other);
    if (!r.compliant) continue;
    r.reason = std::string("judged as ") + encounterTypeName(other) + " (latched at the boundary with " +
               encounterTypeName(type) + ")";
    return r;
  }
  return v;
}

std::vector<ComplianceVerdict> judgeEncounters(const std::vector<std::vector<EncounterSample>>& per_ship,
                                               double own_radius, const std::vector<double>& radii,
                                               const JudgeParams& params) {
  const ColregsThresholds th = judgeThresholds(params);
  // Each ship's duty to act (give way, head-on, overtaking) from latching until it is over, and
  // a stand-on ship's from Rule 17(b)'s onset: acting for one ship overrides keeping course and
  // speed for another (Rule 2(b)).
  std::vector<std::pair<double, double>> duty(per_ship.size(), {1.0, 0.0});  // empty interval
  for (std::size_t i = 0; i < per_ship.size(); ++i) {
    const std::vector<EncounterSample>& s = per_ship[i];
    const LatchWindow w = latchWindow(s, th);
    if (w.type == EncounterType::HeadOn || w.type == EncounterType::CrossingGiveWay ||
        w.type == EncounterType::Overtaking)
      duty[i] = {s[w.latch].t, s[w.end].t};
    if (w.type == EncounterType::CrossingStandOn || w.type == EncounterType::Overtaken) {
      const std::size_t act = rule17bOnset(s, w.latch, w.end, own_radius + (i < radii.size() ? radii[i] : 0.0), th);
      if (act <= w.end) duty[i] = {s[act].t, s[w.end].t};
    }
  }
  std::vector<ComplianceVerdict> out;
  for (std::size_t i = 0; i < per_ship.size(); ++i) {
    std::vector<std::pair<double, double>> excused;
    for (std::size_t j = 0; j < per_ship.size(); ++j)
      if (j != i && duty[j].first <= duty[j].second) excused.push_back(duty[j]);
    out.push_back(judgeEncounter(per_ship[i], own_radius, i < radii.size() ? radii[i] : 0.0, params, excused));
  }
  return out;
}

}  // namespace usvplan
