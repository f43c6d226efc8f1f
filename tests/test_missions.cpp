// Missions end to end (docs/missions.md): the scenario's mission block, the matrix of sailing
// times, the order, the legs planned on the clock, and the voyage sailed with arrivals, dwells
// and departures. The order solver itself is tested in test_mission_order.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "test_support.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/data/scenario_loader.hpp"
#include "usvplan/global/sailing_times.hpp"
#include "usvplan/mission/order.hpp"
#include "usvplan/mission/voyage.hpp"
#include "usvplan/report/mission_json.hpp"
#include "usvplan/report/route_from_run.hpp"
#include "usvplan/sim/simulator.hpp"

namespace usvplan {
namespace {

/// Open water 1 km square in a steady set to the east, five targets.
std::string openWater(const std::string& mission, const std::string& extra = "",
                      const std::string& current = "{uniform: [1.5, 0]}") {
  return R"(format: 1
name: mission-test
bounds: [[-500, -500], [500, 500]]
start: {position: [-400, -400], heading: 0.8}
goal: {position: [400, 400], tolerance: 10}
vessel: {speed: 8}
current: )" + current + "\n" + extra + "mission:\n" + mission;
}

const std::string kFive = R"(  order: optimise
  targets:
    - {name: A, position: [300, -300]}
    - {name: B, position: [-300, 300], tolerance: 15, dwell: 12}
    - {name: C, position: [0, 0]}
    - {name: D, position: [250, 250]}
    - {name: E, position: [-250, -100]}
)";

Scenario load(const std::string& text) { return loadScenarioFromString(text, USVPLAN_SOURCE_DIR "/tests", "mission.yaml"); }

// ---------------------------------------------------------------- the scenario

TEST(MissionScenario, ReadsTargetsWithTheGoalsToleranceAsDefault) {
  const Scenario s = load(openWater(kFive));
  ASSERT_TRUE(s.mission);
  ASSERT_EQ(s.mission->targets.size(), 5u);
  EXPECT_TRUE(s.mission->optimise);
  EXPECT_FALSE(s.mission->return_to_start);
  EXPECT_EQ(s.mission->targets[0].name, "A");
  EXPECT_EQ(s.mission->targets[0].tolerance, 10.0);  // the goal's
  EXPECT_EQ(s.mission->targets[1].tolerance, 15.0);
  EXPECT_EQ(s.mission->targets[1].dwell, 12.0);
  // Without names, T1, T2 ...; without order, the listed one.
  const Scenario t = load(openWater("  targets: [{position: [0, 0]}, {position: [100, 0]}]\n"));
  EXPECT_EQ(t.mission->targets[1].name, "T2");
  EXPECT_FALSE(t.mission->optimise);
}

TEST(MissionScenario, TakesDegreesWithAnOriginAndLeavesTheGoalOutWhenReturning) {
  const std::string text = openWater("  return_to_start: true\n  targets:\n    - {name: N, lat: 55.001, lon: 10.0}\n",
                                     "origin: {lat: 55.0, lon: 10.0}\n");
  std::string no_goal = text;
  no_goal.erase(no_goal.find("goal:"), no_goal.find("vessel:") - no_goal.find("goal:"));
  const Scenario s = load(no_goal);
  EXPECT_NEAR(s.mission->targets[0].position.x, 0.0, 1e-6);
  EXPECT_NEAR(s.mission->targets[0].position.y, 111.2, 0.5);  // 0.001 deg of latitude
  EXPECT_EQ(s.goal.position, s.start.position);
  EXPECT_EQ(missionPoints(s).size(), 2u);  // start, N (the end is the start again)
}

TEST(MissionScenario, RefusesWhatCannotBeAMissionWithTheKeyPath) {
  auto why = [&](const std::string& mission, const std::string& extra = "") {
    return test_support::refusal([&] { load(openWater(mission, extra)); });
  };
  EXPECT_NE(why("  targets: [{name: A, position: [0, 0]}, {name: A, position: [10, 0]}]\n").find("duplicate target name"),
            std::string::npos);
  EXPECT_NE(why("  targets: [{position: [900, 0]}]\n").find("mission.targets[0].position"), std::string::npos);
  EXPECT_NE(why("  targets: [{position: [0, 0]}]\n", "obstacles: {static: [{circle: {center: [0, 0], radius: 30}}]}\n")
                .find("inside"),
            std::string::npos);
  EXPECT_NE(why("  targets: [{lat: 55, lon: 10}]\n").find("origin"), std::string::npos);
  EXPECT_NE(why("  targets: []\n").find("at least one target"), std::string::npos);
  EXPECT_NE(why("  targets: [{position: [0, 0]}]\n  order: best\n").find("optimise"), std::string::npos);
  EXPECT_NE(why("  targets: [{position: [0, 0]}]\n  return_to_start: true\n").find("leave goal out"), std::string::npos);
  EXPECT_NE(why("  targets: [{position: [0, 0]}]\n  targets_file: x.gpx\n").find("not both"), std::string::npos);
  EXPECT_NE(why("  targets: [{position: [0, 0], dwel: 3}]\n").find("dwell"), std::string::npos);
}

