// A fleet (docs/fleet.md): the `fleet:` key and its refusals, the allocation through the
// scenario path against brute force, the plan and the simulation of several vessels that are
// traffic to each other (head-on: both to starboard), determinism, and the scenarios without a
// fleet left as they were.
#include <gtest/gtest.h>
#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "mission_support.hpp"
#include "scenario_text.hpp"
#include "test_support.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/data/scenario_loader.hpp"
#include "usvplan/mission/fleet.hpp"
#include "usvplan/report/fleet_json.hpp"
#include "usvplan/report/fleet_plot.hpp"
#include "usvplan/sim/fleet.hpp"

namespace usvplan {
namespace {

Scenario fromString(const std::string& yaml) { return test_support::scenarioFromText(yaml, "fleet.yaml"); }

InputError refusal(const std::string& yaml) { return test_support::scenarioRefusal(yaml, "fleet.yaml"); }

using test_support::replaced;

// The tests' water: 600 m square, one island in the middle, still water.
const std::string kMap = R"(bounds: [[-300, -300], [300, 300]]
vessel: {speed: 5, radius: 2}
obstacles:
  inflation: 1.2
  static:
    - polygon: [[-30, -30], [30, -30], [30, 30], [-30, 30]]
)";

// Three vessels, six targets: small enough to plan in milliseconds.
const std::string kFleet = "format: 1\nname: fleet-test\n" + kMap + R"(fleet:
  - {name: A, start: {position: [-250, -250], heading: 0.7854}}
  - {name: B, start: {position: [250, -250], heading: 2.3}, vessel: {speed: 4}, goal: {position: [250, 250], tolerance: 8}}
  - {name: C, start: {position: [-250, 250]}}
mission:
  order: optimise
  objective: makespan
  targets:
    - {name: T1, position: [-150, -100], tolerance: 8}
    - {name: T2, position: [120, -160], tolerance: 8, dwell: 5}
    - {name: T3, position: [200, 60], tolerance: 8}
    - {name: T4, position: [-180, 150], tolerance: 8}
    - {name: T5, position: [0, 200], tolerance: 8}
    - {name: T6, position: [60, -240], tolerance: 8}
)";

// ---------------------------------------------------------------------------------------------
// The scenario key

TEST(FleetScenario, LoadsTheVesselsWithTheirOwnVesselBlockGoalAndDefaults) {
  const Scenario s = fromString(kFleet);
  ASSERT_EQ(s.fleet.size(), 3u);
  EXPECT_EQ(s.fleet[0].name, "A");
  EXPECT_EQ(s.fleet[0].start.position, Vec2(-250, -250));
  EXPECT_TRUE(s.fleet[0].heading_given);
  EXPECT_FALSE(s.fleet[0].goal);
  EXPECT_DOUBLE_EQ(s.fleet[0].vessel.speed, 5.0);
  // B's vessel block is merged over the scenario's: its speed, the scenario's radius.
  EXPECT_DOUBLE_EQ(s.fleet[1].vessel.speed, 4.0);
  EXPECT_DOUBLE_EQ(s.fleet[1].vessel.radius, 2.0);
  ASSERT_TRUE(s.fleet[1].goal);
  EXPECT_EQ(s.fleet[1].goal->position, Vec2(250, 250));
  EXPECT_DOUBLE_EQ(s.fleet[1].goal->tolerance, 8.0);
  // C gave no heading: the bearing of the nearest target (T4) until its share re-aims it.
  EXPECT_FALSE(s.fleet[2].heading_given);
  EXPECT_NEAR(s.fleet[2].start.heading, (Vec2(-180, 150) - Vec2(-250, 250)).angle(), 1e-12);
  // Without its own start the scenario's is the first vessel's; the order is optimised.
  EXPECT_EQ(s.start.position, Vec2(-250, -250));
  ASSERT_TRUE(s.mission);
  EXPECT_TRUE(s.mission->optimise);
  EXPECT_EQ(s.mission->objective, MissionObjective::Makespan);
  EXPECT_EQ(fromString(replaced(kFleet, "objective: makespan", "objective: total")).mission->objective,
            MissionObjective::Total);
}

