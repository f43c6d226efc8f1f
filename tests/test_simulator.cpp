// The simulator: swept collision tests, one event per contact, encounter metrics, the closed
// loop on scene 1 against the global plan's own time estimate, and determinism by seed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "test_support.hpp"
#include "sim_support.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/data/scenario_loader.hpp"
#include "usvplan/report/sim_json.hpp"
#include "usvplan/sim/collision.hpp"
#include "usvplan/sim/encounter_metrics.hpp"
#include "usvplan/sim/simulator.hpp"

using namespace usvplan;

namespace {

/// Open water 1 km square, own ship from (0, 0) heading east toward (400, 0), no current.
Scenario openWater() {
  Scenario s;
  s.name = "open-water";
  s.bounds = {{-500, -500}, {500, 500}};
  s.start = {{0, 0}, 0.0};
  s.goal = {{400, 0}, 10.0};
  s.current = std::make_shared<UniformField>(Vec2{});
  return s;
}

/// The exact straight track start -> goal (a grid planner would snap it to cell centres).
std::vector<Vec2> straightTrack(const Scenario& s) { return {s.start.position, s.goal.position}; }

std::string eventLog(const SimResult& r) {
  std::string s;
  for (const SimEvent& e : r.events) s += std::to_string(e.t) + ": " + e.what + "\n";
  return s;
}

Scenario scene(const char* file) { return loadScenario(std::string(USVPLAN_SOURCE_DIR) + "/scenarios/" + file); }

}  // namespace

// --- collision.hpp ---

TEST(SimCollision, SweptTestCatchesACrossingThatSamplingMisses) {
  // Own ship (-20, 0) -> (20, 0) and a ship (0, 20) -> (0, -20) in one 1 s step: 28.3 m apart
  // at both samples, but both pass the origin at mid-step.
  const Vec2 a0{-20, 0}, a1{20, 0}, b0{0, 20}, b1{0, -20};
  const double R = 8.0;  // 3 m hull + 5 m ship
  EXPECT_GT(distance(a0, b0), R);
  EXPECT_GT(distance(a1, b1), R);
  const auto c = discContact(a0, a1, b0, b1, R);
  ASSERT_TRUE(c.has_value());
  // Relative position (-20 + 40 f, -20 + 40 f): distance 40·sqrt(2)·|f - 1/2| = 8.
  const double half = R / (40.0 * std::sqrt(2.0));
  EXPECT_NEAR(c->enter, 0.5 - half, 1e-12);
  EXPECT_NEAR(c->exit, 0.5 + half, 1e-12);
  const Approach cpa = closestApproach(a0, a1, b0, b1);
  EXPECT_NEAR(cpa.fraction, 0.5, 1e-12);
  EXPECT_NEAR(cpa.distance, 0.0, 1e-12);
  // A miss by 1 m: the ship's track shifted so the closest approach is R + 1.
  const Vec2 shift = Vec2{1, -1}.normalized() * (R + 1.0);  // across the relative motion
  EXPECT_FALSE(discContact(a0, a1, b0 + shift, b1 + shift, R).has_value());
}

TEST(SimCollision, SweptSegmentHitsAThinIslandBetweenSamples) {
  const ObstacleMap islands({{{-1, -50}, {1, -50}, {1, 50}, {-1, 50}}});
  const Vec2 a{-10, 0}, b{10, 0};
  EXPECT_GT(islands.clearance(a), 3.0);
  EXPECT_GT(islands.clearance(b), 3.0);
  const auto hits = islandContacts(islands, a, b, 3.0);
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_EQ(hits[0].island, 0);
  EXPECT_NEAR(hits[0].when.enter, (10.0 - 1.0 - 3.0) / 20.0, 1e-5);  // the hull touches at x = -4
  EXPECT_LT(hits[0].when.exit, 1.0);                                 // clear again at b
  EXPECT_TRUE(islandContacts(islands, {-10, 0}, {-5, 0}, 3.0).empty());
}