TEST(MissionScenario, TargetsComeFromAGpxStationsFileWithTheirNames) {
  const Scenario s = loadScenario(USVPLAN_SOURCE_DIR "/scenarios/mission-gpx/mission-gpx.yaml");
  ASSERT_TRUE(s.mission);
  ASSERT_EQ(s.mission->targets.size(), 4u);
  EXPECT_EQ(s.mission->targets[0].name, "ST-A");
  EXPECT_EQ(s.mission->targets[3].name, "ST-D");
  EXPECT_TRUE(s.mission->return_to_start);
  for (const MissionTarget& t : s.mission->targets) EXPECT_TRUE(s.placementProblem(t.position).empty()) << t.name;
}

// ---------------------------------------------------------------- the matrix and the order

TEST(MissionMatrix, OneSearchGivesAsymmetricTimesCloseToAPlannedLeg) {
  const Scenario s = load(openWater(kFive));
  const Vec2 a{-300, 0}, b{300, 0};
  const double downstream = sailingTimesFrom(s, a, 0.0, {b}).front();
  const double upstream = sailingTimesFrom(s, b, 0.0, {a}).front();
  // 600 m with and against a 1.5 m/s set at 8 m/s: 63.2 s and 92.3 s in a straight line.
  EXPECT_NEAR(downstream, 600.0 / 9.5, 2.0);
  EXPECT_NEAR(upstream, 600.0 / 6.5, 3.0);
  // One search serves many targets: the same numbers as one search per target.
  const std::vector<double> both = sailingTimesFrom(s, a, 0.0, {b, Vec2{0, 200}});
  EXPECT_EQ(both[0], downstream);
  EXPECT_EQ(both[1], sailingTimesFrom(s, a, 0.0, {Vec2{0, 200}}).front());
}

TEST(MissionOrder, OptimisedOrderIsTheBestOfEveryOrderOnTheSameMatrix) {
  const Scenario s = load(openWater(kFive));
  const MissionOrder o = chooseMissionOrder(s);
  ASSERT_EQ(o.order.size(), 5u);
  EXPECT_TRUE(o.proven_optimal);
  // Brute force over all 120 orders on the matrix the choice was made on.
  const mission::OrderProblem problem{o.matrix, {0, 12, 0, 0, 0}, mission::EndMode::Goal};
  std::vector<int> perm{1, 2, 3, 4, 5};
  double best = std::numeric_limits<double>::infinity();
  do best = std::min(best, mission::evaluateOrder(problem, perm));
  while (std::next_permutation(perm.begin(), perm.end()));
  std::vector<int> chosen;
  for (std::size_t t : o.order) chosen.push_back(static_cast<int>(t) + 1);
  EXPECT_DOUBLE_EQ(mission::evaluateOrder(problem, chosen), best);
  EXPECT_DOUBLE_EQ(o.estimate, best);
  EXPECT_NEAR(o.lower_bound, best, 1e-9);
  // The listed order A..E is worse here (A and B are at opposite corners).
  EXPECT_GT(mission::evaluateOrder(problem, {1, 2, 3, 4, 5}), best);
}

TEST(MissionOrder, ATimeVaryingCurrentIsRetimedWithTheClock) {
  const Scenario s = load(openWater(kFive, "planner: {sim_time_limit: 900}\n",
                                    "{eddies: [{center: [0, 0], a: [300, 300], core_radius: 80}], variation: "
                                    "{center_jitter: 100, peak_speed: [2, 5], period: 30, seed: 3}}"));
  ASSERT_TRUE(s.current->timeVarying());
  const MissionOrder a = chooseMissionOrder(s), b = chooseMissionOrder(s);
  EXPECT_NE(a.method.find("re-timed"), std::string::npos) << a.method;
  EXPECT_GE(a.solves, 1);
  EXPECT_EQ(a.order, b.order);  // deterministic
  EXPECT_EQ(a.estimate, b.estimate);
  EXPECT_TRUE(std::isfinite(a.estimate));
}

// ---------------------------------------------------------------- the legs