TEST(FleetScenario, UnnamedVesselsAreNumberedAndTheOrderDefaultsToOptimise) {
  std::string y = replaced(kFleet, "{name: A, start", "{start");
  y = replaced(y, "  order: optimise\n", "");
  const Scenario s = fromString(y);
  EXPECT_EQ(s.fleet[0].name, "V1");
  EXPECT_TRUE(s.mission->optimise);
}

TEST(FleetScenario, RefusesWhatCannotBeMeant) {
  struct Case {
    std::string from, to, key, words;
  };
  const std::vector<Case> cases = {
      {"fleet:\n  - {name: A, start: {position: [-250, -250], heading: 0.7854}}\n"
       "  - {name: B, start: {position: [250, -250], heading: 2.3}, vessel: {speed: 4}, goal: {position: [250, 250], tolerance: 8}}\n"
       "  - {name: C, start: {position: [-250, 250]}}\n",
       "fleet: []\n", "fleet", "at least one vessel"},
      {"{name: C, start", "{name: A, start", "fleet[2].name", "duplicate vessel name \"A\""},
      {"{name: C, start: {position: [-250, 250]}}", "{name: C, start: {position: [10, 10]}}", "fleet[2].start.position",
       "inside inflated island 0"},
      {"{name: C, start: {position: [-250, 250]}}", "{name: C, start: {position: [-250, 900]}}", "fleet[2].start.position",
       "outside the bounds"},
      {"goal: {position: [250, 250], tolerance: 8}", "goal: {position: [0, 5], tolerance: 8}", "fleet[1].goal.position",
       "inside inflated island 0"},
      {"  order: optimise\n", "  order: given\n", "mission.order", "order: given does not apply"},
      {"vessel: {speed: 4}", "vessel: {speed: -4}", "fleet[1].vessel.speed", "must be > 0"},
      {"vessel: {speed: 4}", "vessel: {sped: 4}", "fleet[1].vessel.sped", "did you mean speed"},
      {"{name: C, start: {position: [-250, 250]}}", "{name: C, start: {position: [-250, 250]}, goal: {tolerance: 3}}",
       "fleet[2].goal.position", "missing"},
      {"{name: C, start: {position: [-250, 250]}}", "{name: C}", "fleet[2].start", "missing"},
      {"{name: C, start: {position: [-250, 250]}}", "{name: C, start: {position: [-250, 250]}, colour: red}",
       "fleet[2].colour", "unknown key"},
  };
  for (const Case& c : cases) {
    const InputError e = refusal(replaced(kFleet, c.from, c.to));
    EXPECT_EQ(e.key(), c.key) << c.to << ": " << e.what();
    EXPECT_NE(std::string(e.what()).find(c.words), std::string::npos) << e.what();
  }
}

TEST(FleetScenario, RefusesAVesselNamedLikeAShipAndAVesselWithNothingToSail) {
  const InputError ship =
      refusal(kFleet + "ships:\n  - {name: B, radius: 2, start: [0, -200], velocity: [1, 0]}\n");
  EXPECT_EQ(ship.key(), "fleet[1].name");
  EXPECT_NE(std::string(ship.what()).find("also a ship's name"), std::string::npos) << ship.what();
  // Without a mission, a vessel without a goal has nothing to sail.
  const std::string no_mission = kFleet.substr(0, kFleet.find("mission:"));
  const InputError idle = refusal(no_mission);
  EXPECT_EQ(idle.key(), "fleet[0].start.position");
  EXPECT_NE(std::string(idle.what()).find("nothing to sail"), std::string::npos) << idle.what();
}

TEST(FleetScenario, ObjectiveWithoutAFleetAndAVesselGoalWithReturnToStartAreRefused) {
  const std::string single = R"(format: 1
bounds: [[0, 0], [100, 100]]
start: {position: [10, 10]}
goal: {position: [90, 90]}
vessel: {speed: 2}
mission:
  objective: total
  targets: [{name: T1, position: [50, 20]}]
)";
  const InputError e = refusal(single);
  EXPECT_EQ(e.key(), "mission.objective");
  EXPECT_NE(std::string(e.what()).find("applies to a fleet only"), std::string::npos) << e.what();
  const InputError r = refusal(replaced(kFleet, "  objective: makespan\n", "  objective: makespan\n  return_to_start: true\n"));
  EXPECT_EQ(r.key(), "fleet[1].goal.position");
  EXPECT_NE(std::string(r.what()).find("back at its own start"), std::string::npos) << r.what();
}

