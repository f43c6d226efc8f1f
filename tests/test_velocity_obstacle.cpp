// The velocity-obstacle peer `vo-colregs` (src/local/velocity_obstacle.cpp; docs/local-planners.md,
// "A peer: velocity obstacles"): head-on passed port to port after a starboard turn, a crossing
// from starboard passed astern, stand-on keeping course and speed, a ship that is no threat left
// to the path follower's command, both vessel models, determinism, and the registry.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "sim_support.hpp"
#include "test_support.hpp"
#include "usvplan/data/scenario_loader.hpp"
#include "usvplan/local/planner.hpp"
#include "usvplan/local/vo_params.hpp"
#include "usvplan/sim/parameter_catalog.hpp"
#include "usvplan/vessel/model.hpp"

namespace usvplan {
namespace {

constexpr double kNorth = kPi / 2;

Scenario imazu(int n) {
  const std::string name = (n < 10 ? "imazu-0" : "imazu-") + std::to_string(n) + ".yaml";
  return loadScenario(std::filesystem::path(USVPLAN_SOURCE_DIR) / "scenarios" / "imazu" / name);
}

/// The benchmark's run: A* on the empty map is the straight line start -> goal.
SimResult sail(const Scenario& s) {
  return test_support::simulate({.scenario = &s, .global_planner = "astar", .local_planner = "vo-colregs"});
}

const EncounterRecord& record(const SimResult& r, const std::string& ship) {
  const auto it = std::find_if(r.encounters.begin(), r.encounters.end(),
                               [&](const EncounterRecord& e) { return e.ship == ship; });
  EXPECT_NE(it, r.encounters.end()) << ship;
  return *it;
}

/// Largest heading change to starboard (> 0) and to port (> 0) from north before time t_end.
struct Turns {
  double starboard{0}, port{0};
};
Turns turnsBefore(const SimResult& r, double t_end) {
  Turns out;
  for (const TrajectorySample& k : r.trajectory) {
    if (k.t > t_end) break;
    const double d = angleDiff(k.heading, kNorth);
    out.starboard = std::max(out.starboard, -d);
    out.port = std::max(out.port, d);
  }
  return out;
}

TEST(VoColregs, HeadOnTurnsToStarboardAndPassesPortToPort) {
  // Imazu 1: a ship dead ahead on the reciprocal course, both at 10 m/s, meeting at t = 100 s.
  const Scenario s = imazu(1);
  const SimResult r = sail(s);
  EXPECT_TRUE(r.reached_goal) << r.message;
  EXPECT_EQ(r.collisions, 0);
  const EncounterRecord& e = record(r, "TS1");
  EXPECT_EQ(e.side, "port");
  EXPECT_GT(e.bearing, 0.0) << "the ship passed on our port side";
  EXPECT_GE(e.cpa, s.vessel.radius + s.ships[0].radius + VoParams{}.vo_safety_margin - 2.0);
  // Before the CPA a turn to starboard, and none to port past the judge's 10 deg (the turn back
  // to the path begins as the ship comes abeam, a fraction of a second before the CPA).
  const Turns turns = turnsBefore(r, e.t_cpa);
  EXPECT_GT(turns.starboard, 5.0 * kPi / 180) << "no starboard turn";
  EXPECT_LT(turns.port, 10.0 * kPi / 180) << "turned to port";
}

TEST(VoColregs, HeadOnJustToStarboardIsPassedPortToPortWherePlainVoPassesStarboardToStarboard) {
  // The ship's track 15 m to our starboard: the cheapest way out of its VO is to port, which the
  // COLREGs sector forbids. With no ship classified (vo_colregs_range 0) the plain VO takes it.
  const std::filesystem::path file =
      std::filesystem::path(USVPLAN_SOURCE_DIR) / "scenarios" / "encounters" / "headon-offset-starboard.yaml";
  Scenario s = loadScenario(file);
  const SimResult colregs = sail(s);
  EXPECT_EQ(colregs.collisions, 0);
  EXPECT_EQ(record(colregs, "TS1").side, "port");
  s.params.set("vo_colregs_range", 0);
  const SimResult plain = sail(s);
  EXPECT_EQ(plain.collisions, 0);
  EXPECT_EQ(record(plain, "TS1").side, "starboard");
}

TEST(VoColregs, CrossingGiveWayPassesAsternAndNeverCrossesAhead) {
  // Imazu 2: a ship on our starboard bow (45 deg) heading west along y = 0, on a collision course.
  const Scenario s = imazu(2);
  const SimResult r = sail(s);
  EXPECT_TRUE(r.reached_goal) << r.message;
  EXPECT_EQ(r.collisions, 0);
  const Ship& ship = s.ships[0];
  // Where we cross its track (y = 0) it must already be past, to the west of us: astern of it.
  bool crossed = false;
  for (std::size_t k = 1; k < r.trajectory.size(); ++k) {
    const TrajectorySample &a = r.trajectory[k - 1], &b = r.trajectory[k];
    if ((a.y < 0.0) == (b.y < 0.0)) continue;
    crossed = true;
    const double f = a.y / (a.y - b.y);
    const double t = a.t + f * (b.t - a.t), x = a.x + f * (b.x - a.x);
    EXPECT_LT(ship.at(t).position.x, x) << "crossed its track ahead of its bow at t = " << t;
  }
  EXPECT_TRUE(crossed);
  const EncounterRecord& e = record(r, "TS1");
  EXPECT_GT(e.bearing, 0.0) << "it must pass on our port side";
  EXPECT_GT(turnsBefore(r, e.t_cpa).starboard, 5.0 * kPi / 180);
  // No turn to port (past the judge's 10 deg) until it has crossed ahead of us to our west.
  for (const TrajectorySample& k : r.trajectory) {
    if (ship.at(k.t).position.x > k.x) {
      EXPECT_LT(angleDiff(k.heading, kNorth), 10.0 * kPi / 180) << "t = " << k.t;
    }
  }
}

TEST(VoColregs, StandOnKeepsCourseAndSpeedUntilRule17b) {
  // Imazu 4: a ship from our port side (course 045): it must give way; we keep course and speed
  // while it does not need our action. Every sample until 17(b) heads north at full speed.
  const Scenario s = imazu(4);
  const SimResult r = sail(s);
  EXPECT_EQ(r.collisions, 0);
  const auto acted = std::find_if(r.events.begin(), r.events.end(), [](const SimEvent& e) {
    return e.what.find("Rule 17(b)") != std::string::npos;
  });
  const double t_act = acted == r.events.end() ? 1e9 : acted->t;
  bool stood_on = false;
  for (const SimEvent& e : r.events) stood_on |= e.what.find("stand-on TS1") != std::string::npos;
  EXPECT_TRUE(stood_on);
  for (const TrajectorySample& k : r.trajectory) {
    if (k.t >= t_act) break;
    EXPECT_NEAR(angleDiff(k.heading, kNorth), 0.0, 1e-6) << "t = " << k.t;
    EXPECT_NEAR(k.u, s.vessel.speed, 1e-6) << "t = " << k.t;
  }
}

VesselState ownAt(Vec2 p, double heading, double u) {
  VesselState s;
  s.position = p;
  s.heading = heading;
  s.u = u;
  return s;
}

LocalContext context(const Scenario& s, const VesselModel& m, VesselState own, Vec2 lookahead,
                     std::vector<ObservedShip> ships) {
  LocalContext c;
  c.scenario = &s;
  c.model = &m;
  c.own = own;
  c.ships = std::move(ships);
  c.lookahead = lookahead;
  c.goal = lookahead;
  return c;
}

TEST(VoColregs, FollowsThePathWhenNoShipIsAThreat) {
  // With a cross current the path follower crabs; vo-colregs prefers the same velocity and, with
  // nothing in the way, commands exactly what the path follower does.
  Scenario s;
  s.bounds = {{-2000, -2000}, {2000, 2000}};
  s.current = std::make_shared<UniformField>(Vec2{0.0, 1.2});
  const auto model = makeKinematicModel(s.vessel);
  auto follower = makeLocalPlanner("none", s.params);
  auto vo = makeLocalPlanner("vo-colregs", s.params);
  const VesselState own = ownAt({0, 0}, 0.1, 10);
  // A ship 300 m to port on a parallel course, and one astern running away: neither can meet us.
  const std::vector<ObservedShip> harmless{{"TS1", 5, {0, 300}, {10, 0}}, {"TS2", 5, {-400, 0}, {-5, 0}}};
  for (int step = 0; step < 3; ++step) {  // and again, with the previous choice remembered
    const LocalContext ctx = context(s, *model, own, {40, 0}, harmless);
    const LocalDecision a = follower->decide(ctx), b = vo->decide(ctx);
    EXPECT_DOUBLE_EQ(b.command.u, a.command.u);
    EXPECT_NEAR(b.command.r, a.command.r, 1e-12);
    EXPECT_EQ(b.note, "");
  }
  // The same situation with a ship 300 m ahead coming at us: now the command differs (starboard).
  auto vo2 = makeLocalPlanner("vo-colregs", s.params);
  const LocalContext ctx = context(s, *model, own, {40, 0}, {{"TS1", 5, {300, 0}, {-10, 0}}});
  const LocalDecision a = follower->decide(ctx), b = vo2->decide(ctx);
  EXPECT_LT(b.command.r, a.command.r - 0.05);
  EXPECT_EQ(b.note, "head-on TS1");
}

TEST(VoColregs, TurnsAwayFromAnInflatedIslandWithinItsHorizonOnly) {
  // An island across the track 60 m ahead: 6 s at 10 m/s, inside the 20 s island horizon.
  Scenario s;
  s.bounds = {{-2000, -2000}, {2000, 2000}};
  s.current = std::make_shared<UniformField>(Vec2{});
  const auto model = makeKinematicModel(s.vessel);
  auto island = [&](double x0) {
    const Polygon box{{x0, -30}, {x0 + 100, -30}, {x0 + 100, 30}, {x0, 30}};
    s.islands = ObstacleMap({box});
    s.inflated_islands = s.islands;
  };
  island(60);
  auto vo = makeLocalPlanner("vo-colregs", s.params);
  const LocalDecision near = vo->decide(context(s, *model, ownAt({0, 0}, 0, 10), {40, 0}, {}));
  EXPECT_GT(std::abs(near.command.r), 0.1) << "held on toward the island";
  island(300);  // 30 s away: beyond the horizon, the path is followed
  auto vo2 = makeLocalPlanner("vo-colregs", s.params);
  const LocalDecision far = vo2->decide(context(s, *model, ownAt({0, 0}, 0, 10), {40, 0}, {}));
  EXPECT_DOUBLE_EQ(far.command.r, 0.0);
  EXPECT_DOUBLE_EQ(far.command.u, 10.0);
}

TEST(VoColregs, WorksWithTheThreeDofModel) {
  Scenario s = imazu(1);
  s.vessel.model.enabled = true;
  const SimResult r = sail(s);
  EXPECT_EQ(r.vessel_model, "3dof");
  EXPECT_TRUE(r.reached_goal) << r.message;
  EXPECT_EQ(r.collisions, 0);
  EXPECT_EQ(record(r, "TS1").side, "port");
}

TEST(VoColregs, TwoRunsGiveTheSameOutput) {
  const Scenario s = imazu(12);  // three ships: head-on and two crossing from starboard
  const SimResult a = sail(s), b = sail(s);
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (std::size_t k = 0; k < a.trajectory.size(); ++k) {
    const TrajectorySample &p = a.trajectory[k], &q = b.trajectory[k];
    ASSERT_TRUE(p.x == q.x && p.y == q.y && p.heading == q.heading && p.u == q.u && p.r == q.r) << "sample " << k;
  }
  ASSERT_EQ(a.events.size(), b.events.size());
  for (std::size_t k = 0; k < a.events.size(); ++k) EXPECT_EQ(a.events[k].what, b.events[k].what);
  bool gave_way = false;
  for (const SimEvent& e : a.events) gave_way |= e.what.find("give-way") != std::string::npos;
  EXPECT_TRUE(gave_way) << "the run must have met its ships";
}

TEST(VoColregs, IsRegisteredWithItsParameters) {
  const auto names = localPlannerNames();
  EXPECT_NE(std::find(names.begin(), names.end(), "vo-colregs"), names.end());
  EXPECT_EQ(makeLocalPlanner("vo-colregs", ParamValues{})->name(), "vo-colregs");
  const std::string refused = test_support::refusal([] { makeLocalPlanner("vo-colregz", ParamValues{}); });
  EXPECT_NE(refused.find("vo-colregs"), std::string::npos) << refused;
  // Its groups are in the catalog: the loader, sweep, tune and the docs table know them.
  const ParamInfo* horizon = findParameter("vo_time_horizon");
  ASSERT_NE(horizon, nullptr);
  EXPECT_EQ(horizon->group, "vo");
  EXPECT_EQ(findParameter("vo_headings")->type, ParamType::Count);
  const LocalPlannerEntry& e = localPlannerRegistry().get("vo-colregs");
  EXPECT_FALSE(e.paper);
  EXPECT_TRUE(e.critics.empty());
  EXPECT_EQ(e.params.size(), 2u);
}

TEST(VoColregs, ReadsItsParameters) {
  // A horizon too short to see the head-on ship in time: no manoeuvre yet at 300 m.
  Scenario s;
  s.bounds = {{-2000, -2000}, {2000, 2000}};
  s.current = std::make_shared<UniformField>(Vec2{});
  const auto model = makeKinematicModel(s.vessel);
  ParamValues short_horizon;
  short_horizon.set("vo_time_horizon", 5);
  short_horizon.set("vo_colregs_range", 100);  // nor classified yet
  auto vo = makeLocalPlanner("vo-colregs", short_horizon);
  const LocalContext ctx = context(s, *model, ownAt({0, 0}, 0, 10), {40, 0}, {{"TS1", 5, {300, 0}, {-10, 0}}});
  const LocalDecision d = vo->decide(ctx);
  EXPECT_DOUBLE_EQ(d.command.r, 0.0);
  EXPECT_EQ(d.note, "");
}

}  // namespace
}  // namespace usvplan