TEST(MissionPlan, LegsRunOnTheClockAndJoinIntoOneVoyage) {
  const Scenario s = load(openWater(kFive));
  auto planner = makeGlobalPlanner("astar-time", s.params);
  Rng rng(1);
  const MissionPlan p = planMission(s, *planner, voyagePlanRequest(s), rng);
  ASSERT_TRUE(p.voyage.feasible) << p.voyage.message;
  ASSERT_EQ(p.legs.size(), 6u);  // start, 5 targets, goal
  double sailing = 0.0;
  for (std::size_t i = 0; i < p.legs.size(); ++i) {
    const MissionLeg& leg = p.legs[i];
    if (i > 0) {
      const double dwell = p.points[p.legs[i - 1].to].dwell;
      EXPECT_DOUBLE_EQ(leg.depart, p.legs[i - 1].arrive + dwell);
      EXPECT_EQ(leg.plan.path.front(), p.legs[i - 1].plan.path.back());
    }
    EXPECT_DOUBLE_EQ(leg.arrive, leg.depart + leg.plan.sailing_time);
    EXPECT_LE(distance(leg.plan.path.back(), p.points[leg.to].position), p.points[leg.to].tolerance + 1e-9);
    sailing += leg.plan.sailing_time;
  }
  EXPECT_DOUBLE_EQ(p.voyage.sailing_time, sailing);  // dwells excluded
  EXPECT_DOUBLE_EQ(p.total_time, sailing + 12.0);    // B's dwell included
  EXPECT_EQ(p.voyage.path.front(), s.start.position);
  EXPECT_LE(distance(p.voyage.path.back(), s.goal.position), s.goal.tolerance);
  // The JSON names the order and the legs.
  const nlohmann::json j = missionPlanToJson(p, false);
  EXPECT_EQ(j["order"].size(), 5u);
  EXPECT_EQ(j["legs"].size(), 6u);
  EXPECT_EQ(j["legs"][0]["from"], "start");
  EXPECT_EQ(j["legs"][5]["to"], "goal");
  EXPECT_FALSE(j.contains("matrix_cpu"));
}

TEST(MissionPlan, ARouteExportNamesTheTargetsInVisitingOrder) {
  const Scenario s = load(openWater(kFive, "origin: {lat: 55.0, lon: 10.0}\n"));
  auto planner = makeGlobalPlanner("astar-time", s.params);
  Rng rng(1);
  const MissionPlan p = planMission(s, *planner, voyagePlanRequest(s), rng);
  std::vector<std::string> order;
  for (std::size_t t : p.order.order) order.push_back(s.mission->targets[t].name);
  const RouteExport r = routeFromPath(s, p.voyage.path, order);
  std::vector<std::string> named;
  for (const RouteWaypoint& w : r.route)
    if (w.name.rfind("WP", 0) != 0 && w.name != "start" && w.name != "goal") named.push_back(w.name);
  EXPECT_EQ(named, order);
  for (const RouteWaypoint& w : r.route)
    if (w.name == "B") { EXPECT_EQ(w.dwell_s, 12.0); }
}

// ---------------------------------------------------------------- sailing it

TEST(MissionSim, ArrivalsDwellsAndDeparturesAreLoggedAndTheStationHeld) {
  const Scenario s = load(openWater(R"(  targets:
    - {name: P, position: [-200, -250], dwell: 8}
    - {name: Q, position: [100, 50]}
)"));
  SimOptions o;
  const SimResult r = simulate(s, "astar-time", "proposed", o);
  ASSERT_TRUE(r.reached_goal) << r.message;
  ASSERT_TRUE(r.mission);
  EXPECT_EQ(r.mission->order, (std::vector<std::string>{"P", "Q"}));
  EXPECT_EQ(r.mission->targets_reached, 2);
  ASSERT_EQ(r.mission->legs.size(), 3u);
  double arrived = -1, left = -1;
  for (const SimEvent& e : r.events) {
    if (e.what.rfind("arrived at P", 0) == 0) arrived = e.t;
    if (e.what == "left P") left = e.t;
  }
  ASSERT_GE(arrived, 0.0);
  EXPECT_GE(left - arrived, 8.0 - 1e-9);
  EXPECT_LT(left - arrived, 8.0 + 0.1 + 1e-9);  // the first control step at or after the dwell
  // Station held: the vessel stays put while it dwells.
  std::vector<Vec2> during;
  for (const TrajectorySample& p : r.trajectory)
    if (p.t > arrived + 0.15 && p.t < left - 0.05) during.push_back({p.x, p.y});
  ASSERT_GT(during.size(), 50u);
  for (const Vec2& p : during) EXPECT_EQ(p, during.front());
  // Each leg's times as the clock measured them; the voyage's sailing time leaves the dwell out.
  EXPECT_NEAR(r.mission->legs[1].departure_time, left, 1e-9);
  EXPECT_NEAR(r.mission->total_time - r.sailing_time, left - arrived, 0.11);
  EXPECT_NEAR(r.mission->legs[0].arrival_time, arrived, 1e-9);
}

TEST(MissionSim, AVoyageBackToTheStartEndsThere) {
  std::string text = openWater("  return_to_start: true\n  targets: [{name: R, position: [0, -100]}]\n");
  text.erase(text.find("goal:"), text.find("vessel:") - text.find("goal:"));
  const Scenario s = load(text);
  const SimResult r = simulate(s, "astar-time", "proposed", SimOptions{});
  ASSERT_TRUE(r.reached_goal) << r.message;
  EXPECT_LE(std::hypot(r.trajectory.back().x - s.start.position.x, r.trajectory.back().y - s.start.position.y),
            s.goal.tolerance + 12.0);  // within the tolerance at the arrival, a step later at most
  EXPECT_EQ(r.mission->legs.back().to, "start");
}

}  // namespace
}  // namespace usvplan