TEST(FleetScenario, ScenarioStartAndGoalMayStayAndAreNotedAsNotSailed) {
  const Scenario s = fromString("start: {position: [0, -200]}\ngoal: {position: [0, 250]}\n" + kFleet);
  EXPECT_EQ(s.start.position, Vec2(0, -200));
  ASSERT_FALSE(s.notes.empty());
  EXPECT_NE(s.notes.back().find("not sailed"), std::string::npos) << s.notes.back();
  // --start on a fleet is refused: the vessels have their own.
  EXPECT_THROW((void)s.withStartGoal(Vec2(1, 1), std::nullopt), InputError);
}

// ---------------------------------------------------------------------------------------------
// The allocation through the scenario path

/// A random fleet scenario on kFleet's map: m vessels (own speeds, some with goals), k targets
/// (some with dwells), in free water; return_to_start for every vessel when `returns`.
std::string randomFleetYaml(Rng& rng, int m, int k, bool total, bool returns) {
  auto freePoint = [&] {
    for (;;) {
      const Vec2 p{rng.uniform(-280, 280), rng.uniform(-280, 280)};
      if (std::abs(p.x) > 60 || std::abs(p.y) > 60) return p;
    }
  };
  auto xy = [](Vec2 p) { return fmt::format("[{:.1f}, {:.1f}]", p.x, p.y); };
  std::string y = kFleet.substr(0, kFleet.find("fleet:")) + "fleet:\n";
  for (int v = 0; v < m; ++v) {
    y += fmt::format("  - {{name: V{}, start: {{position: {}}}, vessel: {{speed: {:.2f}}}", v, xy(freePoint()), rng.uniform(2.0, 6.0));
    if (!returns && rng.chance(0.5)) y += fmt::format(", goal: {{position: {}}}", xy(freePoint()));
    y += "}\n";
  }
  y += fmt::format("mission:\n  objective: {}\n  return_to_start: {}\n  targets:\n", total ? "total" : "makespan",
                   returns ? "true" : "false");
  for (int t = 0; t < k; ++t)
    y += fmt::format("    - {{name: T{}, position: {}, dwell: {:.1f}}}\n", t + 1, xy(freePoint()),
                     rng.chance(0.3) ? rng.uniform(1.0, 30.0) : 0.0);
  return y;
}

struct Brute {
  double makespan{mission_test::kInf}, total{mission_test::kInf};
};

/// Every assignment of the targets to vessels, every order of each vessel's share
/// (mission_test::bruteForceCost), on the matrices the scenario path built.
Brute bruteForceFleet(const Scenario& s, const FleetAllocation& a) {
  const int m = static_cast<int>(s.fleet.size()), k = static_cast<int>(s.mission->targets.size());
  std::vector<mission::OrderProblem> p;
  for (int v = 0; v < m; ++v) {
    mission::OrderProblem o;
    o.times = a.matrices[static_cast<std::size_t>(v)];
    for (const MissionTarget& t : s.mission->targets) o.dwell.push_back(t.dwell);
    o.end = s.mission->return_to_start ? mission::EndMode::ReturnToStart
            : s.fleet[static_cast<std::size_t>(v)].goal ? mission::EndMode::Goal
                                                        : mission::EndMode::FreeEnd;
    p.push_back(o);
  }
  Brute best;
  const bool total = s.mission->objective == MissionObjective::Total;
  std::vector<int> owner(static_cast<std::size_t>(k), 0);
  for (;;) {
    double mk = 0.0, tot = 0.0;
    for (int v = 0; v < m; ++v) {
      std::vector<int> share;
      for (int t = 0; t < k; ++t)
        if (owner[static_cast<std::size_t>(t)] == v) share.push_back(t + 1);
      const double c = mission_test::bruteForceCost(p[static_cast<std::size_t>(v)], share);
      mk = std::max(mk, c);
      tot += c;
    }
    const bool better = total ? tot < best.total
                              : (mk < best.makespan - 1e-9 || (std::abs(mk - best.makespan) <= 1e-9 && tot < best.total));
    if (better) best = {mk, tot};
    int i = 0;
    while (i < k && ++owner[static_cast<std::size_t>(i)] == m) owner[static_cast<std::size_t>(i++)] = 0;
    if (i == k) break;
  }
  return best;
}

