// Scenario loader: the canonical scenes load with the right contents, every extension does what
// docs/scenario-format.md says, and defects are refused with the key path that names them.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "scenario_text.hpp"
#include "test_support.hpp"
#include "usvplan/global/sampling_params.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/data/scenario_loader.hpp"

namespace usvplan {
namespace {

const std::string kScenes = std::string(USVPLAN_SOURCE_DIR) + "/scenarios/";

// The valid base of tests/data/bad/*.yaml: each bad file is this with one defect.
const std::string kBase = R"(format: 1
name: bad-example
bounds: [[0, 0], [100, 100]]
start: {position: [10, 10], heading: 0}
goal: {position: [90, 90], tolerance: 5}
vessel: {speed: 2}
current:
  eddies:
    - {center: [30, 70], a: [20, 20], core_radius: 8}
obstacles:
  inflation: 1.2
  static:
    - polygon: [[40, 40], [60, 40], [60, 60], [40, 60]]
ships:
  - {name: A, radius: 2, start: [0, 50], velocity: [1, 0]}
)";

Scenario fromString(const std::string& yaml) { return test_support::scenarioFromText(yaml, "inline.yaml"); }

InputError refusal(const std::string& yaml) { return test_support::scenarioRefusal(yaml, "inline.yaml"); }

using test_support::replaced;

TEST(ScenarioLoader, LoadsScene1WithItsIslandsEddiesAndParameters) {
  const Scenario s = loadScenario(kScenes + "scene1-currents.yaml");
  EXPECT_EQ(s.name, "scene1-currents");
  EXPECT_EQ(s.format, 1);
  EXPECT_EQ(s.bounds.min, Vec2(-500, -500));
  EXPECT_EQ(s.bounds.max, Vec2(500, 500));
  EXPECT_EQ(s.start.position, Vec2(-430, -346));
  EXPECT_DOUBLE_EQ(s.start.heading, 0.7599);
  EXPECT_EQ(s.goal.position, Vec2(355, 400));
  EXPECT_DOUBLE_EQ(s.goal.tolerance, 10.0);
  EXPECT_DOUBLE_EQ(s.vessel.speed, 10.0);
  EXPECT_DOUBLE_EQ(s.vessel.max_yaw_rate, 0.8);
  EXPECT_DOUBLE_EQ(s.vessel.radius, 3.0);
  EXPECT_FALSE(s.vessel.model.enabled);
  EXPECT_EQ(s.islands.size(), 14u);
  EXPECT_EQ(s.inflated_islands.size(), 14u);
  EXPECT_DOUBLE_EQ(s.inflation, 1.3);
  EXPECT_TRUE(s.ships.empty());
  EXPECT_FALSE(s.origin.has_value());

  const auto* field = dynamic_cast<const EddyField*>(s.current.get());
  ASSERT_NE(field, nullptr);
  ASSERT_EQ(field->eddies().size(), 3u);
  const Eddy& e = field->eddies()[2];
  EXPECT_EQ(e.center, Vec2(-418, -81));
  EXPECT_EQ(e.a, Vec2(292, -292));
  EXPECT_DOUBLE_EQ(e.core_radius, 64.0);
  EXPECT_EQ(e.model, EddyModel::Spiral);
  // The field is the sum of the three eddies, nothing else.
  const Vec2 p{100, -50};
  Vec2 sum;
  for (const Eddy& eddy : field->eddies()) sum += eddy.velocity(p);
  EXPECT_EQ(s.current->at(p, 0.0), sum);

  // Eq. 2: the inflated outline is the real one scaled by 1.3 about its centroid.
  const double real = std::abs(polygonArea(s.islands.polygons()[0]));
  const double inflated = std::abs(polygonArea(s.inflated_islands.polygons()[0]));
  EXPECT_NEAR(inflated / real, 1.3 * 1.3, 1e-9);
  EXPECT_EQ(s.islands.polygons()[0].front(), Vec2(252.0, 157.8));

  EXPECT_DOUBLE_EQ(test_support::param(s.params, "current_gain"), 1.2);
  EXPECT_DOUBLE_EQ(test_support::param(s.params, "velocity_weight"), 0.2);
}

TEST(ScenarioLoader, LoadsScene2ShipsOnConstantVelocityInStillWater) {
  const Scenario s = loadScenario(kScenes + "scene2-ships.yaml");
  EXPECT_EQ(s.islands.size(), 8u);
  ASSERT_EQ(s.ships.size(), 3u);
  EXPECT_EQ(s.ships[0].name, "TS1");
  EXPECT_EQ(s.ships[2].name, "TS3");
  EXPECT_DOUBLE_EQ(s.ships[1].radius, 5.0);
  const ShipState st = s.ships[0].at(10.0);
  EXPECT_NEAR(st.position.x, -321.6 + 35.36, 1e-9);
  EXPECT_NEAR(st.position.y, -144.8 - 35.36, 1e-9);
  EXPECT_EQ(s.current->at({123, 45}, 7.0), Vec2{});
  EXPECT_FALSE(s.current->timeVarying());
}

TEST(ScenarioLoader, LoadsScene3TimeVaryingFieldAndWaypointShip) {
  const Scenario s = loadScenario(kScenes + "scene3-dynamic.yaml");
  EXPECT_EQ(s.islands.size(), 12u);
  ASSERT_EQ(s.ships.size(), 4u);
  const auto* field = dynamic_cast<const TimeVaryingEddyField*>(s.current.get());
  ASSERT_NE(field, nullptr);
  EXPECT_TRUE(s.current->timeVarying());
  EXPECT_EQ(field->home().size(), 3u);
  EXPECT_DOUBLE_EQ(field->variation().center_jitter, 10.0);
  EXPECT_DOUBLE_EQ(field->variation().peak_lo, 0.0);
  EXPECT_DOUBLE_EQ(field->variation().peak_hi, 7.0);
  EXPECT_DOUBLE_EQ(field->variation().period, 5.0);
  EXPECT_EQ(field->variation().seed, 3u);

  const Ship& ts3 = s.ships[2];
  EXPECT_EQ(ts3.name, "TS3");
  EXPECT_FALSE(ts3.track.extrapolates());
  EXPECT_EQ(ts3.track.points().size(), 17u);
  EXPECT_EQ(ts3.at(0.0).position, Vec2(394.2, 237.5));
  EXPECT_EQ(ts3.at(1e6).position, Vec2(53.6, -259.6));  // stops at the last waypoint
  const ShipState mid = ts3.at(2.0);                    // on the first leg at 5 m/s
  EXPECT_NEAR(mid.velocity.norm(), 5.0, 1e-9);
}

TEST(ScenarioLoader, BaseOfTheBadFixturesIsValid) {
  const Scenario s = fromString(kBase);
  EXPECT_EQ(s.name, "bad-example");
  EXPECT_EQ(s.islands.size(), 1u);
  EXPECT_EQ(s.ships.size(), 1u);
  EXPECT_EQ(s.file, "inline.yaml");
}

TEST(ScenarioLoader, DefaultsAreTheDocumentedOnes) {
  const Scenario s = fromString(R"(format: 1
bounds: [[0, 0], [100, 100]]
start: {position: [10, 10]}
goal: {position: [90, 40]}
vessel: {speed: 3}
)");
  EXPECT_EQ(s.name, "inline");  // the file's stem
  EXPECT_NEAR(s.start.heading, std::atan2(30.0, 80.0), 1e-12);  // towards the goal
  EXPECT_DOUBLE_EQ(s.goal.tolerance, 10.0);
  EXPECT_DOUBLE_EQ(s.vessel.max_yaw_rate, VesselSpec{}.max_yaw_rate);
  EXPECT_DOUBLE_EQ(s.inflation, 1.0);
  ASSERT_NE(s.current, nullptr);
  EXPECT_EQ(s.current->at({50, 50}, 0.0), Vec2{});
  EXPECT_TRUE(s.islands.empty());
  EXPECT_DOUBLE_EQ(test_support::param(s.params, "step"), SamplingParams{}.step);
}

TEST(ScenarioLoader, EddyModelExtensionSetsEveryEddyAndPerEddyOverrides) {
  const Scenario s = fromString(replaced(kBase, "  eddies:\n    - {center: [30, 70], a: [20, 20], core_radius: 8}\n",
                                         "  eddy_model: lamb-oseen\n  uniform: [0.5, -0.25]\n  eddies:\n"
                                         "    - {center: [30, 70], a: [20, 20], core_radius: 8}\n"
                                         "    - {center: [80, 20], a: [5, -5], core_radius: 4, model: literal}\n"));
  const auto* field = dynamic_cast<const EddyField*>(s.current.get());
  ASSERT_NE(field, nullptr);
  ASSERT_EQ(field->eddies().size(), 2u);
  EXPECT_EQ(field->eddies()[0].model, EddyModel::LambOseen);
  EXPECT_EQ(field->eddies()[1].model, EddyModel::Literal);
  EXPECT_EQ(field->uniform(), Vec2(0.5, -0.25));
  EXPECT_STREQ(eddyModelName(field->eddies()[0].model), "lamb-oseen");
}

TEST(ScenarioLoader, VesselModelAndCircleIslandAndOriginAndPlanner) {
  std::string yaml = replaced(kBase, "vessel: {speed: 2}", "vessel: {speed: 2, model: 3dof, preset: viknes830}");
  yaml = replaced(yaml, "    - polygon: [[40, 40], [60, 40], [60, 60], [40, 60]]",
                  "    - circle: {center: [50, 50], radius: 10}");
  yaml += "origin: {lat: 30.5, lon: -122.25}\nplanner: {step: 12.5, rrt_iterations: 500}\n";
  const Scenario s = fromString(yaml);
  EXPECT_TRUE(s.vessel.model.enabled);
  EXPECT_EQ(s.vessel.model.preset, "viknes830");
  ASSERT_EQ(s.islands.size(), 1u);
  EXPECT_EQ(s.islands.polygons()[0].size(), 72u);
  EXPECT_TRUE(s.islands.inside({59.9, 50}));      // the polygon contains the circle
  EXPECT_FALSE(s.islands.inside({50 + 10.1, 50}));  // and not much more
  ASSERT_TRUE(s.origin.has_value());
  EXPECT_DOUBLE_EQ(s.origin->lat, 30.5);
  EXPECT_DOUBLE_EQ(s.origin->lon, -122.25);
  EXPECT_DOUBLE_EQ(test_support::param(s.params, "step"), 12.5);
  EXPECT_DOUBLE_EQ(test_support::param(s.params, "rrt_iterations"), 500);
}

TEST(ScenarioLoader, MessageIsOneLineWithFileKeyPathProblemAndLine) {
  const InputError e = refusal(replaced(kBase, "vessel: {speed: 2}", "vessel: {speed: -3}"));
  EXPECT_STREQ(e.what(), "inline.yaml: vessel.speed: must be > 0, got -3 (line 6)");
  EXPECT_EQ(e.file(), "inline.yaml");
  EXPECT_EQ(e.key(), "vessel.speed");
}

TEST(ScenarioLoader, KeyPathsNameTheSequenceIndex) {
  std::string yaml = kBase + "  - {name: B, radius: 2, start: [0, 20], velocity: [1, 0]}\n"
                             "  - {name: C, radius: 2, start: [0, 30], velocity: [1, fast]}\n";
  EXPECT_EQ(refusal(yaml).key(), "ships[2].velocity");
  yaml = replaced(kBase, "    - polygon: [[40, 40], [60, 40], [60, 60], [40, 60]]",
                  "    - circle: {center: [50, 50], radius: 1}\n"
                  "    - polygon: [[40, 40], [60, 40], [60, 60], [40, 60]]\n"
                  "    - polygon: [[0, 0], [1, 0], [1, 1]]\n"
                  "    - polygon: [[40, 40], [.nan, 40], [60, 60], [40, 60]]");
  const InputError e = refusal(yaml);
  EXPECT_EQ(e.key(), "obstacles.static[3].polygon[1]");
  EXPECT_NE(e.problem().find("x must be a finite number"), std::string::npos) << e.what();
}

TEST(ScenarioLoader, StartInsideAnIslandNamesTheIsland) {
  std::string yaml = replaced(kBase, "    - polygon: [[40, 40], [60, 40], [60, 60], [40, 60]]",
                              "    - polygon: [[70, 70], [80, 70], [80, 80]]\n"
                              "    - polygon: [[40, 40], [60, 40], [60, 60], [40, 60]]");
  yaml = replaced(yaml, "start: {position: [10, 10]", "start: {position: [61, 50]");  // in the inflated rim only
  const InputError e = refusal(yaml);
  EXPECT_EQ(e.key(), "start.position");
  EXPECT_NE(e.problem().find("inflated island 1"), std::string::npos) << e.what();
  EXPECT_NE(e.problem().find("obstacles.static[1].polygon"), std::string::npos) << e.what();
}

TEST(ScenarioLoader, VariationNeedsEveryEddyWithACore) {
  const std::string yaml = replaced(kBase, "    - {center: [30, 70], a: [20, 20], core_radius: 8}\n",
                                    "    - {center: [30, 70], a: [20, 20], core_radius: 8}\n"
                                    "    - {center: [70, 20], a: [20, 20], core_radius: 0}\n"
                                    "  variation: {peak_speed: [0, 1], period: 5}\n");
  EXPECT_EQ(refusal(yaml).key(), "current.eddies[1].core_radius");
}

TEST(ScenarioLoader, NonFiniteSpellingsAreAllRefused) {
  for (const std::string v : {".nan", ".NaN", ".inf", "-.inf", "+.Inf", "1e999", "-1e400", "nan", "inf"}) {
    const InputError e = refusal(replaced(kBase, "vessel: {speed: 2}", "vessel: {speed: " + v + "}"));
    EXPECT_EQ(e.key(), "vessel.speed") << v;
    EXPECT_NE(e.problem().find("finite"), std::string::npos) << v << ": " << e.what();
  }
}

TEST(ScenarioLoader, NumbersMayUseExponentsAndSigns) {
  const Scenario s = fromString(replaced(kBase, "vessel: {speed: 2}", "vessel: {speed: +2.5e0, radius: 0.}"));
  EXPECT_DOUBLE_EQ(s.vessel.speed, 2.5);
  EXPECT_DOUBLE_EQ(s.vessel.radius, 0.0);
}

TEST(ScenarioLoader, DeepNestingIsRefusedBeforeParsing) {
  const std::string deep = "format: 1\nbounds: " + std::string(10000, '[') + std::string(10000, ']') + "\n";
  const InputError e = refusal(deep);
  EXPECT_NE(e.problem().find("nesting deeper than 64"), std::string::npos) << e.what();
}

TEST(ScenarioLoader, StrayTopLevelCommaIsASyntaxErrorNotAHang) {
  // yaml-cpp 0.7's LoadAll loops forever on these (jbeder/yaml-cpp#1040); found by fuzzing.
  for (const std::string text : {",", "# comment\n,", "[],", "{},", "!,", "&a ,", "format: 1\n...\n,"}) {
    const InputError e = refusal(text);
    EXPECT_NE(e.problem().find("YAML syntax error"), std::string::npos) << text << ": " << e.what();
  }
  const InputError two = refusal(kBase + "---\n" + kBase);
  EXPECT_NE(two.problem().find("more than one YAML document"), std::string::npos) << two.what();
}

TEST(ScenarioLoader, BracketsInCommentsQuotesAndPlainTextAreNotNesting) {
  std::string yaml = "# " + std::string(100, '[') + "\n" + kBase;
  yaml = replaced(yaml, "name: bad-example", "name: x" + std::string(100, '{'));
  yaml += "description: \"" + std::string(100, '[') + "\"\n";
  const Scenario s = fromString(yaml);
  EXPECT_EQ(s.name, "x" + std::string(100, '{'));
  EXPECT_EQ(s.description, std::string(100, '['));
}

TEST(ScenarioLoader, MissingFileIsAnInputError) {
  try {
    loadScenario("/nonexistent/dir/scene.yaml");
    FAIL() << "loaded a file that does not exist";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/dir/scene.yaml");
    EXPECT_NE(e.problem().find("no such file"), std::string::npos);
  }
}

TEST(ScenarioLoader, WithStartGoalMovesAndRevalidates) {
  const Scenario s = fromString(kBase);
  const Scenario moved = s.withStartGoal(Vec2{20, 80}, Vec2{80, 20});
  EXPECT_EQ(moved.start.position, Vec2(20, 80));
  EXPECT_EQ(moved.goal.position, Vec2(80, 20));
  EXPECT_DOUBLE_EQ(moved.start.heading, s.start.heading);
  EXPECT_EQ(s.withStartGoal(std::nullopt, Vec2{80, 20}).start.position, s.start.position);

  try {
    (void)s.withStartGoal(Vec2{50, 50}, std::nullopt);
    FAIL() << "start inside an island accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "--start");
    EXPECT_NE(e.problem().find("inflated island 0"), std::string::npos) << e.what();
  }
  try {
    (void)s.withStartGoal(std::nullopt, Vec2{150, 50});
    FAIL() << "goal outside the bounds accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "--goal");
    EXPECT_NE(e.problem().find("outside the bounds"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace usvplan