TEST(SimCollision, OneEventPerContact) {
  ContactLatch latch;
  EXPECT_TRUE(latch.update(StepInterval{0.4, 1.0}));   // enters
  EXPECT_FALSE(latch.update(StepInterval{0.0, 1.0}));  // still touching
  EXPECT_FALSE(latch.update(StepInterval{0.0, 0.3}));  // parts inside the step
  EXPECT_FALSE(latch.update(std::nullopt));
  EXPECT_TRUE(latch.update(StepInterval{0.2, 1.0}));  // a second contact
  EXPECT_TRUE(latch.update(StepInterval{0.5, 1.0}));  // apart at the step boundary, touching again
}

// --- encounter_metrics.hpp ---

TEST(SimEncounter, SideOfBearing) {
  EXPECT_EQ(sideOfBearing(0.1), "ahead");
  EXPECT_EQ(sideOfBearing(1.0), "port");
  EXPECT_EQ(sideOfBearing(-1.0), "starboard");
  EXPECT_EQ(sideOfBearing(3.0), "astern");
  EXPECT_EQ(sideOfBearing(-3.0), "astern");
}

TEST(SimEncounter, PassingShipCpaIsContinuousNotSampled) {
  // Own ship east at 10 m/s; a ship westbound at 5 m/s, 50 m to the north: CPA 50 m when
  // 10 t = 400 - 5 t, t = 26.667 s (between control steps).
  Scenario s = openWater();
  s.goal = {{480, 0}, 10.0};
  s.ships.push_back({"TS1", 5.0, ShipTrack::constantVelocity({400, 50}, {-5, 0})});
  test_support::NamedRun req{.scenario = &s};
  req.options.global_path = straightTrack(s);
  req.local_planner = "none";
  const SimResult r = test_support::simulate(req);
  ASSERT_TRUE(r.reached_goal) << r.message;
  ASSERT_EQ(r.encounters.size(), 1u);
  EXPECT_NEAR(r.encounters[0].cpa, 50.0, 0.05);
  EXPECT_NEAR(r.encounters[0].t_cpa, 400.0 / 15.0, 0.01);
  EXPECT_EQ(r.encounters[0].side, "port");
  // DCPA 50 m is beyond colregs_dcpa_safe (40 m): never a risk of collision (Rule 7), no duty.
  EXPECT_EQ(r.encounters[0].type, "none");
  EXPECT_TRUE(r.encounters[0].compliant) << r.encounters[0].reason;
  ASSERT_EQ(r.closest_ship_distance.size(), 1u);
  EXPECT_NEAR(r.closest_ship_distance[0].second, 50.0 - 3.0 - 5.0, 0.05);
  EXPECT_EQ(r.collisions, 0);
}

// --- the loop ---

TEST(SimLoop, ShipOnACollisionCourseGivesExactlyOneCollision) {
  // Own ship (10 t, 0); the ship (200, -100 + 5 t) crosses its track at t = 20 s: a contact
  // lasting about 1.4 s, i.e. 14 control steps, must count once.
  Scenario s = openWater();
  s.ships.push_back({"TS1", 5.0, ShipTrack::constantVelocity({200, -100}, {0, 5})});
  test_support::NamedRun req{.scenario = &s};
  req.options.global_path = straightTrack(s);
  req.local_planner = "none";  // ignores ships
  const SimResult r = test_support::simulate(req);
  ASSERT_TRUE(r.reached_goal) << r.message;
  ASSERT_EQ(r.collisions, 1);
  ASSERT_EQ(r.collision_events.size(), 1u);
  EXPECT_EQ(r.collision_events[0].with, "TS1");
  EXPECT_TRUE(r.collision_events[0].ship);
  // First contact: |(10 t - 200, 100 - 5 t)| = 8  =>  125 t^2 - 5000 t + 49936 = 0.
  const double t_contact = (5000.0 - std::sqrt(5000.0 * 5000.0 - 4.0 * 125.0 * 49936.0)) / 250.0;
  EXPECT_NEAR(r.collision_events[0].t, t_contact, 1e-6);
  EXPECT_NEAR(r.encounters[0].cpa, 0.0, 1e-6);
  EXPECT_LT(r.closest_ship_distance[0].second, 0.0);  // the hulls overlapped
}