TEST(FleetAllocationScenario, EqualsBruteForceOnRandomSmallScenarios) {
  int instances = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    Rng rng(seed);
    const int m = 2 + static_cast<int>(seed % 2), k = 1 + static_cast<int>(seed % 6);
    const bool total = seed % 3 == 0, returns = seed % 5 == 0;
    const std::string yaml = randomFleetYaml(rng, m, k, total, returns);
    SCOPED_TRACE(yaml);
    const Scenario s = fromString(yaml);
    const FleetAllocation a = allocateFleet(s);
    ASSERT_EQ(a.result.status, mission::SolveStatus::Solved) << a.result.message;
    EXPECT_TRUE(a.result.proven_optimal);
    const Brute b = bruteForceFleet(s, a);
    EXPECT_NEAR(a.result.makespan, b.makespan, 1e-6 * b.makespan) << "objective " << (total ? "total" : "makespan");
    EXPECT_NEAR(a.result.total, b.total, 1e-6 * b.total);
    // Every target to exactly one vessel, and each vessel's reported time is its share's cost.
    std::vector<int> seen(static_cast<std::size_t>(k), 0);
    for (std::size_t v = 0; v < a.orders.size(); ++v)
      for (std::size_t t : a.orders[v]) ++seen[t];
    EXPECT_EQ(seen, std::vector<int>(static_cast<std::size_t>(k), 1));
    ++instances;
  }
  EXPECT_EQ(instances, 12);
}

TEST(FleetAllocationScenario, EachVesselsMatrixHasItsOwnStartAndSpeed) {
  // Still water, free lines: the lattice times are distance / own speed, a little more for the
  // lattice's 16 directions. B sails at 4 m/s, A at 5 m/s, from their own starts.
  const Scenario s = fromString(kFleet);
  const FleetAllocation a = allocateFleet(s);
  ASSERT_EQ(a.matrices.size(), 3u);
  EXPECT_EQ(a.matrices[0].size(), 7u);  // A: start + 6 targets, free end
  EXPECT_EQ(a.matrices[1].size(), 8u);  // B: + its goal
  const Vec2 t6{60, -240};
  const double dA = distance(Vec2(-250, -250), t6), dB = distance(Vec2(250, -250), t6);
  EXPECT_GE(a.matrices[0][0][6], dA / 5.0 - 1e-9);
  EXPECT_LE(a.matrices[0][0][6], dA / 5.0 * 1.05);
  EXPECT_GE(a.matrices[1][0][6], dB / 4.0 - 1e-9);
  EXPECT_LE(a.matrices[1][0][6], dB / 4.0 * 1.05);
  EXPECT_GT(a.matrices[1][1][2], a.matrices[0][1][2]);  // the same leg T1 -> T2, slower for B
}

// ---------------------------------------------------------------------------------------------
// The plan

