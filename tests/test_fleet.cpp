// A fleet (docs/fleet.md): the `fleet:` key and its refusals, the allocation through the
// scenario path against brute force, the plan and the simulation of several vessels that are
// traffic to each other (head-on: both to starboard), determinism, and the scenarios without a
// fleet left as they were.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "mission_support.hpp"
#include "test_support.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/data/scenario_loader.hpp"
#include "usvplan/mission/fleet.hpp"
#include "usvplan/report/fleet_json.hpp"
#include "usvplan/sim/fleet.hpp"

namespace usvplan {
namespace {

Scenario fromString(const std::string& yaml) { return loadScenarioFromString(yaml, ".", "fleet.yaml"); }

InputError refusal(const std::string& yaml) {
  return test_support::thrownInputError([&] { (void)fromString(yaml); }, yaml);
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// Three vessels, six targets, one island, still water: small enough to plan in milliseconds.
const std::string kFleet = R"(format: 1
name: fleet-test
bounds: [[-300, -300], [300, 300]]
vessel: {speed: 5, radius: 2}
obstacles:
  inflation: 1.2
  static:
    - polygon: [[-30, -30], [30, -30], [30, 30], [-30, 30]]
fleet:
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

}  // namespace
}  // namespace usvplan