TEST(SimLoop, IslandContactIsCountedAgainstTheRealOutline) {
  // A reef across the straight track, 2 m thin; the vessel is made to sail straight through it
  // (a given path, and the inflated map left empty so nothing replans: a stale chart).
  Scenario s = openWater();
  s.islands = ObstacleMap({{{199, -30}, {201, -30}, {201, 30}, {199, 30}}});
  test_support::NamedRun req;
  req.scenario = &s;  // inflated_islands stay empty: the planner does not see the reef
  req.options.global_path = straightTrack(s);
  req.local_planner = "none";
  const SimResult r = test_support::simulate(req);
  ASSERT_TRUE(r.reached_goal) << r.message;  // the simulation goes on after a collision
  ASSERT_EQ(r.collisions, 1);
  EXPECT_EQ(r.collision_events[0].with, "island[0]");
  EXPECT_FALSE(r.collision_events[0].ship);
  EXPECT_NEAR(r.collision_events[0].position.x, 196.0, 1e-3);  // hull (3 m) touches x = 199
}

class SimScene1 : public ::testing::TestWithParam<const char*> {};

TEST_P(SimScene1, PathFollowerSailsThePlannedTime) {
  const Scenario s = scene("scene1-currents.yaml");
  test_support::NamedRun req{.scenario = &s, .global_planner = GetParam(), .local_planner = "none"};
  const SimResult r = test_support::simulate(req);
  ASSERT_TRUE(r.first_plan.feasible) << r.first_plan.message;
  ASSERT_TRUE(r.reached_goal) << r.message;
  const double planned = r.first_plan.sailing_time;
  EXPECT_NEAR(r.sailing_time, planned, 0.05 * planned) << "sailed " << r.sailing_time << " s, planned " << planned;
  EXPECT_EQ(r.collisions, 0);
  EXPECT_EQ(r.replans + r.failed_replans, 0) << eventLog(r);  // a steady field, a clear track
  EXPECT_EQ(r.trajectory.size(), static_cast<std::size_t>(std::ceil(r.sailing_time * 10.0)) + 1);
  EXPECT_GT(r.global_compute_time, 0.0);
  EXPECT_GT(r.local_compute_time, 0.0);
}
INSTANTIATE_TEST_SUITE_P(CurrentAware, SimScene1, ::testing::Values("astar-time", "coc-rrtstar"));

TEST(SimLoop, Scene1WithTheThreeDofModel) {
  // The dynamic model skids in turns and holds at most 0.59 rad/s, yet follows the plan as closely.
  Scenario s = scene("scene1-currents.yaml");
  s.vessel.model.enabled = true;  // what `vessel.model: 3dof` sets
  test_support::NamedRun req{.scenario = &s, .global_planner = "coc-rrtstar", .local_planner = "none"};
  const SimResult r = test_support::simulate(req);
  EXPECT_EQ(r.vessel_model, "3dof");
  ASSERT_TRUE(r.reached_goal) << r.message;
  const double planned = r.first_plan.sailing_time;
  EXPECT_NEAR(r.sailing_time, planned, 0.05 * planned);
  EXPECT_EQ(r.collisions, 0);
  // The sway the kinematic model never has shows in the track: somewhere the velocity through
  // the water points more than 3 degrees off the heading (drift angle).
  double max_drift = 0.0;
  for (std::size_t i = 1; i < r.trajectory.size(); ++i) {
    const TrajectorySample &a = r.trajectory[i - 1], &b = r.trajectory[i];
    const Vec2 water = Vec2{b.x - a.x, b.y - a.y} / (b.t - a.t) - s.current->at({a.x, a.y}, a.t);
    const double mean_heading = a.heading + 0.5 * angleDiff(b.heading, a.heading);
    max_drift = std::max(max_drift, std::abs(angleDiff(water.angle(), mean_heading)));
  }
  EXPECT_GT(max_drift, 0.05);
}