TEST(FleetPlan, EveryVesselSailsItsShareFromItsStartToItsEnd) {
  const Scenario s = fromString(kFleet);
  const FleetPlan p = planFleet(s, "astar-time", PlanRequest{}, 1);
  ASSERT_TRUE(p.feasible) << p.message;
  ASSERT_EQ(p.vessels.size(), 3u);
  std::vector<int> seen(6, 0);
  double makespan = 0.0, total = 0.0;
  for (std::size_t v = 0; v < 3; ++v) {
    const FleetVesselPlan& vp = p.vessels[v];
    SCOPED_TRACE(vp.name);
    for (std::size_t t : vp.order) ++seen[t];
    ASSERT_FALSE(vp.voyage.path.empty());
    EXPECT_EQ(vp.voyage.path.front(), s.fleet[v].start.position);
    const Vec2 end = s.fleet[v].goal ? s.fleet[v].goal->position : s.mission->targets[vp.order.back()].position;
    EXPECT_LE(distance(vp.voyage.path.back(), end), 8.0 + 1e-6);
    if (vp.mission) {
      EXPECT_EQ(vp.mission->legs.size(), vp.order.size() + (s.fleet[v].goal ? 1 : 0));
      // The planned voyage's time is legs + dwells, the last target's dwell too when it ends there.
      double dwell = 0.0;
      for (std::size_t t : vp.order) dwell += s.mission->targets[t].dwell;
      EXPECT_NEAR(vp.total_time, vp.voyage.sailing_time + dwell, 1e-6);
    }
    makespan = std::max(makespan, vp.total_time);
    total += vp.total_time;
  }
  EXPECT_EQ(seen, std::vector<int>(6, 1));
  EXPECT_DOUBLE_EQ(p.makespan, makespan);
  EXPECT_DOUBLE_EQ(p.total_time, total);
  // The JSON: every vessel with its order by name, the fleet's figures, the single-vessel keys kept.
  const nlohmann::json j = fleetPlanToJson(s, p, PlanJsonOptions{false, std::nullopt});
  for (const char* key : {"planner", "feasible", "path", "path_length", "sailing_time", "iterations", "message", "fleet",
                          "makespan", "total_time", "allocation"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_FALSE(j.contains("compute_time"));
  ASSERT_EQ(j["fleet"].size(), 3u);
  EXPECT_EQ(j["fleet"][1]["name"], "B");
  EXPECT_EQ(j["fleet"][1]["order"].size(), p.vessels[1].order.size());
  EXPECT_DOUBLE_EQ(j["makespan"].get<double>(), p.makespan);
  EXPECT_EQ(j["allocation"]["method"], "subset DP");
  EXPECT_TRUE(j["allocation"]["proven_optimal"].get<bool>());
}

// ---------------------------------------------------------------------------------------------
// The simulation

// Two fleet vessels on reciprocal courses along y = 0, each bound for the other's start.
const std::string kHeadOn = R"(format: 1
name: fleet-headon
bounds: [[-500, -500], [500, 500]]
vessel: {speed: 10.0, max_yaw_rate: 0.8, max_accel: 2.0, max_yaw_accel: 1.6, radius: 3.0}
fleet:
  - {name: A, start: {position: [-400, 0], heading: 0.0}, goal: {position: [400, 0], tolerance: 10}}
  - {name: B, start: {position: [400, 0], heading: 3.141592653589793}, goal: {position: [-400, 0], tolerance: 10}}
)";

/// The largest turn to starboard and to port (rad, heading change from the start heading;
/// starboard is negative yaw: headings are counter-clockwise) before time `until`.
std::pair<double, double> turnsBefore(const SimResult& r, double until) {
  double starboard = 0.0, port = 0.0;
  const double h0 = r.trajectory.front().heading;
  for (const TrajectorySample& p : r.trajectory) {
    if (p.t > until) break;
    const double d = wrapAngle(p.heading - h0);
    starboard = std::max(starboard, -d);
    port = std::max(port, d);
  }
  return {starboard, port};
}

TEST(FleetSimulation, TwoVesselsMeetingHeadOnBothTurnToStarboardWithoutCollision) {
  const Scenario s = fromString(kHeadOn);
  const FleetSimResult r = simulateFleet(s, "astar", "proposed");
  ASSERT_EQ(r.vessels.size(), 2u);
  EXPECT_TRUE(r.reached_goal) << r.message;
  EXPECT_EQ(r.collisions, 0);
  EXPECT_EQ(r.fleet_collisions, 0);
  for (std::size_t v = 0; v < 2; ++v) {
    const FleetVesselRun& run = r.vessels[v];
    SCOPED_TRACE(run.name);
    EXPECT_EQ(run.result.collisions, 0);
    // Each sees the other as a ship, judged head-on and compliant, passed port to port.
    ASSERT_EQ(run.result.encounters.size(), 1u);
    const EncounterRecord& e = run.result.encounters.front();
    EXPECT_EQ(e.ship, v == 0 ? "B" : "A");
    EXPECT_EQ(e.type, "head-on");
    EXPECT_TRUE(e.compliant) << e.reason;
    EXPECT_EQ(e.side, "port");
    EXPECT_GT(e.cpa, 2 * 3.0 + 10.0);
    // Both altered to starboard before the closest approach, and not to port.
    const auto [starboard, port] = turnsBefore(run.result, e.t_cpa);
    EXPECT_GT(starboard, 0.2) << "no clear turn to starboard";
    EXPECT_LT(port, 0.02) << "turned to port before the CPA";
    // The yaw rate of the first clear turn is negative.
    double first_r = 0.0;
    for (const TrajectorySample& p : run.result.trajectory)
      if (std::abs(p.r) > 0.05) {
        first_r = p.r;
        break;
      }
    EXPECT_LT(first_r, 0.0);
  }
}

TEST(FleetSimulation, VesselsAreTrafficToEachOtherNotGhosts) {
  // With the other vessel taken out of each one's traffic they would sail the line y = 0 into
  // each other: the head-on run above avoids the collision only because each sees the other.
  const Scenario s = fromString(kHeadOn);
  const FleetSimResult r = simulateFleet(s, "astar", "none");  // the path follower ignores every ship
  EXPECT_GE(r.fleet_collisions, 1);
  EXPECT_EQ(r.collisions, r.fleet_collisions);
  // One contact, counted once for the fleet though both runs log it.
  EXPECT_EQ(r.vessels[0].fleet_collisions, r.vessels[1].fleet_collisions);
  EXPECT_EQ(r.fleet_collisions, r.vessels[0].fleet_collisions);
}

TEST(FleetSimulation, SameSeedSameRunDifferentSeedsOwnStreams) {
  const Scenario s = fromString(kFleet);
  FleetSimOptions o;
  o.seed = 7;
  const FleetSimResult a = simulateFleet(s, "coc-rrtstar", "proposed", o);
  const FleetSimResult b = simulateFleet(s, "coc-rrtstar", "proposed", o);
  const SimJsonOptions no_timings{false};
  EXPECT_EQ(fleetSimToJson(a, &s, no_timings).dump(), fleetSimToJson(b, &s, no_timings).dump());
  EXPECT_TRUE(a.reached_goal) << a.message;
  // Each vessel runs on its own stream: the seeds differ from each other and from the run's.
  EXPECT_NE(a.vessels[0].result.seed, a.vessels[1].result.seed);
  EXPECT_NE(a.vessels[0].result.seed, 7u);
  o.seed = 8;
  const FleetSimResult c = simulateFleet(s, "coc-rrtstar", "proposed", o);
  EXPECT_NE(fleetSimToJson(a, &s, no_timings).dump(), fleetSimToJson(c, &s, no_timings).dump());
}

TEST(FleetSimulation, EveryTargetIsReachedByItsVesselAndTheTimesAddUp) {
  const Scenario s = fromString(kFleet);
  const FleetSimResult r = simulateFleet(s, "astar-time", "proposed");
  ASSERT_TRUE(r.reached_goal) << r.message;
  EXPECT_EQ(r.collisions, 0);
  int targets = 0;
  double makespan = 0.0;
  for (std::size_t v = 0; v < r.vessels.size(); ++v) {
    const FleetVesselRun& run = r.vessels[v];
    SCOPED_TRACE(run.name);
    // A vessel given no target sails straight to its goal (a single start-goal run).
    ASSERT_EQ(run.result.mission.has_value(), !run.order.empty());
    if (run.result.mission) {
      EXPECT_EQ(run.result.mission->targets_reached, static_cast<int>(run.order.size()));
      EXPECT_EQ(run.result.mission->order, run.order);
      targets += run.result.mission->targets_reached;
    }
    // It started at its own start, and ended at its goal or at its last target.
    EXPECT_NEAR(run.result.trajectory.front().x, s.fleet[v].start.position.x, 1e-9);
    const TrajectorySample& last = run.result.trajectory.back();
    Vec2 end = s.fleet[v].goal ? s.fleet[v].goal->position : Vec2{};
    if (!s.fleet[v].goal)
      for (const MissionTarget& t : s.mission->targets)
        if (t.name == run.order.back()) end = t.position;
    EXPECT_LE(distance({last.x, last.y}, end), 8.0 + 1.5);
    makespan = std::max(makespan, run.total_time);
  }
  EXPECT_EQ(targets, 6);
  EXPECT_DOUBLE_EQ(r.makespan, makespan);
}

TEST(FleetSimulation, AFleetOfOneSailsAsTheSingleVesselScenario) {
  // The fleet machinery (own scenario, split step, ship-state hook) changes nothing by itself:
  // a deterministic planner pair sails a fleet of one exactly as the scenario without fleet.
  const std::string single = "format: 1\nname: single\n" + kMap + R"(start: {position: [-250, -250], heading: 0.7854}
goal: {position: [250, 250], tolerance: 8}
ships:
  - {name: S, radius: 3, start: [200, -100], velocity: [-3, 1]}
)";
  const std::string fleet = replaced(replaced(single, "start: {position: [-250, -250], heading: 0.7854}\ngoal: {position: [250, 250], tolerance: 8}\n", ""),
                                     "ships:", "fleet:\n  - {name: V, start: {position: [-250, -250], heading: 0.7854}, goal: {position: [250, 250], tolerance: 8}}\nships:");
  const Scenario a = fromString(single), b = fromString(fleet);
  const SimResult one = usvplan::simulate(a, "astar", "proposed");
  const FleetSimResult many = simulateFleet(b, "astar", "proposed");
  ASSERT_EQ(many.vessels.size(), 1u);
  const SimResult& v = many.vessels.front().result;
  ASSERT_EQ(one.trajectory.size(), v.trajectory.size());
  for (std::size_t i = 0; i < one.trajectory.size(); ++i) {
    EXPECT_EQ(one.trajectory[i].x, v.trajectory[i].x) << i;
    EXPECT_EQ(one.trajectory[i].y, v.trajectory[i].y) << i;
  }
  EXPECT_EQ(one.encounters.size(), v.encounters.size());
  EXPECT_DOUBLE_EQ(many.makespan, one.sailing_time);
}

