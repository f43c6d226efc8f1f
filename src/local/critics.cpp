#include "usvplan/local/critics.hpp"

#include <algorithm>
#include <cmath>

#include "usvplan/cost/sailing_time.hpp"
#include "usvplan/local/dwa_params.hpp"

namespace usvplan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// m/s: below this the heading critic judges the bow, not the course over ground (a stopped
/// vessel's course over ground is just the current).
constexpr double kMinCourseSpeed = 0.5;
/// s: a stand-on ship that has drifted off its held heading steers back over about this time.
constexpr double kCourseHoldTime = 3.0;

void addNote(std::string& note, const std::string& what) { note += (note.empty() ? "" : "; ") + what; }

}  // namespace

// ---------------------------------------------------------------- heading, velocity, dist

HeadingCritic::HeadingCritic(const CriticSettings& s)
    : WeightedCritic(s.weight.value_or(DwaParams::from(s.params).heading_weight)) {}
VelocityCritic::VelocityCritic(const CriticSettings& s)
    : WeightedCritic(s.weight.value_or(DwaParams::from(s.params).velocity_weight)) {}
DistCritic::DistCritic(const CriticSettings& s)
    : WeightedCritic(s.weight.value_or(DwaParams::from(s.params).dist_weight)), cap_(DwaParams::from(s.params).dwa_dist_cap) {}
DStarCritic::DStarCritic(const CriticSettings& s)
    : WeightedCritic(s.weight.value_or(DwaParams::from(s.params).dist_weight)), cap_(DwaParams::from(s.params).dwa_dist_cap) {}

void HeadingCritic::prepare(const LocalContext& ctx, const std::vector<Candidate>& candidates, DwaHints& hints) {
  use_course_ = hints.has_course;
  course_ = hints.course;
  double reach = 0.0;
  for (const Candidate& c : candidates) reach = std::max(reach, distance(c.end().position, ctx.own.position));
  const Vec2 los = ctx.lookahead - ctx.own.position;
  const double l = los.norm();
  target_ = l > 1e-9 ? ctx.own.position + los * ((l + reach) / l) : ctx.lookahead;
  goal_ = ctx.goal;
  goal_tolerance_ = ctx.goal_tolerance >= 0.0 ? ctx.goal_tolerance : (ctx.scenario != nullptr ? ctx.scenario->goal.tolerance : 0.0);
  arrival_scale_ = reach + goal_tolerance_;
  arriving_ = !use_course_ && arrival_scale_ > 0.0 && distance(ctx.own.position, goal_) <= arrival_scale_;
}

double HeadingCritic::score(const Candidate& c) const {
  if (arriving_) {
    double closest = distance(c.states.front().position, goal_);
    for (std::size_t k = 1; k < c.states.size(); ++k)
      closest = std::min(closest, pointSegmentDistance(goal_, c.states[k - 1].position, c.states[k].position));
    if (closest <= goal_tolerance_) return kPi;
    return kPi * std::max(0.0, 1.0 - closest / arrival_scale_);
  }
  const VesselState& e = c.end();
  const bool moving = e.u >= kMinCourseSpeed && c.end_ground_velocity.norm() >= kMinCourseSpeed;
  const double course = moving ? c.end_ground_velocity.angle() : e.heading;
  double wanted = course_;
  if (!use_course_) {
    const Vec2 to = target_ - e.position;
    if (to.squaredNorm() < 1e-12) return kPi;
    wanted = to.angle();
  }
  return std::max(0.0, kPi - std::abs(endCourseErrorAlongTheTurn(c, course, wanted)));
}

// Reading of eq. 16's H (docs/paper-notes.md, "The heading term counts the turn"): the end
// course's error is measured along the turn the rollout makes, from the present heading, not
// wrapped. A rollout long enough to turn a full circle (a 40 s horizon at 0.3 rad/s turns 12
// rad) then scores its loop as the error it is, instead of π for ending where it began:
// wrapped, loops tied with holding course and the vessel wove and circled behind a slower ship
// on the coast demo. Within half a turn of the present heading both readings agree. A wanted
// course abaft the beam counts either way round (imazu-10: turning round to starboard, away from
// a ship alongside to port, scored 2 pi off with the short way only, and the vessel sailed on).
double endCourseErrorAlongTheTurn(const Candidate& c, double course, double wanted) {
  const VesselState& start = c.states.front();
  double turned = 0.0;  // unwrapped heading change over the rollout (each step is far below pi)
  for (std::size_t k = 1; k < c.states.size(); ++k) turned += angleDiff(c.states[k].heading, c.states[k - 1].heading);
  const double crab = angleDiff(course, c.end().heading);  // course over ground vs heading at the end
  const double needed = angleDiff(wanted, start.heading);  // the shorter turn to the wanted course
  const double error = turned + crab - needed;
  // A wanted course abaft the beam may be reached turning either way (a ship blocked on one side
  // turns round the other); one ahead of the beam only the short way, so a loop stays an error.
  if (std::abs(needed) <= kPi / 2) return error;
  const double other_way = turned + crab - (needed - std::copysign(kTwoPi, needed));
  return std::abs(other_way) < std::abs(error) ? other_way : error;
}

