// COLREGs: the classifier at and around each threshold, the latch, the judge of finished
// encounters, and the encounter suite (scenarios/encounters) sailed closed-loop by dwa-colregs
// and proposed, each encounter judged compliant.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>

#include "test_support.hpp"
#include "usvplan/data/scenario_loader.hpp"
#include "usvplan/local/colregs.hpp"
#include "usvplan/local/planner.hpp"
#include "usvplan/sim/colregs_judge.hpp"
#include "usvplan/vessel/model.hpp"

namespace usvplan {
namespace {

/// The planner's COLREGs thresholds at their defaults.
const ColregsThresholds kRules = colregsThresholds(ColregsParams{});

constexpr double kDeg = kPi / 180.0;

// ---------------------------------------------------------------- classifier, table-driven

struct GeometryCase {
  const char* label;
  Vec2 own_velocity;
  double bearing_deg;  ///< other ship's bearing from our bow (own heading is 0 = east)
  double range;
  double course_deg;   ///< other ship's course
  double speed;
  EncounterType expect;
  EncounterType expect_sector;
};

EncounterAssessment classify(const GeometryCase& g) {
  const Vec2 other = Vec2::polar(g.range, g.bearing_deg * kDeg);
  return classifyEncounter({0, 0}, 0.0, g.own_velocity, other, Vec2::polar(g.speed, g.course_deg * kDeg),
                           kRules);
}

using T = EncounterType;
const Vec2 kOwn{10, 0};
const GeometryCase kCases[] = {
    // Rule 14 head-on: within +-15 deg of dead ahead and of the reciprocal course.
    {"dead ahead, reciprocal", kOwn, 0, 150, 180, 5, T::HeadOn, T::HeadOn},
    {"14 deg to port, reciprocal", kOwn, 14, 100, 180, 5, T::HeadOn, T::HeadOn},
    {"16 deg to port, reciprocal: in doubt, head-on (14(c))", kOwn, 16, 100, 180, 5, T::HeadOn, T::HeadOn},
    {"29 deg to starboard, reciprocal", kOwn, -29, 70, 180, 5, T::HeadOn, T::HeadOn},
    {"31 deg to port, reciprocal", kOwn, 31, 70, 180, 5, T::CrossingStandOn, T::CrossingStandOn},
    {"31 deg to starboard, reciprocal", kOwn, -31, 70, 180, 5, T::CrossingGiveWay, T::CrossingGiveWay},
    {"16 deg to starboard, course 16 deg off reciprocal", kOwn, -16, 100, 164, 5, T::CrossingGiveWay,
     T::CrossingGiveWay},
    {"ahead, course 14 deg off reciprocal", kOwn, -1, 100, 166, 5, T::HeadOn, T::HeadOn},
    {"ahead, course 16 deg off reciprocal", kOwn, -1, 100, 164, 5, T::CrossingGiveWay, T::CrossingGiveWay},
    // Rule 15 crossing: sides up to 112.5 deg from dead ahead; beyond, the ship overtakes us.
    {"110 deg to starboard, closing", kOwn, -110, 100, 35.0, 16.4, T::CrossingGiveWay, T::CrossingGiveWay},
    {"115 deg to starboard, closing", kOwn, -115, 100, 32.5, 16.8, T::Overtaken, T::Overtaken},
    {"110 deg to port, closing", kOwn, 110, 100, -35.0, 16.4, T::CrossingStandOn, T::CrossingStandOn},
    {"115 deg to port, closing", kOwn, 115, 100, -32.5, 16.8, T::Overtaken, T::Overtaken},
    // Rule 13 overtaking: we are more than 22.5 deg abaft its beam (its astern sector, 67.5 deg half-width).
    {"slow ship ahead, same course", kOwn, 0, 100, 0, 3, T::Overtaking, T::Overtaking},
    {"slow ship ahead, we 113 deg off its bow", kOwn, -2, 100, 65, 3, T::Overtaking, T::Overtaking},
    {"slow ship ahead, we 108 deg off its bow", kOwn, -2, 100, 70, 3, T::CrossingGiveWay, T::CrossingGiveWay},
    {"fast ship astern, same course", kOwn, 180, 100, 0, 15, T::Overtaken, T::Overtaken},
    // Rule 7 risk: DCPA < 40 m, 0 < TCPA < 60 s, range <= 200 m.
    {"DCPA 39 m", kOwn, std::atan2(39, 180) / kDeg, std::hypot(180, 39), 180, 5, T::HeadOn, T::HeadOn},
    {"DCPA 41 m", kOwn, std::atan2(41, 180) / kDeg, std::hypot(180, 41), 180, 5, T::None, T::HeadOn},
    {"TCPA 59 s", {1, 0}, 0, 118, 180, 1, T::HeadOn, T::HeadOn},
    {"TCPA 61 s", {1, 0}, 0, 122, 180, 1, T::None, T::HeadOn},
    {"range 199 m", kOwn, 0, 199, 180, 5, T::HeadOn, T::HeadOn},
    {"range 201 m", kOwn, 0, 201, 180, 5, T::None, T::HeadOn},
    {"already past (TCPA < 0)", kOwn, 180, 50, 180, 5, T::None, T::Overtaking},
    {"not under way (0.1 m/s)", kOwn, 0, 100, 180, 0.1, T::None, T::None},
};

TEST(ColregsClassifier, LabelsEachTypeAtAndAroundItsThresholds) {
  for (const GeometryCase& g : kCases) {
    const EncounterAssessment a = classify(g);
    EXPECT_EQ(encounterTypeName(a.type), std::string(encounterTypeName(g.expect))) << g.label;
    EXPECT_EQ(encounterTypeName(a.sector_type), std::string(encounterTypeName(g.expect_sector))) << g.label;
  }
}

TEST(ColregsClassifier, BearingsAreCounterClockwisePortPositive) {
  // Own ship heading north (pi/2); a westbound ship to the north-east is on our starboard bow.
  const EncounterAssessment a = classifyEncounter({0, 0}, kPi / 2, {0, 10}, {100, 100}, {-10, 0}, kRules);
  EXPECT_NEAR(a.geometry.relative_bearing, -kPi / 4, 1e-12);
  EXPECT_NEAR(a.geometry.course_difference, kPi / 2, 1e-12);
  EXPECT_NEAR(a.geometry.cpa.tcpa, 10.0, 1e-9);
  EXPECT_NEAR(a.geometry.cpa.dcpa, 0.0, 1e-9);
  EXPECT_EQ(a.type, EncounterType::CrossingGiveWay);
  // The mirror image (a ship to the north-west, eastbound) is on our port bow: we stand on.
  EXPECT_EQ(classifyEncounter({0, 0}, kPi / 2, {0, 10}, {-100, 100}, {10, 0}, kRules).type,
            EncounterType::CrossingStandOn);
}

TEST(ColregsClassifier, ClosestApproachOfStraightMotion) {
  const ClosestApproach c = closestApproach({100, 30}, {-10, 0});
  EXPECT_DOUBLE_EQ(c.tcpa, 10.0);
  EXPECT_DOUBLE_EQ(c.dcpa, 30.0);
  const ClosestApproach still = closestApproach({3, 4}, {0, 0});
  EXPECT_DOUBLE_EQ(still.tcpa, 0.0);
  EXPECT_DOUBLE_EQ(still.dcpa, 5.0);
}

TEST(ColregsClassifier, ThresholdsComeFromParams) {
  ColregsParams p;
  p.colregs_dcpa_safe = 50;
  p.headon_sector = 0.3;
  const ColregsThresholds th = colregsThresholds(p);
  EXPECT_EQ(th.dcpa_safe, 50);
  EXPECT_EQ(th.headon_sector, 0.3);
  EXPECT_NEAR(th.sideSector(), 112.5 * kDeg, 1e-4);
  // DCPA 45 m is a risk once dcpa_safe is 50 m.
  const Vec2 other{180, 45};
  EXPECT_EQ(classifyEncounter({0, 0}, 0, kOwn, other, {-5, 0}, kRules).type, EncounterType::None);
  EXPECT_EQ(classifyEncounter({0, 0}, 0, kOwn, other, {-5, 0}, th).type, EncounterType::HeadOn);
}

// ---------------------------------------------------------------- latch

TEST(ColregsLatch, HoldsTheTypeWhileTheGeometryWobbles) {
  EncounterLatch latch(kRules);
  const Vec2 own_v{10, 0};
  // t = 0: dead ahead on a reciprocal course.
  EXPECT_EQ(latch.update("TS1", 0.0, {0, 0}, 0.0, 10, own_v, {150, 0}, {-5, 0}, 8).type, EncounterType::HeadOn);
  // t = 1: the bearing wobbles to 35 deg to port: on its own that geometry is a port crossing...
  const Vec2 wobble = Vec2::polar(60, 35 * kDeg);
  ASSERT_EQ(classifyEncounter({0, 0}, 0.0, own_v, wobble, {-5, 0}, kRules).type, EncounterType::CrossingStandOn);
  // ... but the latched type stays head-on.
  EXPECT_EQ(latch.update("TS1", 1.0, {0, 0}, 0.0, 10, own_v, wobble, {-5, 0}, 8).type, EncounterType::HeadOn);
  EXPECT_EQ(latch.update("TS1", 2.0, {0, 0}, 0.0, 10, own_v, Vec2::polar(60, -35 * kDeg), {-5, 0}, 8).type,
            EncounterType::HeadOn);
  EXPECT_EQ(latch.find("TS1")->t_latched, 0.0);
  // Passed (TCPA < 0, range opening): released.
  EXPECT_EQ(latch.update("TS1", 3.0, {0, 0}, 0.0, 10, own_v, {-30, 40}, {-5, 0}, 8).type, EncounterType::None);
  // A new risk latches afresh, with the new geometry's type.
  EXPECT_EQ(latch.update("TS1", 4.0, {0, 0}, 0.0, 10, own_v, wobble, {-5, 0}, 8).type, EncounterType::CrossingStandOn);
  // Out of range releases too.
  EXPECT_EQ(latch.update("TS1", 5.0, {0, 0}, 0.0, 10, own_v, {250, 0}, {-5, 0}, 8).type, EncounterType::None);
}

TEST(ColregsLatch, StandOnActsOnlyWhenRule17bApplies) {
  EncounterLatch latch(kRules);
  const Vec2 own_v{10, 0};
  // A ship from port on a collision course, meeting at (150, 0) at t = 15 s: TCPA 15 s > 12 s.
  const LatchedEncounter& e0 = latch.update("TS1", 0.0, {0, 0}, 0.0, 10, own_v, {150, 75}, {0, -5}, 8);
  EXPECT_EQ(e0.type, EncounterType::CrossingStandOn);
  EXPECT_FALSE(e0.acting);
  EXPECT_EQ(e0.held_heading, 0.0);
  EXPECT_EQ(e0.held_speed, 10.0);
  // t = 4 s: TCPA 11 s, DCPA 0: the give-way ship alone can no longer avoid us.
  const LatchedEncounter& e1 = latch.update("TS1", 4.0, {40, 0}, 0.0, 10, own_v, {150, 55}, {0, -5}, 8);
  EXPECT_TRUE(e1.acting);
  // The same TCPA with a DCPA wider than radii + margin (18 m) does not trigger it.
  EncounterLatch wide(kRules);
  wide.update("TS1", 0.0, {0, 0}, 0.0, 10, own_v, {150, 75 + 25}, {0, -5}, 8);
  EXPECT_FALSE(wide.update("TS1", 4.0, {40, 0}, 0.0, 10, own_v, {150, 55 + 25}, {0, -5}, 8).acting);
}

// ---------------------------------------------------------------- judge

/// Own ship at 10 m/s from (-200, 0) heading east, turning at `turn` rad/s over [t_on, t_off),
/// then straight; the other ship in straight motion. Samples every 0.5 s for 40 s.
std::vector<EncounterSample> encounter(double turn, double t_on, double t_off, Vec2 other0, Vec2 other_v,
                                       double u_change_at = 1e9) {
  std::vector<EncounterSample> s;
  Vec2 p{-200, 0};
  double h = 0.0, u = 10.0;
  const double dt = 0.5;
  for (int k = 0; k <= 80; ++k) {
    const double t = k * dt;
    s.push_back({t, p, h, u, other0 + other_v * t, other_v});
    if (t >= u_change_at) u = 6.0;
    const double r = (t >= t_on && t < t_off) ? turn : 0.0;
    h += r * dt;
    p += Vec2::polar(u, h) * dt;
  }
  return s;
}

TEST(ColregsJudge, HeadOnPassedPortToPortAfterAStarboardTurnComplies) {
  const JudgeParams th;
  // Head-on: the other from (100, 0) westbound (risk from t = 6.7 s); we turn 30 deg to starboard at t = 8 s.
  const auto ok = encounter(-0.1, 8.0, 13.24, {100, 0}, {-5, 0});
  const ComplianceVerdict v = judgeEncounter(ok, 3, 5, th);
  EXPECT_EQ(v.type, "head-on");
  EXPECT_TRUE(v.compliant) << v.reason;
  EXPECT_EQ(v.side, "port");
  EXPECT_GE(v.cpa, th.judge_min_passing_distance);
  // The mirror image: a turn to port, passing starboard to starboard.
  const ComplianceVerdict bad = judgeEncounter(encounter(0.1, 8.0, 13.24, {100, 0}, {-5, 0}), 3, 5, th);
  EXPECT_EQ(bad.type, "head-on");
  EXPECT_FALSE(bad.compliant);
  EXPECT_NE(bad.reason.find("turned to port"), std::string::npos) << bad.reason;
  EXPECT_NE(bad.reason.find("port to port"), std::string::npos) << bad.reason;
}

TEST(ColregsJudge, GiveWayThatCrossesAheadDoesNotComply) {
  const JudgeParams th;
  // A ship from starboard, northbound, crossing our track at x = -50 at t = 18 s; we hold
  // course and speed and cross its track 15 m ahead of its bow at t = 15 s.
  const ComplianceVerdict v = judgeEncounter(encounter(0.0, 0, 0, {-50, -90}, {0, 5}), 3, 5, th);
  EXPECT_EQ(v.type, "crossing-give-way");
  EXPECT_FALSE(v.compliant);
  EXPECT_NE(v.reason.find("crossed ahead"), std::string::npos) << v.reason;
  EXPECT_NE(v.reason.find("no apparent starboard turn"), std::string::npos) << v.reason;
  // Turning 60 deg to starboard early and passing astern complies.
  const ComplianceVerdict ok = judgeEncounter(encounter(-0.2, 0.5, 5.74, {-50, -90}, {0, 5}), 3, 5, th);
  EXPECT_EQ(ok.type, "crossing-give-way");
  EXPECT_TRUE(ok.compliant) << ok.reason;
}

TEST(ColregsJudge, StandOnMustKeepCourseAndSpeedUntilRule17b) {
  const JudgeParams th;
  // A ship from port that will pass astern of us (DCPA 31 m): no Rule 17(b). Holding on complies...
  const Vec2 other0{-50, 110}, other_v{0, -5};
  const ComplianceVerdict ok = judgeEncounter(encounter(0.0, 0, 0, other0, other_v), 3, 5, th);
  EXPECT_EQ(ok.type, "crossing-stand-on");
  EXPECT_TRUE(ok.compliant) << ok.reason;
  // ... an early 20 deg turn does not, nor does slowing down.
  const ComplianceVerdict turned = judgeEncounter(encounter(-0.1, 1.0, 4.5, other0, other_v), 3, 5, th);
  EXPECT_FALSE(turned.compliant);
  EXPECT_NE(turned.reason.find("keep course"), std::string::npos) << turned.reason;
  const ComplianceVerdict slowed = judgeEncounter(encounter(0.0, 0, 0, other0, other_v, 2.0), 3, 5, th);
  EXPECT_FALSE(slowed.compliant);
  EXPECT_NE(slowed.reason.find("keep speed"), std::string::npos) << slowed.reason;
}

TEST(ColregsJudge, ARoundTurnToStarboardIsNoPortTurn) {
  const JudgeParams th;
  // A fast ship from port on a collision course (15 m/s, meeting at the origin at t = 20 s):
  // stand-on, Rule 17(b) from TCPA 12 s. At t = 9 s a round turn to starboard of 275 deg, still
  // closing on the ship as its heading passes 180 deg off the latched one, where a wrapped
  // reading called it "turned to port by 179.5 deg" (as random encounter 305 of seed 1 was).
  const Vec2 other0{0, 300}, other_v{0, -15};
  const ComplianceVerdict round = judgeEncounter(encounter(-0.3, 9.0, 25.0, other0, other_v), 3, 5, th);
  EXPECT_EQ(round.type, "crossing-stand-on");
  EXPECT_LE(round.t_rule17b, 9.0);  // (NaN when Rule 17(b) never applied: fails too)
  EXPECT_EQ(round.reason.find("port"), std::string::npos) << round.reason;
  // The same ship, and a 90 deg turn to port under Rule 17(b): Rule 17(c) is broken.
  const ComplianceVerdict port = judgeEncounter(encounter(0.3, 9.0, 14.2, other0, other_v), 3, 5, th);
  EXPECT_NE(port.reason.find("turned to port"), std::string::npos) << port.reason;
}

TEST(ColregsJudge, NoRiskIsNoEncounter) {
  const ComplianceVerdict v =
      judgeEncounter(encounter(0.0, 0, 0, {0, 150}, {5, 0}), 3, 5, JudgeParams{});
  EXPECT_EQ(v.type, "none");
  EXPECT_TRUE(v.compliant);
}

// ---------------------------------------------------------------- the encounter suite

std::filesystem::path encounterFile(const std::string& name) {
  return std::filesystem::path(USVPLAN_SOURCE_DIR) / "scenarios" / "encounters" / (name + ".yaml");
}

/// The expected type of each ship (in file order) for own ship holding its start course.
const std::map<std::string, std::vector<EncounterType>> kSuite = {
    {"headon", {T::HeadOn}},
    {"headon-offset-port", {T::HeadOn}},
    {"headon-offset-starboard", {T::HeadOn}},
    {"headon-fast", {T::HeadOn}},
    {"crossing-giveway", {T::CrossingGiveWay}},
    {"crossing-giveway-oblique", {T::CrossingGiveWay}},
    {"crossing-giveway-fine", {T::CrossingGiveWay}},
    {"crossing-standon", {T::CrossingStandOn}},
    {"crossing-standon-oblique", {T::CrossingStandOn}},
    {"overtaking", {T::Overtaking}},
    {"overtaking-oblique", {T::Overtaking}},
    {"overtaken", {T::Overtaken}},
    {"two-ships-headon-giveway", {T::HeadOn, T::CrossingGiveWay}},
    {"two-ships-standon-giveway", {T::CrossingStandOn, T::CrossingGiveWay}},
    {"two-ships-simultaneous", {T::HeadOn, T::CrossingGiveWay}},
    {"three-ships-scene2", {T::CrossingStandOn, T::HeadOn, T::CrossingGiveWay}},
    {"three-ships-mixed", {T::Overtaking, T::CrossingStandOn, T::CrossingGiveWay}},
};

TEST(ColregsEncounterSuite, EveryFileIsInTheTableAndHasTheTypesItSays) {
  const auto dir = encounterFile("x").parent_path();
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    const std::string name = entry.path().stem().string();
    ASSERT_TRUE(kSuite.count(name)) << name << " is not in the test's table";
    const Scenario s = loadScenario(entry.path());
    const auto& expect = kSuite.at(name);
    ASSERT_EQ(s.ships.size(), expect.size()) << name;
    const Vec2 own_v = Vec2::polar(s.vessel.speed, s.start.heading);
    for (std::size_t i = 0; i < s.ships.size(); ++i) {
      // First classification with a risk of collision while we hold the start course.
      EncounterType first = EncounterType::None;
      for (double t = 0; t < 90 && first == EncounterType::None; t += 0.1) {
        const ShipState st = s.ships[i].at(t);
        first = classifyEncounter(s.start.position + own_v * t, s.start.heading, own_v, st.position, st.velocity,
                                  colregsThresholds(ColregsParams::from(s.params)))
                    .type;
      }
      EXPECT_EQ(encounterTypeName(first), std::string(encounterTypeName(expect[i]))) << name << " " << s.ships[i].name;
    }
  }
  EXPECT_EQ(files, kSuite.size());
}

struct Voyage {
  bool reached{false};
  double min_gap{1e9};
  std::vector<std::vector<EncounterSample>> per_ship;
  double t_end{0};
};

/// A minimal closed loop: straight global path start -> goal, lookahead 40 m along it, the
/// kinematic model at 10 Hz, ships on their tracks.
Voyage sail(const Scenario& s, LocalPlanner& planner, double t_max) {
  const auto model = makeKinematicModel(s.vessel);
  const std::vector<Vec2> path{s.start.position, s.goal.position};
  const Vec2 dir = (s.goal.position - s.start.position).normalized();
  const double length = distance(s.start.position, s.goal.position);
  VesselState own;
  own.position = s.start.position;
  own.heading = s.start.heading;
  own.u = s.vessel.speed;
  Voyage out;
  out.per_ship.resize(s.ships.size());
  const double dt = 0.1;
  for (int k = 0; k * dt < t_max; ++k) {
    const double t = k * dt;
    LocalContext ctx;
    ctx.scenario = &s;
    ctx.model = model.get();
    ctx.t = t;
    ctx.own = own;
    for (const Ship& ship : s.ships) {
      const ShipState st = ship.at(t);
      ctx.ships.push_back({ship.name, ship.radius, st.position, st.velocity});
      out.min_gap = std::min(out.min_gap, distance(st.position, own.position) - ship.radius - s.vessel.radius);
    }
    ctx.global_path = &path;
    ctx.path_index = 1;
    const double along = std::clamp((own.position - s.start.position).dot(dir), 0.0, length);
    ctx.lookahead = s.start.position + dir * std::min(length, along + test_support::param(s.params, "lookahead"));
    ctx.goal = s.goal.position;
    ctx.dt = dt;
    const LocalDecision d = planner.decide(ctx);
    for (std::size_t i = 0; i < s.ships.size(); ++i)
      out.per_ship[i].push_back({t, own.position, own.heading, own.u, ctx.ships[i].position, ctx.ships[i].velocity});
    own = model->step(own, d.command, s.current->at(own.position, t), dt);
    out.t_end = t;
    if (distance(own.position, s.goal.position) <= s.goal.tolerance) {
      out.reached = true;
      break;
    }
  }
  return out;
}

TEST(ColregsEncounterSuite, ColregsPlannersComplyInEveryEncounter) {
  for (const std::string planner_name : {"dwa-colregs", "proposed"}) {
    for (const auto& [name, types] : kSuite) {
      const Scenario s = loadScenario(encounterFile(name));
      auto planner = makeLocalPlanner(planner_name, s.params);
      const Voyage v = sail(s, *planner, 160);
      EXPECT_TRUE(v.reached) << planner_name << " " << name << " stopped at t = " << v.t_end;
      EXPECT_GT(v.min_gap, 0.0) << planner_name << " " << name << ": collision";
      std::vector<double> radii;
      for (const Ship& ship : s.ships) radii.push_back(ship.radius);
      const auto verdicts = judgeEncounters(v.per_ship, s.vessel.radius, radii, JudgeParams::from(s.params));
      for (std::size_t i = 0; i < s.ships.size(); ++i) {
        const ComplianceVerdict& verdict = verdicts[i];
        EXPECT_TRUE(verdict.compliant) << planner_name << " " << name << " " << s.ships[i].name << " (" << verdict.type
                                       << "): " << verdict.reason << " [CPA " << verdict.cpa << " m]";
      }
    }
  }
}

}  // namespace
}  // namespace usvplan
