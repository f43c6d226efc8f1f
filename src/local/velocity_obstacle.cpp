// `--local vo-colregs`: velocity obstacles with COLREGs sectors, the standard baseline of the
// COLREGs literature (Kuwata, Wolf, Zarzhitsky, Huntsberger 2014, "Safe Maritime Autonomous
// Navigation With COLREGS, Using Velocity Obstacles", IEEE J. Oceanic Eng. 39(1)); our reading
// is in docs/local-planners.md, "A peer: velocity obstacles". Every control cycle:
//
//   1. candidate velocities: headings about the preferred one (toward the lookahead point,
//      crabbing against the live current) times speed levels in [0, service speed];
//   2. each ship's velocity obstacle: the velocities whose relative motion reaches its disc
//      (both hull radii + vo_safety_margin) within vo_time_horizon, measured from where the
//      vessel will be once it has turned to the candidate (so the turn it needs counts);
//   3. the COLREGs constraints of the latched encounters (EncounterLatch, the classification
//      the DWA's filter and the judge share): head-on and crossing give-way forbid Kuwata's V3,
//      the velocities that leave the ship on our starboard side (and, crossing, those that cross
//      ahead of its bow); stand-on keeps course and speed until Rule 17(b), then no port turn;
//      overtaking just avoids the VO;
//   4. islands: a candidate whose straight motion touches an inflated island soon is rejected;
//   5. the cheapest survivor (deviation from the preferred velocity plus hysteresis), Rule 2(b)
//      relaxing the COLREGs first and then the VOs (largest time to collision), steered with
//      the path follower's heading controller. No randomness: the same input, the same output.
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "usvplan/core/error.hpp"
#include "usvplan/cost/sailing_time.hpp"
#include "usvplan/local/colregs.hpp"
#include "usvplan/local/colregs_params.hpp"
#include "usvplan/local/heading_control.hpp"
#include "usvplan/local/planner.hpp"
#include "usvplan/local/vo_params.hpp"

namespace usvplan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// s until a point at relative position p (ship minus own) is within `radius` of us when we
/// move at w relative to it (own velocity minus the ship's); 0 when already within, +inf when
/// the relative motion never enters the disc. w inside the collision cone <=> finite.
double timeToCollision(Vec2 p, Vec2 w, double radius) {
  const double c = p.squaredNorm() - radius * radius;
  if (c <= 0.0) return 0.0;
  const double a = w.squaredNorm(), b = p.dot(w);
  if (a < 1e-12 || b <= 0.0) return kInf;  // not closing
  const double disc = b * b - a * c;
  if (disc < 0.0) return kInf;  // passes outside the disc
  return (b - std::sqrt(disc)) / a;
}

/// What one ship asks of us this cycle.
enum class Duty {
  None,          ///< not latched: its VO only
  PortSide,      ///< head-on (Rule 14): forbid V3, pass it port to port
  PassAstern,    ///< crossing give-way (Rule 15): forbid V3 and crossing ahead of its bow
  KeepClear,     ///< overtaking (Rule 13): its VO only
  StandOn,       ///< crossing stand-on / overtaken before Rule 17(b): keep course and speed
  NoPortTurn,    ///< crossing stand-on under Rule 17(b): its VO, and no turn to port (Rule 17(c))
  Act,           ///< overtaken under Rule 17(b): its VO only
};

struct ShipDuty {
  Duty duty{Duty::None};
  LatchedEncounter* e{nullptr};
  double radius{0};  ///< m, centre to centre: both hulls + margin (less when already closer)
};

struct Velocity {
  double u{0};        ///< m/s through the water
  double heading{0};  ///< rad, the bow
  Vec2 ground;        ///< m/s over ground in the live current
  double delay{0};    ///< s, until the vessel sails it (half the turn and the speed change)
  double ttc{kInf};   ///< s, earliest time to collision over all ships
  bool vo_free{true};
  bool island_free{true};
  bool colregs_ok{true};
  double cost{0};
};

void addNote(std::string& note, const std::string& what) { note += (note.empty() ? "" : "; ") + what; }