double VelocityCritic::score(const Candidate& c) const { return std::max(0.0, c.cmd.u); }

double DistCritic::score(const Candidate& c) const { return std::clamp(c.clearance(), 0.0, cap_); }

// ---------------------------------------------------------------- D* (eqs. 18-19)

void DStarCritic::prepare(const LocalContext& ctx, const std::vector<Candidate>& candidates, DwaHints&) {
  const std::size_t n = ctx.ships.size();
  psi_.assign(n, 0.0);
  // Obstacles "in play" (eq. 19's n): ships that some surviving sample passes within the cap.
  // Islands have V = 0: they add nothing to the sum and always have psi = 1.
  std::vector<char> in_play(n, 0);
  double sum_v = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    for (const Candidate& c : candidates)
      if (!c.vetoed && i < c.ship_clearance.size() && c.ship_clearance[i] < cap_) in_play[i] = 1;
    if (in_play[i]) sum_v += ctx.ships[i].velocity.norm();
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!in_play[i]) continue;
    const double v = ctx.ships[i].velocity.norm();
    psi_[i] = sum_v > 0.0 ? sum_v / (v + sum_v) : 1.0;  // eq. 19 (all static: psi = 1)
  }
}

double DStarCritic::score(const Candidate& c) const {
  // Eq. 18: psi_i times the (capped) dist of obstacle i; the nearest in that measure counts.
  double e = std::min(cap_, c.island_clearance);  // islands: psi = 1
  for (std::size_t i = 0; i < psi_.size() && i < c.ship_clearance.size(); ++i)
    if (psi_[i] > 0.0) e = std::min(e, psi_[i] * std::min(cap_, c.ship_clearance[i]));
  return std::max(0.0, e);
}

// ---------------------------------------------------------------- admissibility

void AdmissibilityCritic::prepare(const LocalContext& ctx, const std::vector<Candidate>&, DwaHints&) {
  ctx_ = &ctx;
  max_accel_ = std::max(ctx.scenario->vessel.max_accel, 1e-9);
  max_yaw_rate_ = std::max(ctx.scenario->vessel.max_yaw_rate, 1e-9);
}

double AdmissibilityCritic::score(const Candidate& c) const {
  if (c.island_clearance <= 0.0) return kVeto;
  for (double s : c.ship_clearance)
    if (s <= 0.0) return kVeto;
  // Beyond the horizon: the vessel must be able to stop or to turn away before what is ahead.
  const double u = std::max(0.0, c.end().u);
  const double escape = std::min(u * u / (2.0 * max_accel_), u / max_yaw_rate_);
  if (c.end_island_clearance < escape) return kVeto;
  const double horizon = c.horizon();
  for (std::size_t i = 0; i < ctx_->ships.size() && i < c.end_ship_clearance.size(); ++i) {
    if (c.end_ship_clearance[i] >= escape) continue;
    const ObservedShip& ship = ctx_->ships[i];
    const Vec2 rel = ship.position + ship.velocity * horizon - c.end().position;
    if (rel.dot(ship.velocity - c.end_ground_velocity) < 0.0) return kVeto;  // still closing
  }
  return 0.0;
}

// ---------------------------------------------------------------- COLREGs (eq. 17)

ColregsCritic::ColregsCritic(const ColregsParams& params) : params_(params), latch_(colregsThresholds(params)) {}

