// End to end: `usvplan check` refuses every malformed file in tests/data/bad/ with exit code 2
// and one stderr line naming the key path, and summarises the canonical scenes with exit 0.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "usvplan/core/rng.hpp"
#include "usvplan/version.hpp"

namespace {

namespace fs = std::filesystem;

const fs::path kBad = fs::path(USVPLAN_SOURCE_DIR) / "tests/data/bad";
namespace cli_test = usvplan::cli_test;
using namespace usvplan::cli_test;
fs::path scratchDir() { return cli_test::scratchDir("cli-check"); }
CliRun runCli(const std::string& args) { return cli_test::runCli(args, scratchDir()); }

struct BadCase {
  const char* file;      ///< in tests/data/bad/
  const char* expected;  ///< substring of stderr: the key path, or the problem for file-level defects
};

// Each fixture is the valid base of test_scenario_loader.cpp (kBase) with one defect.
const BadCase kBadCases[] = {
    {"empty.yaml", "empty file"},
    {"comments-only.yaml", "empty file"},
    {"huge-number.yaml", "vessel.speed: must be a finite number, got 1e999"},
    {"nan.yaml", "start.position: x must be a finite number, got .nan"},
    {"inf-core-radius.yaml", "current.eddies[0].core_radius: must be a finite number, got .inf"},
    {"unknown-top-key.yaml", "vesel: unknown key; did you mean vessel?"},
    {"unknown-nested-key.yaml", "vessel.max_yaw_rte: unknown key"},
    {"unknown-deep-key.yaml", "obstacles.static[0].polgon: unknown key"},
    {"wrong-type-speed.yaml", "vessel.speed: expected a number"},
    {"wrong-type-bounds.yaml", "bounds: expected a sequence"},
    {"quoted-number.yaml", "vessel.speed: expected a number, got the quoted text"},
    {"negative-speed.yaml", "vessel.speed: must be > 0, got -3"},
    {"format-2.yaml", "format: unsupported format 2"},
    {"missing-format.yaml", "format: missing"},
    {"start-in-island.yaml", "start.position: (50, 50) is inside inflated island 0"},
    {"start-in-inflated-rim.yaml", "start.position: (39, 50) is inside inflated island 0"},
    {"goal-outside-bounds.yaml", "goal.position: (90, 120) is outside the bounds"},
    {"goal-tolerance-zero.yaml", "goal.tolerance: must be > 0"},
    {"polygon-two-points.yaml", "obstacles.static[0].polygon: needs at least 3 vertices, got 2"},
    {"polygon-bowtie.yaml", "obstacles.static[0].polygon: outline crosses itself"},
    {"polygon-collinear.yaml", "obstacles.static[0].polygon: has zero area"},
    {"polygon-vertex-3d.yaml", "obstacles.static[0].polygon[1]: expected [x, y]"},
    {"circle-negative-radius.yaml", "obstacles.static[0].circle.radius: must be > 0"},
    {"inflation-below-one.yaml", "obstacles.inflation: must be >= 1"},
    {"bounds-reversed.yaml", "bounds: xmin must be < xmax"},
    {"peak-speed-unordered.yaml", "current.variation.peak_speed: must be [lo, hi] with lo <= hi"},
    {"period-zero.yaml", "current.variation.period: must be > 0"},
    {"variation-without-core.yaml", "current.eddies[0].core_radius: must be > 0 when current.variation"},
    {"seed-negative.yaml", "current.variation.seed: expected a non-negative integer"},
    {"eddy-model-unknown.yaml", "current.eddy_model: expected one of spiral, literal, lamb-oseen"},
    {"grid-missing-file.yaml", "current.grid: "},                      // the NetCDF file is not there
    {"coastlines-not-a-list.yaml", "coastlines: expected a sequence"},
    {"ship-without-motion.yaml", "ships[0]: needs its motion"},
    {"ship-start-without-velocity.yaml", "ships[0].velocity: missing"},
    {"ship-both-motions.yaml", "ships[0]: give either start + velocity"},
    {"ship-no-waypoints.yaml", "ships[0].waypoints: needs at least 1 waypoint"},
    {"ship-speed-zero.yaml", "ships[0].speed: must be > 0"},
    {"empty-ship-name.yaml", "ships[0].name: must not be empty"},
    {"duplicate-ship-names.yaml", "ships[2].name: duplicate ship name \"A\" (also at ships[0].name)"},
    {"duplicate-key.yaml", "vessel.speed: duplicate key"},
    {"planner-unknown-key.yaml", "planner.curent_gain: unknown planner parameter; did you mean current_gain?"},
    {"planner-out-of-range.yaml", "planner.goal_bias: must be in [0, 1], got 1.5"},
    {"planner-not-whole.yaml", "planner.rrt_iterations: must be a whole number"},
    {"heading-in-degrees.yaml", "start.heading: must be in [-2pi, 2pi]"},
    {"vessel-model-unknown.yaml", "vessel.model: expected one of kinematic, 3dof"},
    {"vessel-preset-unknown.yaml", "vessel.preset: expected one of viknes830, viknes830-fast, telemetron"},
    {"vessel-preset-without-3dof.yaml", "vessel.preset: applies to the 3-DOF model only"},
    {"missing-vessel.yaml", "vessel: missing"},
    {"origin-latitude.yaml", "origin.lat: must be in [-90, 90]"},
    {"tab-indent.yaml", "tab character in the indentation of line 13"},
    {"syntax-unclosed-bracket.yaml", "YAML syntax error at line 4"},
    {"syntax-bad-indent.yaml", "YAML syntax error at line 12"},
    {"two-documents.yaml", "holds more than one YAML document"},
    {"stray-comma.yaml", "YAML syntax error at line 3, column 1: unexpected ','"},  // yaml-cpp 0.7 alone loops forever
    {"top-level-sequence.yaml", "expected a mapping of scenario keys at the top level"},
};

void expectRefused(const fs::path& file, const std::string& expected) {
  const CliRun r = runCli("check " + quoted(file));
  EXPECT_EQ(r.code, 2) << file << "\nstderr: " << r.err;
  // One line: "usvplan: FILE: KEY.PATH: problem".
  EXPECT_EQ(r.err.rfind("usvplan: " + file.string() + ": ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(expected), std::string::npos) << file << "\nexpected: " << expected << "\nstderr:   " << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(CliCheck, RefusesEveryMalformedFixtureNamingTheKey) {
  for (const BadCase& c : kBadCases) expectRefused(kBad / c.file, c.expected);
}

TEST(CliCheck, EveryFixtureIsInTheTable) {
  std::size_t on_disk = 0;
  for (const auto& entry : fs::directory_iterator(kBad)) {
    if (entry.path().extension() != ".yaml") continue;
    ++on_disk;
    const std::string name = entry.path().filename().string();
    const bool listed = std::any_of(std::begin(kBadCases), std::end(kBadCases), [&](const BadCase& c) { return name == c.file; });
    EXPECT_TRUE(listed) << name << " has no row in kBadCases";
  }
  EXPECT_EQ(on_disk, std::size(kBadCases));
}

TEST(CliCheck, RefusesGeneratedHostileFiles) {
  const fs::path dir = scratchDir();
  {  // 10 000 nested flow sequences: yaml-cpp would recurse 10 000 deep
    std::ofstream(dir / "deep-flow.yaml") << "format: 1\nbounds: " << std::string(10000, '[') << std::string(10000, ']') << '\n';
    expectRefused(dir / "deep-flow.yaml", "nesting deeper than 64 levels at line 2");
  }
  {  // 10 000 nested block sequences on one line
    std::string dashes;
    for (int i = 0; i < 10000; ++i) dashes += "- ";
    std::ofstream(dir / "deep-block.yaml") << "format: 1\nships:\n" << dashes << "x\n";
    expectRefused(dir / "deep-block.yaml", "nesting deeper than 64 levels at line 3");
  }
  {  // 10 000 nested flow mappings
    std::string text = "format: 1\nplanner: ";
    for (int i = 0; i < 10000; ++i) text += "{a: ";
    text += "1" + std::string(10000, '}') + "\n";
    std::ofstream(dir / "deep-map.yaml") << text;
    expectRefused(dir / "deep-map.yaml", "nesting deeper than 64 levels");
  }
  {  // binary garbage, reproducible
    usvplan::Rng rng(20240611);
    std::string bytes(4096, '\0');
    for (char& b : bytes) b = static_cast<char>(rng.below(256));
    std::ofstream(dir / "garbage.yaml", std::ios::binary) << bytes;
    expectRefused(dir / "garbage.yaml", "binary data, not YAML text");
  }
  {  // text that is not UTF-8
    std::ofstream(dir / "latin1.yaml", std::ios::binary) << "format: 1\nname: caf\xe9\n";
    expectRefused(dir / "latin1.yaml", "not UTF-8 text (invalid byte at line 2)");
  }
  expectRefused(dir / "does-not-exist.yaml", "cannot open: no such file");
  expectRefused(dir, "not a regular file");
}

TEST(CliCheck, SummarisesScene1AsJson) {
  const fs::path json_file = scratchDir() / "scene1.json";
  const CliRun r = runCli("check " + quoted(kScenes / "scene1-currents.yaml") + " --json " + quoted(json_file));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_NE(r.out.find("islands   14, inflation 1.3"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(slurp(json_file));
  EXPECT_EQ(j.at("valid"), true);
  EXPECT_EQ(j.at("name"), "scene1-currents");
  EXPECT_EQ(j.at("islands"), 14);
  EXPECT_DOUBLE_EQ(j.at("inflation").get<double>(), 1.3);
  EXPECT_EQ(j.at("ships").size(), 0u);
  EXPECT_EQ(j.at("current").at("eddies"), 3);
  EXPECT_DOUBLE_EQ(j.at("current").at("grid_spacing").get<double>(), 5.0);
  const double strongest = j.at("current").at("strongest").at("speed").get<double>();
  EXPECT_GT(strongest, 0.0);
  EXPECT_LT(strongest, 10.0);  // the eddies' peaks are about 6.5 m/s; their sum stays below the vessel
  EXPECT_EQ(j.at("current").at("exceeds_vessel_speed"), false);
  // (-430, -346) -> (355, 400)
  const auto& line = j.at("straight_line");
  EXPECT_NEAR(line.at("length").get<double>(), std::hypot(785.0, 746.0), 1e-9);
  EXPECT_NEAR(line.at("still_water_time").get<double>(), std::hypot(785.0, 746.0) / 10.0, 1e-9);
  ASSERT_TRUE(line.at("sailing_time").is_number());
  EXPECT_GT(line.at("sailing_time").get<double>(), 0.0);
  EXPECT_EQ(line.at("blocked"), true);  // the straight line cuts an inflated island
  EXPECT_FALSE(line.at("blocking_islands").empty());
}

TEST(CliCheck, JsonToStdoutAndTheOtherScenes) {
  const CliRun r = runCli("check " + quoted(kScenes / "scene3-dynamic.yaml") + " --json -");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);  // stdout is the JSON alone
  EXPECT_EQ(j.at("islands"), 12);
  EXPECT_EQ(j.at("current").at("kind"), "time-varying eddies");
  EXPECT_DOUBLE_EQ(j.at("current").at("variation").at("period").get<double>(), 5.0);
  ASSERT_EQ(j.at("ships").size(), 4u);
  EXPECT_EQ(j.at("ships")[2].at("motion"), "waypoints");
  EXPECT_NEAR(j.at("ships")[2].at("speed").get<double>(), 5.0, 1e-9);

  const CliRun r2 = runCli("check " + quoted(kScenes / "scene2-ships.yaml"));
  EXPECT_EQ(r2.code, 0) << r2.err;
  EXPECT_NE(r2.out.find("TS2"), std::string::npos) << r2.out;
}

TEST(CliCheck, InfeasibleStraightLineIsNullInJson) {
  // A 3 m/s cross-current everywhere against a 2 m/s vessel: no heading holds the track.
  const fs::path file = scratchDir() / "strong-cross-current.yaml";
  std::ofstream(file) << "format: 1\nbounds: [[0, 0], [100, 100]]\nstart: {position: [10, 50]}\n"
                         "goal: {position: [90, 50]}\nvessel: {speed: 2}\ncurrent: {uniform: [0, 3]}\n";
  const fs::path json_file = scratchDir() / "strong.json";
  const CliRun r = runCli("check " + quoted(file) + " --json " + quoted(json_file));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("in the current infeasible"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("warning"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(slurp(json_file));
  EXPECT_TRUE(j.at("straight_line").at("sailing_time").is_null());
  EXPECT_EQ(j.at("straight_line").at("feasible"), false);
  EXPECT_EQ(j.at("current").at("exceeds_vessel_speed"), true);
  EXPECT_EQ(j.at("current").at("kind"), "uniform");
}

// The version comes from project() in CMakeLists.txt through the generated usvplan/version.hpp,
// nowhere else: the CLI reports what the headers (and the package) say.
TEST(CliVersion, ReportsTheProjectVersion) {
  const CliRun r = cli_test::runCli("--version", scratchDir());
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.substr(0, r.out.find('\n')), std::string("usvplan ") + USVPLAN_VERSION);
  EXPECT_EQ(std::string(usvplan::kVersion), std::to_string(USVPLAN_VERSION_MAJOR) + "." +
                                                std::to_string(USVPLAN_VERSION_MINOR) + "." +
                                                std::to_string(USVPLAN_VERSION_PATCH));
}

}  // namespace