TEST(FleetSimulation, WithoutAFleetTheOutputsKeepTheirKeys) {
  // Without `fleet:` the scenario, the plan and the run are the single vessel's: no fleet key
  // anywhere, the run's JSON keys as before (the behaviour snapshot compares the bytes).
  const Scenario s = loadScenario(std::string(USVPLAN_SOURCE_DIR) + "/scenarios/scene2-ships.yaml");
  EXPECT_TRUE(s.fleet.empty());
  EXPECT_THROW((void)allocateFleet(s), InputError);
  const SimResult r = usvplan::simulate(s, "astar", "none");
  const nlohmann::json j = simResultToJson(r, &s, SimJsonOptions{false});
  std::vector<std::string> keys;
  for (const auto& [k, value] : j.items()) keys.push_back(k);
  const std::vector<std::string> expected = {"closest_ship_distance", "collision_events", "collisions", "encounters",
                                             "events", "failed_replans", "first_plan", "global", "global_path",
                                             "global_paths", "local", "message", "path_length", "reached_goal",
                                             "replan_times", "replans", "sailing_time", "scenario", "scenario_file",
                                             "seed", "trajectory", "vessel_model"};
  EXPECT_EQ(keys, expected);
}

// ---------------------------------------------------------------------------------------------
// Pictures