namespace {

/// The avoidance course asks for this much more than dcpa_safe, so that the curved path the
/// samples take toward it still passes clear.
constexpr double kAvoidanceMargin = 1.2;
constexpr double kAlterationStep = 2.0 * kPi / 180.0;  ///< rad, avoidance-course search step
constexpr int kAlterationSteps = 75;                   ///< up to 150 deg

/// Where and on which side a sample passes a ship: over the rollout, then from its end state
/// in straight motion up to tcpa_max.
struct Pass {
  double distance{std::numeric_limits<double>::infinity()};  ///< m, centre to centre
  double bearing{0};  ///< rad, the ship from our bow at the pass (> 0: on our port side)
};

/// A ship (one with no duty, for the no-new-risk rule) under way, within `range`, that a turn
/// could make a new risk of. `g`: the geometry the latch has just measured for it.
/// With colregs_new_risk_sweep off: one clear on the present course by a margin, so that a course
/// a hair off the present one is not taken for a new risk.
/// With it on (`strict`): one that is no risk of collision on the present course: its CPA is
/// past, or at least dcpa_safe. Not a ship whose CPA is close but beyond tcpa_max: holding on makes
/// that risk, time does, not a turn (Imazu 19: its stand-on ship, 15 m at 61 s, drove the vessel
/// off its course).
bool latentOnThePresentCourse(const EncounterGeometry& g, const ObservedShip& ship, const ColregsThresholds& th,
                              double range, bool strict) {
  if (range <= 0.0 || g.range > range || ship.velocity.norm() < th.min_ship_speed) return false;
  if (g.cpa.tcpa <= 0.0) return true;
  if (strict) return g.cpa.dcpa >= th.dcpa_safe;
  constexpr double kClearMargin = 1.25;  // the present CPA clears dcpa_safe by a quarter
  return g.cpa.tcpa >= th.tcpa_max || g.cpa.dcpa >= kClearMargin * th.dcpa_safe;
}

/// The DCPA below which a sample makes a new risk of a latent ship: dcpa_safe plus `doubt` (the
/// track's sigma_DCPA for the sweep test, 0 on the truth: random encounter 180 of seed 1 passed a
/// latent ship at 39.8 m by its track and was latched 0.7 s before the CPA), but never above the
/// present course's DCPA less a tolerance, so that holding on, and any course at least as clear,
/// is always allowed however near the present course passes: a ship passed at 42 m is guarded
/// against a turn toward it (Imazu 11), and no ship the vessel already clears pushes it round.
double newRiskDcpa(const EncounterGeometry& g, double doubt, const ColregsThresholds& th) {
  constexpr double kPresentTolerance = 0.1;  // x dcpa_safe: the track's wobble on the present course
  const double present = g.cpa.tcpa > 0.0 ? g.cpa.dcpa : kInf;
  return std::min(th.dcpa_safe + doubt, present - kPresentTolerance * th.dcpa_safe);
}

Pass predictedPass(const Candidate& c, const ObservedShip& ship, double exact_min, double tcpa_max) {
  Pass p;
  double best2 = std::numeric_limits<double>::infinity();
  std::size_t best_k = 0;
  Vec2 best_rel;
  for (std::size_t k = 0; k < c.states.size(); ++k) {
    const Vec2 rel = ship.position + ship.velocity * (c.rollout_dt * static_cast<double>(k)) - c.states[k].position;
    if (rel.squaredNorm() < best2) best2 = rel.squaredNorm(), best_k = k, best_rel = rel;
  }
  p = {std::min(std::sqrt(best2), exact_min), angleDiff(best_rel.angle(), c.states[best_k].heading)};
  const Vec2 rel = ship.position + ship.velocity * c.horizon() - c.end().position;
  const Vec2 w = ship.velocity - c.end_ground_velocity;
  const ClosestApproach cpa = closestApproach(rel, w);
  if (cpa.tcpa > 0.0 && cpa.tcpa < tcpa_max && cpa.dcpa < p.distance)
    p = {cpa.dcpa, angleDiff((rel + w * cpa.tcpa).angle(), c.end().heading)};
  return p;
}

/// Somewhere on the rollout the course the vessel has at that state is a risk of collision with
/// the ship by Rule 7 (DCPA < dcpa_risk, 0 < TCPA < tcpa_max), on the instantaneous velocity as
/// the judge measures it. A turn back to the route sweeps the velocity through headings that
/// point at a crossing ship even when the curved path itself passes clear; the judge latches the
/// encounter there, mid-turn, and the 3-DOF hull cannot stop its yaw within the 5 deg course
/// tolerance (54 of the 103 course-keeping failures of the 1000 random encounters). Out to
/// `range` (colregs_new_risk_sweep), a little beyond colregs_range: a ship just beyond it when
/// the turn begins is inside it when the judge looks (Imazu 12, 3-DOF: the crossing latched at
/// 199.9 m, 36 deg into a turn begun at 220 m). Not much farther: out to 300 m or more it held
/// the fleet of scene 3 off its routes (makespan 151 -> 212-368 s over seeds 1-3).
/// Rules 14 and 15 exempt one sweep: a turn to starboard (yaw rate below -`starboard_tol`) whose
/// first risky state, where the judge would latch the encounter and keep its type, is head-on or
/// a crossing we give way in, and that turns on by `min_alteration` past it. Latched there, the
/// duty is the starboard alteration the vessel is already making, so the hull's swing breaks
/// nothing, and the pass test still asks for a clear pass. Forbidding it turned the paper's
/// scene-2 head-on with TS2 (Fig. 13(d): "the correct obstacle avoidance action") into a
/// starboard-to-starboard pass ahead of its bow.
bool sweepsThroughRisk(const Candidate& c, const ObservedShip& ship, const ColregsThresholds& th, double dcpa_risk,
                       double range, double starboard_tol, double min_alteration) {
  const bool starboard_turn = c.cmd.r < -starboard_tol;
  for (std::size_t k = 1; k < c.states.size(); ++k) {
    const double tau = c.rollout_dt * static_cast<double>(k);
    const Vec2 ship_position = ship.position + ship.velocity * tau;
    const Vec2 rel = ship_position - c.states[k].position;
    if (rel.norm() > range) continue;
    const Vec2 own_v = (c.states[k].position - c.states[k - 1].position) / c.rollout_dt;
    const ClosestApproach cpa = closestApproach(rel, ship.velocity - own_v);
    if (!(cpa.tcpa > 0.0 && cpa.tcpa < th.tcpa_max && cpa.dcpa < dcpa_risk)) continue;
    if (!starboard_turn) return true;
    // The judge latches the encounter once, at this first risky state, and keeps its type.
    const EncounterType latched =
        classifyEncounter(c.states[k].position, c.states[k].heading, own_v, ship_position, ship.velocity, th)
            .sector_type;
    if (latched != EncounterType::HeadOn && latched != EncounterType::CrossingGiveWay) return true;
    // ... and the turn goes on past it by a readily apparent alteration (Rule 8(b)), which the
    // judge measures from the latched heading: a turn that ends where it makes the risk is no action.
    return angleDiff(c.states[k].heading, c.end().heading) < min_alteration;
  }
  return false;
}

/// Own straight line (from `own` at ground velocity v) crosses the ship's track ahead of its
/// bow within `horizon` seconds.
bool straightCrossesAhead(Vec2 own, Vec2 v, const ObservedShip& ship, Vec2 ship_position, double horizon) {
  const Vec2 d = ship.velocity.normalized(), n = d.perp();
  if (d.squaredNorm() == 0.0) return false;
  const Vec2 r0 = own - ship_position, w = v - ship.velocity;
  const double wl = w.dot(n);
  if (std::abs(wl) < 1e-9) return false;
  const double t = -r0.dot(n) / wl;
  return t > 0.0 && t < horizon && (r0 + w * t).dot(d) > 0.0;
}

/// The rollout, or its straight continuation up to tcpa_max, crosses the ship's track line
/// ahead of its bow (Rule 15: the give-way ship shall avoid crossing ahead).
bool crossesAhead(const Candidate& c, const ObservedShip& ship, double tcpa_max) {
  const Vec2 d = ship.velocity.normalized(), n = d.perp();
  if (d.squaredNorm() == 0.0) return false;
  Vec2 prev = c.states[0].position - ship.position;
  for (std::size_t k = 1; k < c.states.size(); ++k) {
    const Vec2 rel = c.states[k].position - (ship.position + ship.velocity * (c.rollout_dt * static_cast<double>(k)));
    const double l0 = prev.dot(n), l1 = rel.dot(n);
    if ((l0 > 0.0) != (l1 > 0.0)) {
      const double f = l0 == l1 ? 0.0 : l0 / (l0 - l1);
      if ((prev + (rel - prev) * f).dot(d) > 0.0) return true;
    }
    prev = rel;
  }
  return straightCrossesAhead(c.end().position, c.end_ground_velocity, ship,
                              ship.position + ship.velocity * c.horizon(), tcpa_max);
}

struct Duty {
  std::size_t ship;
  const LatchedEncounter* e;
  double pass{0};            ///< m, distance to pass clear at: dcpa_safe; min_passing_distance under Rule 17(b)
  bool port_to_port{false};  ///< head-on: the ship must pass on our port side
  bool pass_astern{false};   ///< crossing give-way: never cross ahead of its bow
};

/// Does a straight course at ground velocity v (bow at `heading`) pass the duty's ship at no
/// less than `factor` x duty.pass?
bool straightClear(const LocalContext& ctx, const Duty& duty, Vec2 v, double heading, double factor,
                   const ColregsThresholds& th) {
  const double pass = factor * duty.pass;
  const ObservedShip& ship = ctx.ships[duty.ship];
  const Vec2 rel = ship.position - ctx.own.position, w = ship.velocity - v;
  const ClosestApproach cpa = closestApproach(rel, w);
  const bool ahead = cpa.tcpa > 0.0 && cpa.tcpa < th.tcpa_max;
  if (ahead && cpa.dcpa < pass) return false;
  if (duty.port_to_port && ahead && angleDiff((rel + w * cpa.tcpa).angle(), heading) <= 0.0) return false;
  if (duty.pass_astern && straightCrossesAhead(ctx.own.position, v, ship, ship.position, th.tcpa_max)) return false;
  return true;
}

struct AvoidanceCourse {
  bool present_ok{false};  ///< the present course already passes clear of every ship
  double course{0};        ///< rad, course over ground to steer otherwise
};

/// The avoidance course: the smallest alteration whose straight course passes clear of every
/// ship with a duty to act, at kAvoidanceMargin x its passing distance. To starboard it is searched from
/// `held` (the latched heading) at least min_alteration away (Rule 8(b)) and no less than the
/// alteration already made; on either side (overtaking) from the present heading. If none
/// within 150 deg passes clear, the largest alteration searched. `must_alter`: a give-way or
/// head-on duty has not yet turned min_alteration to starboard, so the present course does not
/// count as clear even when it passes (a small drift that happens to clear is not an action
/// readily apparent to the other ship, Rule 8(b); Imazu problems 6 and 14 caught it).
AvoidanceCourse avoidanceCourse(const LocalContext& ctx, const std::vector<Duty>& duties, bool starboard_only,
                                double held, double present_factor, const ColregsThresholds& th,
                                double min_alteration, bool must_alter) {
  const VesselSpec& spec = ctx.scenario->vessel;
  const Vec2 current = ctx.scenario->current->at(ctx.own.position, ctx.t);
  const double u = std::max(ctx.own.u, 0.3 * spec.speed);
  const double factor = kAvoidanceMargin;
  auto clearAt = [&](double heading, double at) {
    const Vec2 v = Vec2::polar(u, heading) + current;
    return std::all_of(duties.begin(), duties.end(),
                       [&](const Duty& d) { return straightClear(ctx, d, v, heading, at, th); });
  };
  auto cog = [&](double heading) { return (Vec2::polar(u, heading) + current).angle(); };
  AvoidanceCourse out;
  if (!must_alter && clearAt(ctx.own.heading, present_factor)) {
    out.present_ok = true;
    out.course = cog(ctx.own.heading);
    return out;
  }
  const double max_alteration = kAlterationStep * kAlterationSteps;
  if (starboard_only) {
    const double start = std::max(min_alteration, -angleDiff(ctx.own.heading, held));
    for (double delta = start; delta <= max_alteration; delta += kAlterationStep)
      if (clearAt(held - delta, factor)) return {false, cog(held - delta)};
    out.course = cog(held - std::max(start, max_alteration));
    return out;
  }
  for (double delta = min_alteration; delta <= max_alteration; delta += kAlterationStep)
    for (const double side : {-1.0, 1.0})  // starboard first on a tie
      if (clearAt(ctx.own.heading + side * delta, factor)) return {false, cog(ctx.own.heading + side * delta)};
  out.course = cog(ctx.own.heading - max_alteration);
  return out;
}

}  // namespace

