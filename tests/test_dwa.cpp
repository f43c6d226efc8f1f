// The DWA local planners: window and rollouts (vessel model, live current, ships moved along
// their velocity), the COLREGs filter's choices in head-on / crossing / stand-on encounters,
// scale-invariant critics, the D* speed factor, the dead end, and the registry.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "usvplan/core/error.hpp"
#include "usvplan/local/colregs.hpp"
#include "usvplan/local/critics.hpp"
#include "usvplan/local/dwa.hpp"
#include "usvplan/vessel/model.hpp"

namespace usvplan {
namespace {

Scenario openWater() {
  Scenario s;
  s.name = "test";
  s.bounds = {{-2000, -2000}, {2000, 2000}};
  s.current = std::make_shared<UniformField>(Vec2{});
  return s;
}


Polygon box(Vec2 lo, Vec2 hi) { return {{lo.x, lo.y}, {hi.x, lo.y}, {hi.x, hi.y}, {lo.x, hi.y}}; }

VesselState ownAt(Vec2 p, double heading, double u, double r = 0.0) {
  VesselState s;
  s.position = p;
  s.heading = heading;
  s.u = u;
  s.r = r;
  return s;
}

LocalContext context(const Scenario& s, const VesselModel& m, VesselState own, Vec2 lookahead,
                     std::vector<ObservedShip> ships = {}, double t = 0.0) {
  LocalContext c;
  c.scenario = &s;
  c.model = &m;
  c.t = t;
  c.own = own;
  c.ships = std::move(ships);
  c.lookahead = lookahead;
  c.goal = lookahead;
  c.dt = 0.1;
  return c;
}

DwaPlanner& asDwa(LocalPlanner& p) { return dynamic_cast<DwaPlanner&>(p); }

const Candidate& chosen(const DwaPlanner& p, const VesselCommand& cmd) {
  const auto& c = p.lastCandidates();
  auto it = std::find_if(c.begin(), c.end(), [&](const Candidate& k) { return k.cmd.u == cmd.u && k.cmd.r == cmd.r; });
  EXPECT_NE(it, c.end());
  return *it;
}

const double kTol = ColregsParams{}.colregs_turn_tolerance;

// ---------------------------------------------------------------- window and rollouts

TEST(DwaWindow, IsTheReachableSetWithinOneControlPeriodClippedToTheLimits) {
  const VesselSpec spec;  // speed 10, yaw 0.8, accel 2, yaw accel 1.6
  const DynamicWindow w = dynamicWindow(ownAt({}, 0, 9.9, 0.75), spec, 0.1);
  EXPECT_DOUBLE_EQ(w.u_min, 9.7);
  EXPECT_DOUBLE_EQ(w.u_max, 10.0);
  EXPECT_DOUBLE_EQ(w.r_min, 0.75 - 0.16);
  EXPECT_DOUBLE_EQ(w.r_max, 0.8);
  const DynamicWindow stopped = dynamicWindow(ownAt({}, 0, 0.1, 0), spec, 0.1);
  EXPECT_DOUBLE_EQ(stopped.u_min, 0.0);
}

TEST(DwaRollout, GridOfSamplesRolledOutWithTheModelInTheLiveCurrent) {
  Scenario s = openWater();
  s.current = std::make_shared<UniformField>(Vec2{1.0, 0.5});
  const auto model = makeKinematicModel(s.vessel);
  auto p = makeLocalPlanner("dwa", s.params);
  p->decide(context(s, *model, ownAt({0, 0}, 0, 10), {100, 0}));
  const auto& cands = asDwa(*p).lastCandidates();
  const DwaParams dwa;
  ASSERT_EQ(cands.size(), static_cast<std::size_t>(dwa.dwa_speed_samples * dwa.dwa_yaw_samples));
  const auto straight = std::find_if(cands.begin(), cands.end(), [](const Candidate& c) { return c.cmd.u == 10 && c.cmd.r == 0; });
  ASSERT_NE(straight, cands.end()) << "hold course (u_now, 0) must be a sample";
  EXPECT_EQ(straight->states.size(), static_cast<std::size_t>(dwa.dwa_horizon / dwa.dwa_rollout_dt) + 1);
  // 6 s at 10 m/s through the water plus 6 s of the (1, 0.5) m/s current.
  EXPECT_NEAR(straight->end().position.x, 66.0, 1e-9);
  EXPECT_NEAR(straight->end().position.y, 3.0, 1e-9);
  EXPECT_NEAR(straight->end_ground_velocity.x, 11.0, 1e-12);
}

/// A current that grows with time: c = (t / 10, 0).
class RisingCurrent final : public CurrentField {
 public:
  Vec2 at(Vec2, double t) const override { return {t / 10.0, 0.0}; }
  bool timeVarying() const override { return true; }
};

TEST(DwaRollout, ReadsTheCurrentAtTheRolloutsOwnTime) {
  Scenario s = openWater();
  s.current = std::make_shared<RisingCurrent>();
  const auto model = makeKinematicModel(s.vessel);
  auto p = makeLocalPlanner("dwa", s.params);
  p->decide(context(s, *model, ownAt({0, 0}, 0, 10), {100, 0}, {}, 100.0));
  const Candidate& c = chosen(asDwa(*p), {10, 0});
  // Held over each 0.25 s step: sum over k = 0..23 of (100 + 0.25 k) / 10 * 0.25.
  double drift = 0.0;
  for (int k = 0; k < 24; ++k) drift += (100.0 + 0.25 * k) / 10.0 * 0.25;
  EXPECT_NEAR(c.end().position.x, 60.0 + drift, 1e-9);
}

TEST(DwaRollout, ShipsMoveAlongTheirVelocityAndTheGapIsExactBetweenSamples) {
  Scenario s = openWater();
  const auto model = makeKinematicModel(s.vessel);
  auto p = makeLocalPlanner("dwa", s.params);
  p->decide(context(s, *model, ownAt({0, 0}, 0, 10), {100, 0}, {{"TS1", 5, {30, 20}, {0, -5}}}));
  const Candidate& c = chosen(asDwa(*p), {10, 0});
  // Relative position (30 - 10 tau, 20 - 5 tau) is closest at tau = 3.2 s: |(-2, 4)| = 4.472 m.
  EXPECT_NEAR(c.ship_clearance[0], std::hypot(2.0, 4.0) - 8.0, 1e-9);
  EXPECT_NEAR(c.end_ship_clearance[0], std::hypot(30.0, 10.0) - 8.0, 1e-9);
  EXPECT_TRUE(c.vetoed);
  EXPECT_STREQ(c.vetoed_by, "admissibility");
}

TEST(DwaRollout, WorksWithTheThreeDofModel) {
  Scenario s = openWater();
  s.vessel.model.enabled = true;
  const auto model = makeVesselModel(s.vessel);
  ASSERT_NE(model->name(), "kinematic");
  auto p = makeLocalPlanner("proposed", s.params);
  const LocalDecision d = p->decide(context(s, *model, ownAt({0, 0}, 0, 8), {100, 50}, {{"TS1", 5, {150, 0}, {-5, 0}}}));
  EXPECT_TRUE(std::isfinite(d.command.u) && std::isfinite(d.command.r));
  EXPECT_GT(d.command.u, 0.0);
}

TEST(DwaRollout, TheThreeDofRolloutsCoarserStepPredictsTheSameTrackWithinAFewCentimetres) {
  // dwa_model_step (0.05 s) against the model's own 0.01 s RK4: a full-rudder turn from 8 m/s and
  // a stop, rolled out over the 6 s horizon in 0.25 s steps as the generator does.
  Scenario s = openWater();
  s.vessel.model.enabled = true;
  const auto fine = makeVesselModel(s.vessel);
  const auto coarse = fine->withIntegrationStep(0.05);
  ASSERT_NE(coarse, nullptr);
  EXPECT_EQ(fine->withIntegrationStep(0.005), nullptr);  // never finer than the truth
  EXPECT_EQ(makeKinematicModel(s.vessel)->withIntegrationStep(0.05), nullptr);
  for (const VesselCommand cmd : {VesselCommand{8.0, s.vessel.max_yaw_rate}, VesselCommand{0.0, -s.vessel.max_yaw_rate}}) {
    VesselState a = ownAt({0, 0}, 0, 8), b = a;
    double worst = 0.0;
    for (int k = 0; k < 24; ++k) {
      a = fine->step(a, cmd, {0.3, -0.2}, 0.25);
      b = coarse->step(b, cmd, {0.3, -0.2}, 0.25);
      worst = std::max(worst, distance(a.position, b.position));
    }
    EXPECT_LT(worst, 0.05) << "u " << cmd.u << ", r " << cmd.r;  // measured 1.1 and 1.9 cm: mostly the 20 Hz controller
    EXPECT_GT(distance(a.position, {0, 0}), 5.0);  // it did move
  }
  // The planner decides alike with either step here.
  auto p = makeLocalPlanner("proposed", s.params);
  ParamValues own = s.params;
  own.set("dwa_model_step", 0.0);
  auto q = makeLocalPlanner("proposed", own);
  const auto ctx = context(s, *fine, ownAt({0, 0}, 0, 8), {100, 50}, {{"TS1", 5, {150, 0}, {-5, 0}}});
  EXPECT_EQ(p->decide(ctx).command.r, q->decide(ctx).command.r);
}

// ---------------------------------------------------------------- COLREGs in the planner

TEST(DwaColregs, HeadOnTurnsToStarboard) {
  const Scenario s = openWater();
  const auto model = makeKinematicModel(s.vessel);
  auto colregs = makeLocalPlanner("dwa-colregs", s.params);
  const LocalDecision d = colregs->decide(context(s, *model, ownAt({0, 0}, 0, 10), {40, 0}, {{"TS1", 5, {150, 0}, {-5, 0}}}));
  EXPECT_LT(d.command.r, -kTol);
  EXPECT_NE(d.note.find("head-on TS1"), std::string::npos) << d.note;
}

TEST(DwaColregs, HeadOnSlightlyToStarboardStillTurnsToStarboardWherePlainDwaTurnsAway) {
  const Scenario s = openWater();
  const auto model = makeKinematicModel(s.vessel);
  const auto ctx = context(s, *model, ownAt({0, 0}, 0, 10), {40, 0}, {{"TS1", 5, {100, -6}, {-5, 0}}});
  // Plain DWA dodges to the side away from the ship: port.
  EXPECT_GT(makeLocalPlanner("dwa", s.params)->decide(ctx).command.r, kTol);
  // Rule 14: alter to starboard and pass port to port, across its bow line if need be.
  EXPECT_LT(makeLocalPlanner("dwa-colregs", s.params)->decide(ctx).command.r, -kTol);
  EXPECT_LT(makeLocalPlanner("proposed", s.params)->decide(ctx).command.r, -kTol);
}

TEST(DwaColregs, StarboardCrossingGivesWayToStarboard) {
  const Scenario s = openWater();
  const auto model = makeKinematicModel(s.vessel);
  // From starboard, northbound, meeting our track at (150, 0) at t = 15 s.
  const auto ctx = context(s, *model, ownAt({0, 0}, 0, 10), {40, 0}, {{"TS1", 5, {150, -75}, {0, 5}}});
  for (const char* name : {"dwa-colregs", "proposed"}) {
    const LocalDecision d = makeLocalPlanner(name, s.params)->decide(ctx);
    EXPECT_LT(d.command.r, -kTol) << name;
    EXPECT_NE(d.note.find("give-way TS1"), std::string::npos) << d.note;
  }
}

TEST(DwaColregs, StandOnHoldsCourseAndSpeedWhilePlainDwaTurns) {
  const Scenario s = openWater();
  const auto model = makeKinematicModel(s.vessel);
  // From port, southbound, meeting at (150, 0) at t = 15 s (TCPA 15 s > 12 s: no Rule 17(b)
  // yet); the lookahead lies 30 deg to port, so the heading critic alone would turn to port.
  const auto ctx = context(s, *model, ownAt({0, 0}, 0, 10), {34.6, 20}, {{"TS1", 5, {150, 75}, {0, -5}}});
  EXPECT_GT(makeLocalPlanner("dwa", s.params)->decide(ctx).command.r, kTol);
  for (const char* name : {"dwa-colregs", "proposed"}) {
    const LocalDecision d = makeLocalPlanner(name, s.params)->decide(ctx);
    EXPECT_LE(std::abs(d.command.r), kTol) << name;
    EXPECT_DOUBLE_EQ(d.command.u, 10.0) << name;
    EXPECT_NE(d.note.find("stand-on TS1"), std::string::npos) << d.note;
  }
}

TEST(DwaColregs, StandOnActsWhenRule17bAppliesAndNeverTurnsToPort) {
  const Scenario s = openWater();
  const auto model = makeKinematicModel(s.vessel);
  auto planner = makeLocalPlanner("dwa-colregs", s.params);
  const ColregsThresholds th = colregsThresholds(ColregsParams::from(s.params));
  VesselState own = ownAt({0, 0}, 0, 10);
  const Vec2 ship0{150, 75}, ship_v{0, -5};
  double t_act = -1, min_gap = 1e9;
  bool acted = false;
  for (int k = 0; k < 250; ++k) {
    const double t = 0.1 * k;
    const Vec2 ship = ship0 + ship_v * t;
    min_gap = std::min(min_gap, distance(own.position, ship) - 8.0);
    const auto ctx = context(s, *model, own, own.position + Vec2{40, 0}, {{"TS1", 5, ship, ship_v}}, t);
    const ClosestApproach cpa = closestApproach(ship - own.position, ship_v - VesselModel::groundVelocity(own, {}));
    if (t_act < 0 && rule17bApplies(cpa, distance(ship, own.position), 8.0, th)) t_act = t;
    const LocalDecision d = planner->decide(ctx);
    if (t_act < 0) {
      EXPECT_LE(std::abs(d.command.r), kTol) << "t = " << t << ": " << d.note;
      EXPECT_NEAR(d.command.u, 10.0, 1e-9) << "t = " << t;
    } else if (cpa.tcpa > 0) {
      // Rule 17(c): never to port of the held course for a ship on the port side.
      EXPECT_LE(own.heading, 1e-3) << "t = " << t << ": turned to port for a ship on the port side";
      if (d.command.r < -kTol || d.command.u < 9.9) acted = true;
    }
    own = model->step(own, d.command, {}, 0.1);
  }
  EXPECT_GT(t_act, 0.0);
  EXPECT_TRUE(acted);
  EXPECT_GT(min_gap, 0.0);
}

// ---------------------------------------------------------------- normalisation

std::unique_ptr<DwaPlanner> rawDwa(const ParamValues& p, bool dstar, bool normalise) {
  const CriticSettings defaults{std::nullopt, p};
  std::vector<std::unique_ptr<Critic>> critics;
  critics.push_back(std::make_unique<AdmissibilityCritic>(defaults));
  critics.push_back(std::make_unique<HeadingCritic>(defaults));
  if (dstar)
    critics.push_back(std::make_unique<DStarCritic>(defaults));
  else
    critics.push_back(std::make_unique<DistCritic>(defaults));
  critics.push_back(std::make_unique<VelocityCritic>(defaults));
  return std::make_unique<DwaPlanner>("test", DwaParams::from(p), std::move(critics), DwaOptions{normalise});
}

/// One decision in a world scaled by k: every length and speed times k, times and angles kept.
/// Scene "ship": an island to port and a ship closing from starboard (both critics busy);
/// scene "island": only an island near the edge of the dist cap, where heading and dist pull
/// apart by amounts of different units.
VesselCommand decideScaled(double k, bool dstar, bool normalise, bool ship_scene) {
  Scenario s = openWater();
  s.vessel.speed *= k;
  s.vessel.max_accel *= k;
  s.vessel.radius *= k;
  s.params.set("dwa_dist_cap", DwaParams{}.dwa_dist_cap * k);
  const double iy = ship_scene ? 12 : 66;
  s.setIslands({box(Vec2{40, iy} * k, Vec2{60, iy + 18} * k)}, 1.0);
  const auto model = makeKinematicModel(s.vessel);
  auto p = rawDwa(s.params, dstar, normalise);
  std::vector<ObservedShip> ships;
  if (ship_scene) ships.push_back({"TS1", 5 * k, Vec2{110, -25} * k, Vec2{-6, 2} * k});
  const auto ctx = context(s, *model, ownAt({0, 0}, 0.1, 10 * k, 0.05), Vec2{80, ship_scene ? 0.0 : 30.0} * k, ships);
  return p->decide(ctx).command;
}

TEST(DwaCritics, AreNormalisedSoScalingEveryDistanceLeavesTheChoice) {
  for (bool ship_scene : {true, false})
    for (bool dstar : {false, true}) {
      const VesselCommand a = decideScaled(1, dstar, true, ship_scene), b = decideScaled(10, dstar, true, ship_scene);
      EXPECT_NEAR(a.r, b.r, 1e-12) << (dstar ? "dstar" : "dist") << ship_scene;
      EXPECT_NEAR(a.u * 10, b.u, 1e-9) << (dstar ? "dstar" : "dist") << ship_scene;
    }
  // Without normalisation the same weights pick differently at the two scales (metres of
  // clearance against radians of heading error).
  const VesselCommand a = decideScaled(1, false, false, false), b = decideScaled(10, false, false, false);
  EXPECT_NE(a.r, b.r);
}

// ---------------------------------------------------------------- D* (eqs. 18-19)

Candidate synthetic(double island, std::vector<double> ships) {
  Candidate c;
  c.states = {ownAt({0, 0}, 0, 10), ownAt({60, 0}, 0, 10)};
  c.rollout_dt = 6;
  c.island_clearance = island;
  c.ship_clearance = ships;
  return c;
}

TEST(DwaDStar, KeepsAFastShipFartherAwayThanAnIslandAtEqualClearance) {
  const Scenario s = openWater();
  const auto model = makeKinematicModel(s.vessel);
  const auto ctx = context(s, *model, ownAt({0, 0}, 0, 10), {100, 0}, {{"TS1", 5, {50, -40}, {9, 0}}});
  // A passes the island at 20 m and the ship at 40 m; B the other way round.
  const std::vector<Candidate> cands{synthetic(20, {40}), synthetic(40, {20})};
  DistCritic dist(CriticSettings{1.0, {}});  // the default cap, 60 m
  EXPECT_EQ(dist.score(cands[0]), dist.score(cands[1]));  // plain D: a tie
  DStarCritic dstar(CriticSettings{1.0, {}});  // the default cap, 60 m
  DwaHints hints;
  dstar.prepare(ctx, cands, hints);
  EXPECT_DOUBLE_EQ(dstar.speedFactors()[0], 0.5);  // one moving obstacle: 9 / (9 + 9)
  EXPECT_GT(dstar.score(cands[0]), dstar.score(cands[1]));
  EXPECT_DOUBLE_EQ(dstar.score(cands[0]), 20.0);
  EXPECT_DOUBLE_EQ(dstar.score(cands[1]), 10.0);
}

TEST(DwaDStar, SpeedFactorOfEq19OverTheObstaclesInPlay) {
  const Scenario s = openWater();
  const auto model = makeKinematicModel(s.vessel);
  const auto ctx = context(s, *model, ownAt({0, 0}, 0, 10), {100, 0},
                           {{"slow", 5, {50, 40}, {2, 0}}, {"fast", 5, {50, -40}, {0, 6}}, {"far", 5, {900, 0}, {8, 0}}});
  const std::vector<Candidate> cands{synthetic(1e9, {30, 30, 800}), synthetic(1e9, {50, 20, 800})};
  DStarCritic dstar(CriticSettings{1.0, {}});  // the default cap, 60 m
  DwaHints hints;
  dstar.prepare(ctx, cands, hints);
  EXPECT_DOUBLE_EQ(dstar.speedFactors()[0], 8.0 / 10.0);
  EXPECT_DOUBLE_EQ(dstar.speedFactors()[1], 8.0 / 14.0);
  EXPECT_DOUBLE_EQ(dstar.speedFactors()[2], 0.0);  // beyond the cap from every sample: not in play
  EXPECT_DOUBLE_EQ(dstar.score(cands[0]), 30.0 * 8.0 / 14.0);
}

TEST(DwaDStar, InTheLoopTheSamplePassingTheShipWiderWins) {
  Scenario s = openWater();
  // An island 22 m to port of the track and a fast ship overtaking 22 m to starboard.
  s.setIslands({circlePolygon({60, 30}, 8)}, 1.0);
  const auto model = makeKinematicModel(s.vessel);
  const auto ctx = context(s, *model, ownAt({0, 0}, 0, 10), {60, 0}, {{"TS1", 5, {-10, -30}, {14, 0}}});
  auto dwa = makeLocalPlanner("dwa", s.params);
  auto dstar = makeLocalPlanner("dwa-dstar", s.params);
  const Candidate a = chosen(asDwa(*dwa), dwa->decide(ctx).command);
  const Candidate b = chosen(asDwa(*dstar), dstar->decide(ctx).command);
  EXPECT_GT(b.ship_clearance[0], a.ship_clearance[0]);
  EXPECT_GT(b.cmd.r, a.cmd.r);  // further to port, toward the (static) island
}

// ---------------------------------------------------------------- dead end

TEST(DwaDeadEnd, WidensTheYawSamplesAndSlowsWhenTheWindowIsBlocked) {
  Scenario s = openWater();
  s.setIslands({box({40, -300}, {60, 300})}, 1.0);  // a wall 40 m ahead: no sample of the window clears it
  const auto model = makeKinematicModel(s.vessel);
  auto p = makeLocalPlanner("proposed", s.params);
  const LocalDecision d = p->decide(context(s, *model, ownAt({0, 0}, 0, 10), {100, 0}));
  EXPECT_LT(d.command.u, 10.0);
  EXPECT_NE(d.note.find("dead end"), std::string::npos) << d.note;
  EXPECT_NE(d.note.find("widened"), std::string::npos) << d.note;
  EXPECT_TRUE(asDwa(*p).lastCandidates().front().widened);
}

TEST(DwaDeadEnd, BrakesTowardFreeWaterWhenNothingIsAdmissible) {
  Scenario s = openWater();
  s.setIslands({box({8, -300}, {30, 300})}, 1.0);  // 8 m ahead at 10 m/s: cannot stop or turn
  const auto model = makeKinematicModel(s.vessel);
  for (const char* name : {"dwa", "dwa-colregs", "dwa-dstar", "proposed"}) {
    const LocalDecision d = makeLocalPlanner(name, s.params)->decide(context(s, *model, ownAt({0, 0}, 0.2, 10), {100, 0}));
    EXPECT_TRUE(std::isfinite(d.command.u) && std::isfinite(d.command.r)) << name;
    EXPECT_LT(d.command.u, 10.0) << name;
    EXPECT_NE(d.note.find("dead end"), std::string::npos) << name << ": " << d.note;
    EXPECT_NE(d.note.find("braking"), std::string::npos) << name << ": " << d.note;
    EXPECT_GT(d.command.r, 0.0) << name << ": free water lies to port (heading 0.2 rad, wall along x = 8)";
  }
}

// ---------------------------------------------------------------- registry

TEST(DwaRegistry, NamesTheBuiltInLocalPlanners) {
  const std::vector<std::string> expect{"none", "dwa", "dwa-colregs", "dwa-dstar", "proposed", "vo-colregs"};
  EXPECT_EQ(localPlannerNames(), expect);
  for (const auto& n : expect) EXPECT_EQ(makeLocalPlanner(n, ParamValues{})->name(), n);
  EXPECT_THROW(makeLocalPlanner("dwb", ParamValues{}), InputError);
  EXPECT_EQ(asDwa(*makeLocalPlanner("dwa", ParamValues{})).critics().size(), 4u);
  EXPECT_EQ(asDwa(*makeLocalPlanner("proposed", ParamValues{})).critics().size(), 5u);
}

TEST(DwaRegistry, BadContextIsAClearError) {
  auto p = makeLocalPlanner("dwa", ParamValues{});
  LocalContext ctx;
  EXPECT_THROW(p->decide(ctx), Error);
}


/// A rollout at constant surge speed u and yaw rate r from heading h0, sampled every dt.
Candidate arcRollout(double h0, double r, double seconds, double dt = 1.0) {
  Candidate c;
  c.rollout_dt = dt;
  VesselState s;
  s.heading = h0;
  s.u = 10.0;
  s.r = r;
  for (double t = 0.0; t <= seconds + 1e-9; t += dt) {
    c.states.push_back(s);
    s.position = s.position + Vec2::polar(s.u * dt, s.heading);
    s.heading = wrapAngle(s.heading + r * dt);
  }
  c.end_ground_velocity = Vec2::polar(10.0, c.end().heading);
  return c;
}

// Eq. 16's H counts the turn: a rollout that loops a full circle back to the wanted course is
// 2 pi off, not on course (the wrapped reading tied it with holding course; docs/paper-notes.md).
TEST(HeadingTerm, ALoopIsNotOnCourse) {
  const double north = kPi / 2;
  const Candidate straight = arcRollout(north, 0.0, 40.0);
  const Candidate loop = arcRollout(north, kTwoPi / 40.0, 40.0);  // one full turn in 40 s
  EXPECT_NEAR(wrapAngle(loop.end().heading - north), 0.0, 1e-9);  // ends where it began
  EXPECT_NEAR(endCourseErrorAlongTheTurn(straight, straight.end().heading, north), 0.0, 1e-12);
  EXPECT_NEAR(endCourseErrorAlongTheTurn(loop, loop.end().heading, north), kTwoPi, 1e-9);
  // Within half a turn both readings agree: 30 degrees to port of a wanted north-east.
  const Candidate port = arcRollout(north, (kPi / 6) / 10.0, 10.0);
  const double wanted = kPi / 4;
  EXPECT_NEAR(endCourseErrorAlongTheTurn(port, port.end().heading, wanted), angleDiff(port.end().heading, wanted), 1e-9);
  // A wanted course abaft the beam: turning round either way reaches it (170 deg to port is the
  // short way; 190 deg to starboard, the other way, counts as well).
  const double astern = north + 170.0 * kPi / 180.0;
  const Candidate round_to_starboard = arcRollout(north, -(190.0 * kPi / 180.0) / 40.0, 40.0);
  EXPECT_NEAR(endCourseErrorAlongTheTurn(round_to_starboard, round_to_starboard.end().heading, astern), 0.0, 1e-9);
  // Ahead of the beam only the short way: 300 deg to starboard for a course 60 deg to port is off.
  const Candidate long_way = arcRollout(north, -(300.0 * kPi / 180.0) / 40.0, 40.0);
  EXPECT_NEAR(std::abs(endCourseErrorAlongTheTurn(long_way, long_way.end().heading, north + kPi / 3)), kTwoPi, 1e-9);
}

}  // namespace
}  // namespace usvplan