/// Pixels of the picture within 0.03 (per channel, RMS) of `c`.
int pixelsNear(const Raster& img, const Rgba& c) {
  int n = 0;
  for (const Rgba& p : img.pixels)
    n += std::sqrt(((p.r - c.r) * (p.r - c.r) + (p.g - c.g) * (p.g - c.g) + (p.b - c.b) * (p.b - c.b)) / 3.0) < 0.03;
  return n;
}

TEST(FleetPictures, EveryVesselInItsOwnColourWithItsTargetsNumbered) {
  const Scenario s = fromString(kFleet);
  const FleetPlan p = planFleet(s, "astar-time", PlanRequest{}, 1);
  const auto dir = test_support::perTestScratch("fleet");
  const std::string png = (dir / "plan.png").string(), svg = (dir / "plan.svg").string();
  drawFleetPlanPictures(s, p, svg, png);
  const Raster img = readPng(png);
  for (std::size_t v = 0; v < 3; ++v)
    EXPECT_GT(pixelsNear(img, palette::fleetColour(v)), 300) << "vessel " << v << " " << cssHex(palette::fleetColour(v));
  // No vessel is drawn in a colour that a fourth vessel would have.
  EXPECT_LT(pixelsNear(img, palette::fleetColour(3)), 20);
  // The targets' numbers are each vessel's visiting order: 1..n per vessel.
  std::ifstream in(svg);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const char* id : {"paths", "markers", "targets", "legend"})
    EXPECT_NE(text.find(std::string("<g id=\"") + id + "\">"), std::string::npos) << id;

  const FleetSimResult r = simulateFleet(s, "astar-time", "proposed");
  const std::string sim_png = (dir / "sim.png").string(), html = (dir / "replay.html").string();
  drawFleetSimulationPictures(s, r, "", sim_png);
  const Raster run = readPng(sim_png);
  for (std::size_t v = 0; v < 3; ++v) EXPECT_GT(pixelsNear(run, palette::fleetColour(v)), 300) << "vessel " << v;
  writeFleetReplayHtml(s, r, html);
  std::ifstream page(html);
  const std::string h((std::istreambuf_iterator<char>(page)), std::istreambuf_iterator<char>());
  const std::string tag = "id=\"replay-data\">";
  const auto b = h.find(tag), e = h.find("</script>", b);
  ASSERT_NE(b, std::string::npos);
  const nlohmann::json d = nlohmann::json::parse(h.substr(b + tag.size(), e - b - tag.size()));
  ASSERT_EQ(d["fleet"].size(), 3u);
  for (std::size_t v = 0; v < 3; ++v) {
    EXPECT_EQ(d["fleet"][v]["name"], s.fleet[v].name);
    EXPECT_EQ(d["fleet"][v]["colour"], cssHex(palette::fleetColour(v)));
    EXPECT_EQ(d["fleet"][v]["t"].size(), r.vessels[v].result.trajectory.size());
  }
  // Each target carries its vessel's colour and its number in that vessel's order.
  for (const auto& t : d["targets"]) {
    bool found = false;
    for (std::size_t v = 0; v < 3; ++v) {
      const auto& order = r.vessels[v].order;
      const auto it = std::find(order.begin(), order.end(), t["name"].get<std::string>());
      if (it == order.end()) continue;
      found = true;
      EXPECT_EQ(t["colour"], cssHex(palette::fleetColour(v)));
      EXPECT_EQ(t["number"], static_cast<int>(it - order.begin()) + 1);
    }
    EXPECT_TRUE(found) << t["name"];
  }
}