void ColregsCritic::prepare(const LocalContext& ctx, const std::vector<Candidate>& candidates, DwaHints& hints) {
  candidates_ = &candidates;
  keep_.assign(candidates.size(), 1);
  note_.clear();
  const ColregsThresholds& th = latch_.thresholds();
  const VesselSpec& spec = ctx.scenario->vessel;
  const Vec2 current = ctx.scenario->current->at(ctx.own.position, ctx.t);
  const Vec2 own_v = VesselModel::groundVelocity(ctx.own, current);

  std::vector<Duty> acting, standing;
  bool starboard_only = false, must_alter = false;
  bool giving_way_to_an_unpassed_ship = false;  // a head-on or give-way ship still closing (TCPA > 0)
  // The ground velocity of resuming the route (toward the lookahead point, crabbing against the
  // current at the present speed): a duty ends only once that would not close on the ship again.
  std::optional<Vec2> resume_v;
  if (const Vec2 los = ctx.lookahead - ctx.own.position; los.norm() > 1e-9) {
    const double u = std::max(ctx.own.u, 1e-3);
    resume_v = Vec2::polar(u, crabHeading(current, los.normalized(), u)) + current;
  }
  // Where the present yaw would stop at the hull's yaw acceleration (the 3-DOF hull swings on).
  std::optional<std::pair<double, Vec2>> stopping_course;
  if (params_.colregs_latch_stopping != 0 && std::abs(ctx.own.r) > params_.colregs_turn_tolerance) {
    const double heading = ctx.own.heading + ctx.own.r * std::abs(ctx.own.r) / (2.0 * std::max(spec.max_yaw_accel, 1e-9));
    stopping_course = std::pair{heading, Vec2::polar(std::max(ctx.own.u, 0.0), heading) + current};
  }
  struct Latent {
    std::size_t ship;
    const EncounterGeometry* g;  // as the latch has just measured it
    double dcpa_sigma;           // the track's, as measured there
  };
  std::vector<Latent> latent;  // ships with no duty that a turn could make a risk of
  const bool sweep_on = params_.colregs_new_risk_sweep > 0.0;
  for (std::size_t i = 0; i < ctx.ships.size(); ++i) {
    const ObservedShip& s = ctx.ships[i];
    // A track's TCPA is uncertain by tcpaSigma (its position and, more, its velocity error):
    // hold the duty that many sigmas past the CPA, and act under Rule 17(b) only that many sigmas
    // inside its thresholds (all 0 on the truth).
    const Vec2 rel = s.position - ctx.own.position, w = s.velocity - own_v;
    const double tcpa_sigma = tcpaSigma(rel, w, s.position_sigma, s.velocity_sigma);
    // The DCPA doubt fades with the time left: at Rule 17(b)'s TCPA threshold the vessel can
    // still afford to wait for a surer track, near the CPA it cannot (a 3-DOF hull needs the
    // seconds: random encounter 91 of seed 1 collided when the full doubt delayed the action).
    const double time_left = std::clamp(closestApproach(rel, w).tcpa / std::max(th.standon_act_tcpa, 1e-9), 0.0, 1.0);
    const double dcpa_sigma = dcpaSigma(rel, w, s.position_sigma, s.velocity_sigma);
    const double dcpa_doubt = dcpa_sigma * time_left;
    // The release margin is capped: alongside a ship at a similar speed the TCPA's doubt runs to
    // minutes, and the duty never ended (random encounter 969 of seed 1, 3-DOF: the own ship kept
    // its stand-on course beside TS1 until the time limit, 4 km past the goal).
    const LatchMargins margins{.release_after = std::min(params_.colregs_release_sigmas * tcpa_sigma,
                                                         params_.colregs_release_max),
                               .act_tcpa = params_.colregs_act_sigmas * tcpa_sigma,
                               .act_range = params_.colregs_act_sigmas * s.position_sigma,
                               .act_dcpa = params_.colregs_act_dcpa_sigmas * dcpa_doubt,
                               .latch_dcpa = params_.colregs_latch_dcpa_sigmas * dcpa_sigma,
                               .resume_velocity = resume_v,
                               .stopping_course = stopping_course};
    const LatchedEncounter& e = latch_.update(s.name, ctx.t, ctx.own.position, ctx.own.heading, ctx.own.u, own_v,
                                              s.position, s.velocity, spec.radius + s.radius, margins);
    Duty duty{i, &e, th.dcpa_safe};
    if (e.type == EncounterType::HeadOn || e.type == EncounterType::CrossingGiveWay) {
      LatchedEncounter& held = *latch_.find(s.name);
      held.altered = std::max(held.altered, -angleDiff(ctx.own.heading, held.held_heading));
      if (held.altered < params_.colregs_min_alteration) must_alter = true;
      if (e.last.cpa.tcpa > 0.0) giving_way_to_an_unpassed_ship = true;
    }
    switch (e.type) {
      case EncounterType::None:
        if (latentOnThePresentCourse(e.last, s, th, params_.colregs_new_risk_range, sweep_on))
          latent.push_back({i, &e.last, dcpa_sigma});
        continue;
      case EncounterType::HeadOn:
        duty.port_to_port = true;
        starboard_only = true;
        addNote(note_, "head-on " + s.name);
        break;
      case EncounterType::CrossingGiveWay:
        duty.pass_astern = true;
        starboard_only = true;
        addNote(note_, "give-way " + s.name);
        break;
      case EncounterType::Overtaking: addNote(note_, "overtaking " + s.name); break;
      case EncounterType::CrossingStandOn:
      case EncounterType::Overtaken:
        if (!e.acting) {
          addNote(note_, "stand-on " + s.name);
          standing.push_back(duty);
          continue;
        }
        if (e.type == EncounterType::CrossingStandOn) starboard_only = true;  // Rule 17(c)
        duty.pass = params_.colregs_min_passing_distance;  // Rule 17(b): avoid the collision, well clear
        addNote(note_, "stand-on " + s.name + " acting (Rule 17(b))");
        break;
    }
    acting.push_back(duty);
  }

  // Applies one constraint to the survivors, unless it would leave none (Rule 2(b)).
  std::vector<char> ok(candidates.size());
  auto apply = [&](const std::string& what, const std::string& ship, auto&& allowed) {
    std::size_t pass = 0;
    for (std::size_t j = 0; j < candidates.size(); ++j) {
      ok[j] = !candidates[j].vetoed && keep_[j] && allowed(candidates[j]);
      pass += ok[j] ? 1 : 0;
    }
    if (pass == 0) {
      addNote(note_, "relaxed " + what + " for " + ship + " (Rule 2(b))");
      return;
    }
    for (std::size_t j = 0; j < candidates.size(); ++j)
      if (!ok[j]) keep_[j] = 0;
  };

  const double tol = params_.colregs_turn_tolerance;
  for (const Duty& duty : acting) {
    const ObservedShip& ship = ctx.ships[duty.ship];
    const LatchedEncounter& e = *duty.e;
    const double radii = spec.radius + ship.radius;
    const double pass = std::min(duty.pass, e.last.range);  // cannot ask for more than the range now
    auto clear = [&](const Candidate& c) {
      const Pass p = predictedPass(c, ship, c.ship_clearance[duty.ship] + radii, th.tcpa_max);
      return p.distance >= pass && (!duty.port_to_port || p.bearing > 0.0);
    };
    // A turn to port is allowed only back toward the latched heading, never past it, and only
    // when it still passes clear: no port turn for this ship until the encounter is over.
    auto port_ok = [&](const Candidate& c) {
      return c.cmd.r <= tol || (angleDiff(c.end().heading, e.held_heading) <= 0.0 && clear(c));
    };
    switch (e.type) {
      case EncounterType::HeadOn:
        apply("starboard action", ship.name,
              [&](const Candidate& c) { return c.cmd.r < -tol || (clear(c) && port_ok(c)); });
        break;
      case EncounterType::CrossingGiveWay:
        apply("pass astern", ship.name, [&](const Candidate& c) { return !crossesAhead(c, ship, th.tcpa_max); });
        apply("starboard action", ship.name,
              [&](const Candidate& c) { return c.cmd.r < -tol || (clear(c) && port_ok(c)); });
        break;
      case EncounterType::CrossingStandOn:
        apply("no port turn (Rule 17(c))", ship.name, port_ok);
        apply("Rule 17(b) action", ship.name, clear);
        break;
      case EncounterType::Overtaken: apply("Rule 17(b) action", ship.name, clear); break;
      case EncounterType::Overtaking: apply("keep clear", ship.name, clear); break;
      case EncounterType::None: break;
    }
  }
  // Rules 7 and 8: no turn into a new risk of collision. A ship with no duty, whose present CPA
  // is clear, must not be made an encounter by our own turn: turning back to the route after
  // another duty did so (random encounter 180 of seed 1, 3-DOF: a 45 deg port turn toward a
  // ship 270 m off, just beyond colregs_range, latched it at 13 s from the CPA; they collided).
  // A turn that sweeps the velocity through a collision course makes one too (sweepsThroughRisk).
  // Not while a stand-on ship is latched: keeping its course and speed (Rule 17(a)) comes first,
  // and filtering its course-keeping samples broke it by a few degrees (Imazu 19 and 21).
  if (standing.empty()) {
    for (const Latent& l : latent) {
      const ObservedShip& ship = ctx.ships[l.ship];
      const EncounterGeometry& g = *l.g;
      const double pass = sweep_on ? newRiskDcpa(g, 0.0, th) : th.dcpa_safe;
      const double sweep = sweep_on ? newRiskDcpa(g, l.dcpa_sigma, th) : 0.0;
      apply("no new risk", ship.name, [&](const Candidate& c) {
        return predictedPass(c, ship, kInf, th.tcpa_max).distance >= pass &&
               !(sweep_on && sweepsThroughRisk(c, ship, th, sweep, params_.colregs_new_risk_sweep, tol,
                                               params_.colregs_min_alteration));
      });
    }
  }
  if (!acting.empty()) {
    // Rules 8 and 16: substantial action, early: steer for the smallest alteration that
    // passes clear, then hold it (give way, head-on) or make for the path again, within the
    // constraints (overtaking, Rule 17(b)).
    const LatchedEncounter* first = acting.front().e;  // the earliest latched sets the held heading
    for (const Duty& d : acting)
      if (d.e->t_latched < first->t_latched) first = d.e;
    // Hysteresis: once steering for an avoidance course, keep it until the present course
    // clears by the margin; start only when it does not clear dcpa_safe itself.
    const double present_factor = hinting_ ? kAvoidanceMargin : 1.0;
    const AvoidanceCourse a = avoidanceCourse(ctx, acting, starboard_only, first->held_heading, present_factor, th,
                                             params_.colregs_min_alteration, must_alter);
    hinting_ = !a.present_ok;
    if (hinting_) {
      hints.has_course = true;
      hints.course = a.course;
      for (const Duty& d : standing) latch_.find(ctx.ships[d.ship].name)->suspended = true;
      return;
    }
    // A head-on or give-way duty whose present course passes clear, with the route abaft the
    // beam, holds that course until the ship has passed its CPA (Rule 8(d)) instead of steering
    // for the route: port turns toward the ship are filtered out, and the heading critic then
    // preferred to go on turning to starboard, round a full circle (random encounter 65 of seed
    // 1, head-on: passed starboard to starboard after a round turn). With the route ahead of the
    // beam the vessel makes for it as before; held past the CPA, the resumed route kept closing
    // on the ship, so the duty never ended and the vessel sailed away (scene 3, dwa-colregs).
    const Vec2 to_route = ctx.lookahead - ctx.own.position;
    const bool route_abaft = to_route.squaredNorm() > 1e-12 && std::abs(angleDiff(to_route.angle(), ctx.own.heading)) > kPi / 2;
    if (giving_way_to_an_unpassed_ship && route_abaft) {
      hints.has_course = true;
      hints.course = a.course;
    }
    // The duties to act need no alteration now: with a stand-on ship latched, keep the present
    // course and speed (below) rather than turn back to the route. That turn would be a course
    // change under Rule 17(a) once the other duty ends, and a track's duty ends later than the
    // truth's (colregs_release_sigmas): random encounters 27, 31 and 54 of seed 1 failed so.
  } else {
    hinting_ = false;
  }
  if (standing.empty()) return;
  // Rule 17(a)(i): keep course and speed; only the sample nearest to that survives. After a
  // duty to another ship suspended it, the course and speed to keep are the present ones.
  LatchedEncounter& e = *latch_.find(ctx.ships[standing.front().ship].name);
  if (e.suspended) {
    e.held_heading = ctx.own.heading;
    e.held_speed = ctx.own.u;
    e.suspended = false;
  }
  const double r_hold = std::clamp(angleDiff(e.held_heading, ctx.own.heading) / kCourseHoldTime,
                                   -spec.max_yaw_rate, spec.max_yaw_rate);
  const double dt = ctx.dt > 0.0 ? ctx.dt : 0.1;
  const double us = std::max(spec.max_accel * dt, 1e-9), rs = std::max(spec.max_yaw_accel * dt, 1e-9);
  std::size_t best = candidates.size();
  double best_d = kInf;
  for (std::size_t j = 0; j < candidates.size(); ++j) {
    if (candidates[j].vetoed || !keep_[j]) continue;  // within the other duties' constraints
    const double du = (candidates[j].cmd.u - e.held_speed) / us, dr = (candidates[j].cmd.r - r_hold) / rs;
    if (du * du + dr * dr < best_d) best_d = du * du + dr * dr, best = j;
  }
  for (std::size_t j = 0; j < candidates.size(); ++j)
    if (j != best) keep_[j] = 0;
  hints.has_course = true;
  hints.course = e.held_heading;
}

double ColregsCritic::score(const Candidate& c) const {
  if (candidates_ == nullptr || candidates_->empty()) return 0.0;
  const std::ptrdiff_t j = &c - candidates_->data();
  if (j < 0 || static_cast<std::size_t>(j) >= keep_.size()) return 0.0;
  return keep_[static_cast<std::size_t>(j)] ? 0.0 : kVeto;
}

void ColregsCritic::debrief(const Candidate&, std::string& note) const {
  if (!note_.empty()) addNote(note, note_);
}

}  // namespace usvplan
