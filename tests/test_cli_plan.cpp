// End to end: `usvplan plan` writes DESIGN.md's JSON record per planner, exits 1 when a planner
// finds no feasible path, 2 for bad arguments, and caches the reference for --gap.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli_support.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kScene1 = fs::path(USVPLAN_SOURCE_DIR) / "scenarios/scene1-currents.yaml";

namespace cli_test = usvplan::cli_test;
using PlanRun = cli_test::CliRun;
using cli_test::quoted;
using cli_test::slurp;
fs::path scratch() { return cli_test::scratchDir("cli-plan"); }
/// Runs `usvplan plan ARGS` in the scratch folder with stdout and stderr captured.
PlanRun plan(const std::string& args) { return cli_test::runCli("plan " + args, scratch()); }

fs::path writeScenario(const std::string& name, const std::string& body) {
  const fs::path p = scratch() / name;
  std::ofstream(p) << body;
  return p;
}

const char* kVessel = "vessel: {speed: 10, max_yaw_rate: 0.8, max_accel: 2.0, max_yaw_accel: 1.6, radius: 3.0}\n";

TEST(CliPlan, SceneOneJsonToStdoutHasTheContractFields) {
  const PlanRun r = plan(quoted(kScene1) + " --planner coc-rrtstar --seed 3 --iterations 1500 --json -");
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(r.out);  // nothing but JSON on stdout
  ASSERT_TRUE(j.is_object());
  for (const char* key : {"planner", "seed", "feasible", "path", "path_length", "sailing_time", "compute_time",
                          "iterations", "tree_size", "message", "scenario"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["planner"], "coc-rrtstar");
  EXPECT_EQ(j["seed"], 3);
  EXPECT_EQ(j["feasible"], true);
  EXPECT_EQ(j["iterations"], 1500);
  EXPECT_EQ(j["scenario"], "scene1-currents");
  ASSERT_GE(j["path"].size(), 2u);
  EXPECT_EQ(j["path"][0][0].get<double>(), -430.0);
  EXPECT_EQ(j["path"][0][1].get<double>(), -346.0);
  const auto& last = j["path"].back();
  EXPECT_LE(std::hypot(last[0].get<double>() - 355.0, last[1].get<double>() - 400.0), 10.0);
  EXPECT_GT(j["sailing_time"].get<double>(), 50.0);
  EXPECT_LT(j["sailing_time"].get<double>(), 150.0);
  EXPECT_FALSE(j.contains("tree"));
}

TEST(CliPlan, SeveralPlannersGiveAnArrayInOrderAndTheSummaryOtherwise) {
  const PlanRun r = plan(quoted(kScene1) + " --planner rrt,rrtstar --iterations 800 --start -94,-27 --goal 347,-451 --json -");
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_TRUE(j.is_array());
  ASSERT_EQ(j.size(), 2u);
  EXPECT_EQ(j[0]["planner"], "rrt");
  EXPECT_EQ(j[1]["planner"], "rrtstar");
  EXPECT_EQ(j[1]["path"][0][0].get<double>(), -94.0);

  const fs::path file = scratch() / "plan.json";
  const PlanRun text = plan(quoted(kScene1) + " --planner rrt --iterations 800 --tree --json " + quoted(file));
  ASSERT_EQ(text.code, 0) << text.err;
  EXPECT_NE(text.out.find("rrt"), std::string::npos);
  EXPECT_NE(text.out.find("sailing_s"), std::string::npos);
  const json k = json::parse(slurp(file));
  ASSERT_TRUE(k.contains("tree"));
  EXPECT_EQ(k["tree"].size() + 1, k["tree_size"].get<std::size_t>());
}

TEST(CliPlan, WalledInGoalExitsOneWithAMessage) {
  const fs::path s = writeScenario("walled.yaml", std::string("format: 1\nname: walled\n") +
                                                      "bounds: [[-200, -200], [200, 200]]\n"
                                                      "start: {position: [-150, -150], heading: 0}\n"
                                                      "goal: {position: [100, 100], tolerance: 5}\n" +
                                                      kVessel +
                                                      "obstacles:\n  inflation: 1.0\n  static:\n"
                                                      "    - polygon: [[70, 70], [130, 70], [130, 80], [70, 80]]\n"
                                                      "    - polygon: [[70, 120], [130, 120], [130, 130], [70, 130]]\n"
                                                      "    - polygon: [[70, 70], [80, 70], [80, 130], [70, 130]]\n"
                                                      "    - polygon: [[120, 70], [130, 70], [130, 130], [120, 130]]\n");
  const PlanRun r = plan(quoted(s) + " --planner rrt --iterations 1000 --json -");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("no feasible path"), std::string::npos) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["feasible"], false);
  EXPECT_TRUE(j["sailing_time"].is_null());  // +inf is written as null
  EXPECT_TRUE(j["path"].empty());
}

TEST(CliPlan, BadArgumentsExitTwoNamingTheOption) {
  for (const std::string bad : {"--start 1,x", "--start 1", "--goal nan,3", "--start '1,2,3'"}) {
    const PlanRun r = plan(quoted(kScene1) + " " + bad);
    EXPECT_EQ(r.code, 2) << bad;
    EXPECT_NE(r.err.find(bad.substr(0, bad.find(' '))), std::string::npos) << bad << ": " << r.err;
  }
  const PlanRun unknown = plan(quoted(kScene1) + " --planner rrt,warp-drive");
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.err.find("warp-drive"), std::string::npos) << unknown.err;
  const PlanRun island = plan(quoted(kScene1) + " --start -270,-235");  // inside an island
  EXPECT_EQ(island.code, 2);
  EXPECT_NE(island.err.find("--start"), std::string::npos) << island.err;
  EXPECT_EQ(plan(quoted(kScene1) + " --iterations 0").code, 2);
  EXPECT_EQ(plan(quoted(kScene1) + " --time-limit -1").code, 2);
  EXPECT_EQ(plan(quoted(scratch() / "no-such-file.yaml")).code, 2);
}

TEST(CliPlan, GapComparesWithTheCachedReference) {
  const fs::path s = writeScenario("drift.yaml", std::string("format: 1\nname: drift\n") +
                                                     "bounds: [[-100, -100], [100, 100]]\n"
                                                     "start: {position: [-80, -60], heading: 0}\n"
                                                     "goal: {position: [70, 50], tolerance: 5}\n" +
                                                     kVessel + "current: {uniform: [2.0, -1.0]}\n");
  fs::remove_all(scratch() / "out");
  const PlanRun first = plan(quoted(s) + " --planner coc-rrtstar,rrt --gap --json -");
  ASSERT_EQ(first.code, 0) << first.err;
  const json j = json::parse(first.out);
  ASSERT_TRUE(j.is_array());
  const double coc_gap = j[0]["optimality_gap"].get<double>();
  EXPECT_GE(coc_gap, -1e-3);  // nothing sails much faster than the reference
  EXPECT_LE(coc_gap, 0.005);  // straight line in a uniform current: coc-rrtstar finds it
  EXPECT_GE(j[1]["optimality_gap"].get<double>(), coc_gap);
  int cached = 0;
  for (const auto& e : fs::directory_iterator(scratch() / "out/.cache")) cached += e.path().extension() == ".json";
  EXPECT_EQ(cached, 1);
  const PlanRun second = plan(quoted(s) + " --planner coc-rrtstar --gap --json -");
  ASSERT_EQ(second.code, 0) << second.err;
  EXPECT_DOUBLE_EQ(json::parse(second.out)["optimality_gap"].get<double>(), coc_gap);
}

}  // namespace