// ---------------------------------------------------------------------------------------------
// The command line

TEST(FleetCli, PlanAndSimulateTheSceneOneFleetAndRefuseWhatDoesNotApply) {
  const auto dir = cli_test::scratchDir("fleet-cli");
  const std::string scene = cli_test::quoted(cli_test::kScenes / "fleet-scene1.yaml");
  const cli_test::CliRun plan = cli_test::runCli("plan " + scene + " --planner astar-time --json - --no-timings", dir);
  ASSERT_EQ(plan.code, 0) << plan.err;
  const nlohmann::json j = nlohmann::json::parse(plan.out);
  ASSERT_EQ(j["fleet"].size(), 3u);
  std::vector<std::string> all;
  for (const auto& v : j["fleet"])
    for (const auto& t : v["order"]) all.push_back(t.get<std::string>());
  std::sort(all.begin(), all.end());
  EXPECT_EQ(all.size(), 12u);
  EXPECT_EQ(std::unique(all.begin(), all.end()), all.end());
  EXPECT_TRUE(j["allocation"]["proven_optimal"].get<bool>());
  // The summary names each vessel's order, the makespan and the bound.
  const cli_test::CliRun text = cli_test::runCli("plan " + scene + " --planner astar-time", dir);
  ASSERT_EQ(text.code, 0) << text.err;
  for (const char* words : {"fleet of 3, 12 target(s)", "makespan", "lower bound", "CPU", "  A ", "  B ", "  C "})
    EXPECT_NE(text.out.find(words), std::string::npos) << words << "\n" << text.out;
  // What has no meaning for a fleet is refused with exit 2 and the option's name.
  for (const std::string& args : {"plan " + scene + " --start 0,0", "plan " + scene + " --planner astar,astar-time",
                                  "simulate " + scene + " --csv -", "simulate " + scene + " --export x.gpx"}) {
    const cli_test::CliRun r = cli_test::runCli(args, dir);
    EXPECT_EQ(r.code, 2) << args << ": " << r.err;
  }
}

}  // namespace
}  // namespace usvplan