TEST(SimLoop, Scene3ReplansOnTheLiveFieldAndIsDeterministic) {
  const Scenario s = scene("scene3-dynamic.yaml");
  test_support::NamedRun req{.scenario = &s, .global_planner = "coc-rrtstar", .local_planner = "none"};
  req.options.seed = 7;
  req.options.global_budget.iterations = 300;  // keeps the test fast; determinism does not depend on it
  const SimResult a = test_support::simulate(req);
  const SimResult b = test_support::simulate(req);
  EXPECT_GT(a.replans + a.failed_replans, 0);
  for (double t : a.replan_times) EXPECT_NEAR(std::fmod(t + 1e-6, test_support::param(s.params, "replan_period")), 0.0, 1e-5);
  const SimJsonOptions no_timings{false};
  EXPECT_EQ(simResultToJson(a, &s, no_timings).dump(), simResultToJson(b, &s, no_timings).dump());
  req.options.seed = 8;
  const SimResult c = test_support::simulate(req);
  EXPECT_NE(simResultToJson(a, &s, no_timings).dump(), simResultToJson(c, &s, no_timings).dump());
}

// Issue 6's scene-2 claim: the proposed local planner passes the three threat ships without a
// collision and lawfully (each ship gets the type its geometry says), plain DWA does not.
TEST(SimScene3, ReplansRefineTheRouteTheyAreGiven) {
  // Every replan on the live field is warm-started from the rest of the route: even with a
  // budget of one iteration (which could not reach a goal a kilometre away from scratch) each
  // one succeeds, and the run arrives.
  Scenario s = scene("scene3-dynamic.yaml");
  s.params.set("replan_iterations", 1);
  test_support::NamedRun req{.scenario = &s, .local_planner = "none"};
  const SimResult r = test_support::simulate(req);
  ASSERT_TRUE(r.reached_goal) << r.message;
  EXPECT_GE(r.replans, 20) << eventLog(r);
  EXPECT_EQ(r.failed_replans, 0) << eventLog(r);
  // The same one-iteration budget from scratch finds nothing.
  PlanRequest cold = PlanRequest::fromScenario(s);
  cold.budget.iterations = 1;
  Rng rng(1);
  EXPECT_FALSE(makeGlobalPlanner("coc-rrtstar", s.params)->plan(cold, rng).feasible);
}

TEST(SimScene2, ProposedIsCompliantAndPlainDwaIsNot) {
  const Scenario s = scene("scene2-ships.yaml");
  test_support::NamedRun req{.scenario = &s, .global_planner = "coc-rrtstar", .local_planner = "proposed"};
  const SimResult p = test_support::simulate(req);
  ASSERT_TRUE(p.reached_goal) << p.message;
  EXPECT_EQ(p.collisions, 0) << eventLog(p);
  ASSERT_EQ(p.encounters.size(), 3u);
  std::map<std::string, std::string> types;
  for (const EncounterRecord& e : p.encounters) {
    types[e.ship] = e.type;
    EXPECT_TRUE(e.compliant) << e.ship << " " << e.type << ": " << e.reason;
  }
  // TS1 comes from port across our bow (we stand on), TS2 is on the reciprocal course, TS3
  // comes from starboard (we give way): scene2-ships.yaml's comments.
  EXPECT_EQ(types["TS1"], "crossing-stand-on");
  EXPECT_EQ(types["TS2"], "head-on");
  EXPECT_EQ(types["TS3"], "crossing-give-way");

  // The event log says when the local planner took each duty up and let it go, in order.
  std::vector<std::string> local_events;
  for (const SimEvent& e : p.events)
    if (e.what.rfind("local: ", 0) == 0) local_events.push_back(e.what.substr(7));
  const std::vector<std::string> duties = {"stand-on TS1", "head-on TS2", "give-way TS3"};
  std::size_t next = 0;
  for (const std::string& what : local_events)
    if (next < duties.size() && what.rfind(duties[next], 0) == 0) ++next;
  EXPECT_EQ(next, duties.size()) << eventLog(p);
  EXPECT_EQ(local_events.back(), "no encounter, no dead end") << eventLog(p);

  req.local_planner = "dwa";
  const SimResult d = test_support::simulate(req);
  int violations = d.collisions;
  for (const EncounterRecord& e : d.encounters) violations += e.compliant ? 0 : 1;
  EXPECT_GT(violations, 0) << "plain DWA knows no COLREGs, yet passed every ship lawfully";

  req.local_planner = "none";
  const SimResult n = test_support::simulate(req);
  EXPECT_EQ(n.collisions, 3);  // every ship is on an exact collision course with the plan
  for (const EncounterRecord& e : n.encounters) EXPECT_FALSE(e.compliant) << e.ship;
  for (const SimEvent& e : n.events) EXPECT_NE(e.what.rfind("local: ", 0), 0u) << e.what;  // `none` has no notes
}