void checkContext(const LocalContext& ctx) {
  if (ctx.scenario == nullptr) throw Error("vo-colregs: LocalContext.scenario is null");
  if (!ctx.scenario->current) throw Error("vo-colregs: the scenario has no current field (expected a zero field)");
  if (!ctx.own.position.finite() || !std::isfinite(ctx.own.heading) || !std::isfinite(ctx.own.u))
    throw Error("vo-colregs: own state is not finite");
}

/// The point of the global path `ahead` metres beyond the vessel's projection on its present
/// leg (at least the lookahead point's distance; the path's end at most). Without a path: the
/// lookahead point.
Vec2 pathAhead(const LocalContext& ctx, double ahead) {
  const std::vector<Vec2>* path = ctx.global_path;
  if (path == nullptr || path->size() < 2) return ctx.lookahead;
  std::size_t i = std::clamp<std::size_t>(ctx.path_index, 1, path->size() - 1);
  const Vec2 a = (*path)[i - 1], b = (*path)[i];
  const Vec2 ab = b - a;
  const double f = ab.squaredNorm() > 0.0 ? std::clamp((ctx.own.position - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 1.0;
  Vec2 at = a + ab * f;
  double left = std::max(ahead, distance(at, ctx.lookahead));
  for (; i < path->size(); ++i) {
    const double leg = distance(at, (*path)[i]);
    if (leg >= left) return leg > 0.0 ? at + ((*path)[i] - at) * (left / leg) : at;
    left -= leg;
    at = (*path)[i];
  }
  return path->back();
}

/// The planner's COLREGs thresholds: the `colregs` group's, except that ships are classified
/// out to vo_colregs_range and up to a TCPA no shorter than the VO horizon, so that a ship's
/// rule is known before its VO makes us act (the DWA's 6 s rollouts need only 200 m).
ColregsThresholds voThresholds(const VoParams& vo, const ColregsParams& colregs) {
  ColregsThresholds th = colregsThresholds(colregs);
  th.range = vo.vo_colregs_range;
  th.tcpa_max = std::max(th.tcpa_max, vo.vo_time_horizon);
  return th;
}

class VoPlanner final : public LocalPlanner {
 public:
  VoPlanner(const VoParams& vo, const ColregsParams& colregs) : p_(vo), latch_(voThresholds(vo, colregs)) {}
  std::string name() const override { return "vo-colregs"; }
  LocalDecision decide(const LocalContext& ctx) override;

 private:
  std::vector<ShipDuty> assess(const LocalContext& ctx, Vec2 own_v, std::string& note);
  void evaluate(const LocalContext& ctx, Vec2 own_v, const std::vector<ShipDuty>& duties, Velocity& c,
                bool skip_standing) const;
  bool islandFree(const LocalContext& ctx, Vec2 own_v, const Velocity& c) const;
  double cost(const Velocity& c, double pref_heading, double speed) const;
  LocalDecision steer(const LocalContext& ctx, const Velocity& c, std::string note);

  VoParams p_;
  EncounterLatch latch_;
  bool has_prev_{false};  ///< a previous choice exists (hysteresis)
  double prev_u_{0}, prev_heading_{0};
};

std::vector<ShipDuty> VoPlanner::assess(const LocalContext& ctx, Vec2 own_v, std::string& note) {
  const VesselSpec& spec = ctx.scenario->vessel;
  std::vector<ShipDuty> out(ctx.ships.size());
  for (std::size_t i = 0; i < ctx.ships.size(); ++i) {
    const ObservedShip& s = ctx.ships[i];
    latch_.update(s.name, ctx.t, ctx.own.position, ctx.own.heading, ctx.own.u, own_v, s.position, s.velocity,
                  spec.radius + s.radius);
    ShipDuty& d = out[i];
    d.e = latch_.find(s.name);
    // Inside the margin already (a close pass, a ship that turned into us): shrink the disc to
    // just inside the present range, so the VO is every closing velocity rather than everything.
    const double hulls = spec.radius + s.radius, range = distance(s.position, ctx.own.position);
    d.radius = std::max(hulls, std::min(hulls + p_.vo_safety_margin, range - 0.5));
    switch (d.e->type) {
      case EncounterType::None: break;
      case EncounterType::HeadOn:
        d.duty = Duty::PortSide;
        addNote(note, "head-on " + s.name);
        break;
      case EncounterType::CrossingGiveWay:
        d.duty = Duty::PassAstern;
        addNote(note, "give-way " + s.name);
        break;
      case EncounterType::Overtaking:
        d.duty = Duty::KeepClear;
        addNote(note, "overtaking " + s.name);
        break;
      case EncounterType::CrossingStandOn:
      case EncounterType::Overtaken:
        // Rule 17(b) by contact time as well: a ship that closes slowly (converging at 10 deg)
        // reaches the hull before its TCPA ever drops below colregs_standon_act_tcpa.
        if (!d.e->acting && timeToCollision(s.position - ctx.own.position, own_v - s.velocity,
                                            hulls + latch_.thresholds().standon_act_margin) < p_.vo_standon_contact_time)
          d.e->acting = true;
        if (!d.e->acting) {
          d.duty = Duty::StandOn;
          addNote(note, "stand-on " + s.name);
        } else {
          d.duty = d.e->type == EncounterType::CrossingStandOn ? Duty::NoPortTurn : Duty::Act;
          addNote(note, "stand-on " + s.name + " acting (Rule 17(b))");
        }
        break;
    }
  }
  return out;
}

bool VoPlanner::islandFree(const LocalContext& ctx, Vec2 own_v, const Velocity& c) const {
  const double horizon = p_.vo_island_horizon;
  if (horizon <= 0.0) return true;
  // Already inside an inflated outline (started near a coast, set by the current): the real
  // outlines, or every candidate would be rejected.
  const ObstacleMap& map = ctx.scenario->inflated_islands.inside(ctx.own.position) ? ctx.scenario->islands
                                                                                   : ctx.scenario->inflated_islands;
  if (map.empty()) return true;
  const double delay = std::min(c.delay, horizon);
  const Vec2 a = ctx.own.position, b = a + own_v * delay, end = b + c.ground * (horizon - delay);
  return (delay <= 0.0 || map.segmentFree(a, b)) && map.segmentFree(b, end);
}

void VoPlanner::evaluate(const LocalContext& ctx, Vec2 own_v, const std::vector<ShipDuty>& duties, Velocity& c,
                         bool skip_standing) const {
  const ColregsThresholds& th = latch_.thresholds();
  c.ttc = kInf;
  c.vo_free = true;
  c.colregs_ok = true;
  for (std::size_t i = 0; i < ctx.ships.size(); ++i) {
    const ObservedShip& s = ctx.ships[i];
    const ShipDuty& d = duties[i];
    if (skip_standing && d.duty == Duty::StandOn) continue;  // keeping course for it is the point
    const Vec2 rel = s.position - ctx.own.position;
    // Until the turn is made the vessel keeps its present velocity; then the candidate's.
    const double t1 = timeToCollision(rel, own_v - s.velocity, d.radius);
    const Vec2 after = rel - (own_v - s.velocity) * c.delay;  // the ship relative to us then
    const Vec2 w = c.ground - s.velocity;
    const double ttc = t1 <= c.delay ? t1 : c.delay + timeToCollision(after, w, d.radius);
    c.ttc = std::min(c.ttc, ttc);
    if (ttc < p_.vo_time_horizon) c.vo_free = false;
    switch (d.duty) {
      case Duty::PortSide:
      case Duty::PassAstern:
        // Kuwata's V3: the relative motion must leave the ship on our port side (w x rel > 0);
        // its boundary runs through the ship's own velocity, where nothing passes at all.
        if (w.squaredNorm() < 1e-4 || w.cross(after) <= 1e-9 * w.norm() * after.norm()) c.colregs_ok = false;
        // Ours, with the judge's "no port turn": never to port of the heading held at latching
        // (V3 alone lets us match the ship's velocity after a port turn and run beside it).
        if (angleDiff(c.heading, d.e->held_heading) > 0.0) c.colregs_ok = false;
        if (d.duty == Duty::PassAstern && s.velocity.squaredNorm() > 0.0) {
          // Rule 15: never cross its track line ahead of its bow (within the classification's
          // TCPA window). In its frame the track is the line through it along its course d.
          const Vec2 dir = s.velocity.normalized(), r0 = -after;
          const double wd = w.cross(dir);
          if (std::abs(wd) > 1e-9) {
            const double t = -r0.cross(dir) / wd;
            if (t > 0.0 && t < th.tcpa_max && (r0 + w * t).dot(dir) > 0.0) c.colregs_ok = false;
          }
        }
        break;
      case Duty::NoPortTurn:
        if (angleDiff(c.heading, d.e->held_heading) > 0.0) c.colregs_ok = false;  // Rule 17(c)
        break;
      case Duty::None:
      case Duty::KeepClear:
      case Duty::StandOn:
      case Duty::Act: break;
    }
  }
  c.island_free = islandFree(ctx, own_v, c);
}

/// Deviation from the preferred velocity, Kuwata's ||v_pref - v|| over the service speed
/// (through the water, so the current cancels): |v1 - v2|^2 = (u1 - u2)^2 + u1·u2·chord^2, with
/// the speed term weighted by vo_speed_weight (1: the plain norm). Plus the same distance from
/// the previous choice times vo_hysteresis_weight.
double VoPlanner::cost(const Velocity& c, double pref_heading, double speed) const {
  auto dist = [&](double u, double heading) {
    const double ds = p_.vo_speed_weight * (u - c.u) / speed;
    const double chord = 2.0 * std::sin(0.5 * std::abs(angleDiff(c.heading, heading)));
    return std::sqrt(ds * ds + (u * c.u) / (speed * speed) * chord * chord);
  };
  double j = dist(speed, pref_heading);
  if (has_prev_) j += p_.vo_hysteresis_weight * dist(prev_u_, prev_heading_);
  return j;
}

LocalDecision VoPlanner::steer(const LocalContext& ctx, const Velocity& c, std::string note) {
  LocalDecision out;
  out.command.u = c.u;
  out.command.r = yawRateToward(angleDiff(c.heading, ctx.own.heading), ctx.scenario->vessel);
  out.note = std::move(note);
  has_prev_ = true;
  prev_u_ = c.u;
  prev_heading_ = c.heading;
  return out;
}

LocalDecision VoPlanner::decide(const LocalContext& ctx) {
  checkContext(ctx);
  const VesselSpec& spec = ctx.scenario->vessel;
  const double speed = std::max(spec.speed, 1e-9);
  const Vec2 current = ctx.scenario->current->at(ctx.own.position, ctx.t);
  const Vec2 own_v = VesselModel::groundVelocity(ctx.own, current);

  std::string note;
  std::vector<ShipDuty> duties = assess(ctx, own_v, note);

  // The preferred velocity: service speed, the heading that holds the track to the lookahead;
  // during an encounter, to the path vo_preferred_distance ahead instead. 40 m ahead, a 60 m
  // avoidance offset turns the preferred heading 56 deg back toward the path, and the cheapest
  // velocity outside a VO is then one that turns back toward the path alongside the other ship.
  const bool encounter = std::any_of(duties.begin(), duties.end(), [](const ShipDuty& d) { return d.duty != Duty::None; });
  const Vec2 target = encounter ? pathAhead(ctx, p_.vo_preferred_distance) : ctx.lookahead;
  const Vec2 to = target - ctx.own.position;
  const double pref = to.norm() > 1e-9 ? crabHeading(current, to.normalized(), spec.speed) : ctx.own.heading;
  auto make = [&](double u, double heading) {
    Velocity c;
    c.u = u;
    c.heading = heading;
    c.ground = Vec2::polar(u, heading) + current;
    const double turn = spec.max_yaw_rate > 0.0 ? std::abs(angleDiff(heading, ctx.own.heading)) / spec.max_yaw_rate : 0.0;
    const double accel = spec.max_accel > 0.0 ? std::abs(u - ctx.own.u) / spec.max_accel : 0.0;
    c.delay = 0.5 * std::max(turn, accel);
    return c;
  };

  // Rule 17(a)(i): with only stand-on duties, keep course and speed as latched, unless that
  // runs into another ship's VO or an island. A duty to act for any ship suspends it (one
  // cannot stand on while giving way); when it resumes, the course and speed are the present.
  const bool acting = std::any_of(duties.begin(), duties.end(), [](const ShipDuty& d) {
    return d.duty != Duty::None && d.duty != Duty::StandOn;
  });
  const auto standing = std::find_if(duties.begin(), duties.end(), [](const ShipDuty& d) { return d.duty == Duty::StandOn; });
  if (standing != duties.end()) {
    LatchedEncounter& e = *standing->e;  // the first stand-on ship's course and speed are the ones kept
    if (!acting) {
      if (e.suspended) {
        e.held_heading = ctx.own.heading;
        e.held_speed = ctx.own.u;
        e.suspended = false;
      }
      Velocity hold = make(e.held_speed, e.held_heading);
      evaluate(ctx, own_v, duties, hold, /*skip_standing=*/true);
      if (hold.vo_free && hold.island_free) return steer(ctx, hold, note);
      addNote(note, "course-keeping suspended: another ship's VO or an island");
    }
    for (ShipDuty& d : duties)
      if (d.duty == Duty::StandOn) d.e->suspended = true;
  }

  // The candidates: headings centre + k·step, k = -half..half (starboard first, so that a tie
  // goes to starboard), about the preferred heading and about the present one (well off the
  // track the preferred heading swings toward the path, and the course that avoids a ship may
  // lie beyond its reach), each at every speed level from the service speed down.
  const int half = std::max(0, p_.vo_headings / 2);
  const double step = half > 0 ? p_.vo_max_alteration / half : 0.0;
  const int levels = std::max(1, p_.vo_speeds);
  std::vector<Velocity> cands;
  cands.reserve(static_cast<std::size_t>(2 * (2 * half + 1) * levels));
  for (const double centre : {pref, ctx.own.heading})
    for (int k = -half; k <= half; ++k)
      for (int l = levels - 1; l >= 0; --l) {
        const double u = levels > 1 ? spec.speed * l / (levels - 1) : spec.speed;
        Velocity c = make(u, wrapAngle(centre + step * k));
        evaluate(ctx, own_v, duties, c, /*skip_standing=*/false);
        c.cost = cost(c, pref, speed);
        cands.push_back(c);
      }

  auto cheapest = [&](auto&& allowed) {
    const Velocity* best = nullptr;
    for (const Velocity& c : cands)
      if (allowed(c) && (best == nullptr || c.cost < best->cost)) best = &c;
    return best;
  };
  if (const Velocity* c = cheapest([](const Velocity& v) { return v.vo_free && v.island_free && v.colregs_ok; }))
    return steer(ctx, *c, note);
  // Rule 2(b): departing from the rules to avoid immediate danger. The COLREGs go first.
  if (const Velocity* c = cheapest([](const Velocity& v) { return v.vo_free && v.island_free; })) {
    addNote(note, "relaxed COLREGs (Rule 2(b))");
    return steer(ctx, *c, note);
  }
  // Nothing clears every VO: the latest collision, clear of islands if any is.
  const bool any_island_free = std::any_of(cands.begin(), cands.end(), [](const Velocity& v) { return v.island_free; });
  const Velocity* best = nullptr;
  for (const Velocity& c : cands) {
    if (any_island_free && !c.island_free) continue;
    if (best == nullptr || c.ttc > best->ttc || (c.ttc == best->ttc && c.cost < best->cost)) best = &c;
  }
  addNote(note, std::isfinite(best->ttc) ? fmt::format("no velocity clear of every VO: latest collision in {:.1f} s", best->ttc)
                                         : "no velocity clear of the islands");
  return steer(ctx, *best, note);
}

}  // namespace

std::unique_ptr<LocalPlanner> makeVoPlanner(const ParamValues& params) {
  return std::make_unique<VoPlanner>(VoParams::from(params), ColregsParams::from(params));
}

}  // namespace usvplan