// A goal abeam, closer than the turning circle allows a direct approach: the DWA planners used
// to orbit it at the turning radius until the time limit (the heading critic scored the bearing
// from each rollout's end). The arrival score (closest approach of the rollout) brings them in.
TEST(SimLoop, DwaPlannersDoNotOrbitAGoalAbeam) {
  for (const Vec2 goal : {Vec2{40, 30}, Vec2{0, 35}, Vec2{-20, 20}}) {
    Scenario s = openWater();
    s.goal = {goal, 10.0};
    s.params.set("sim_time_limit", 120);
    for (const char* local : {"dwa", "dwa-colregs", "dwa-dstar", "proposed"}) {
      test_support::NamedRun req{.scenario = &s};
      req.options.global_path = straightTrack(s);
      req.local_planner = local;
      const SimResult r = test_support::simulate(req);
      EXPECT_TRUE(r.reached_goal) << local << " to (" << goal.x << ", " << goal.y << "): " << r.message;
      EXPECT_LT(r.sailing_time, 30.0) << local;
    }
  }
}

TEST(SimLoop, UnknownPlannersAreBadInput) {
  const Scenario s = openWater();
  test_support::NamedRun req{.scenario = &s, .global_planner = "astar", .local_planner = "no-such-planner"};
  EXPECT_THROW(test_support::simulate(req), InputError);
  req.local_planner = "none";
  req.global_planner = "no-such-planner";
  EXPECT_THROW(test_support::simulate(req), InputError);
}

TEST(SimLoop, TimeLimitEndsTheRunWithoutTheGoal) {
  Scenario s = openWater();
  s.params.set("sim_time_limit", 5.0);
  test_support::NamedRun req{.scenario = &s};
  req.options.global_path = straightTrack(s);
  req.local_planner = "none";
  const SimResult r = test_support::simulate(req);
  EXPECT_FALSE(r.reached_goal);
  EXPECT_NEAR(r.sailing_time, 5.0, 1e-9);
  EXPECT_NEAR(r.path_length, 50.0, 1e-6);  // 5 s at 10 m/s, straight
  EXPECT_EQ(r.trajectory.size(), 51u);
}

TEST(SimJson, InfinityIsWrittenAsNull) {
  SimResult r;
  r.first_plan.sailing_time = std::numeric_limits<double>::infinity();
  const auto j = simResultToJson(r, nullptr);
  EXPECT_TRUE(j["first_plan"]["sailing_time"].is_null());
  EXPECT_TRUE(j["scenario"].is_null());
  EXPECT_TRUE(j["trajectory"].is_array());
  EXPECT_FALSE(simResultToJson(r, nullptr, SimJsonOptions{false}).contains("compute_time"));
}
