// End to end: `usvplan simulate` (DESIGN.md's JSON and CSV contract, exit codes) and
// `usvplan vessel`.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "usvplan/data/geo.hpp"

namespace {

namespace fs = std::filesystem;

namespace cli_test = usvplan::cli_test;
using namespace usvplan::cli_test;
fs::path scratchDir() { return cli_test::scratchDir("cli-simulate"); }
CliRun runCli(const std::string& args) { return cli_test::runCli(args, scratchDir()); }

const std::string kScene1 = quoted(kScenes / "scene1-currents.yaml");

}  // namespace

TEST(CliSimulate, Scene1JsonAndCsvFollowTheContract) {
  const fs::path csv = scratchDir() / "run.csv";
  const CliRun r =
      runCli("simulate " + kScene1 + " --global astar-time --local none --seed 3 --json - --csv " + quoted(csv));
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key : {"global", "local", "seed", "reached_goal", "path_length", "sailing_time", "collisions",
                          "compute_time", "global_compute_time", "local_compute_time", "replans", "trajectory",
                          "encounters", "collision_events", "global_path", "scenario"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["global"], "astar-time");
  EXPECT_EQ(j["local"], "none");
  EXPECT_EQ(j["seed"], 3);
  EXPECT_EQ(j["scenario"], "scene1-currents");
  EXPECT_TRUE(j["reached_goal"].get<bool>());
  EXPECT_EQ(j["collisions"], 0);
  const auto& traj = j["trajectory"];
  ASSERT_GT(traj.size(), 100u);
  EXPECT_EQ(traj[0].size(), 6u);
  EXPECT_DOUBLE_EQ(traj[0][1].get<double>(), -430.0);  // starts at the scenario's start
  EXPECT_DOUBLE_EQ(traj[0][2].get<double>(), -346.0);
  const double planned = j["first_plan"]["sailing_time"].get<double>();
  EXPECT_NEAR(j["sailing_time"].get<double>(), planned, 0.05 * planned);
  // The summary went to stderr, because stdout carries the JSON.
  EXPECT_NE(r.err.find("goal reached"), std::string::npos) << r.err;

  std::istringstream lines(slurp(csv));
  std::string header, first;
  std::getline(lines, header);
  std::getline(lines, first);
  EXPECT_EQ(header, "t,x,y,heading,u,r");
  EXPECT_EQ(first.rfind("0,-430,-346,", 0), 0u) << first;
  std::size_t rows = 1;
  for (std::string line; std::getline(lines, line);) ++rows;
  EXPECT_EQ(rows, traj.size());
}

TEST(CliSimulate, AGeographicScenarioCarriesDegreesBesideMetres) {
  // origin: {lat, lon} puts every output position in WGS84 degrees too (docs/real-data.md).
  const fs::path dir = scratchDir();
  const fs::path scene = dir / "geo.yaml", csv = dir / "geo.csv";
  std::ofstream(scene) << "format: 1\nname: geo\norigin: {lat: 55.2, lon: 10.85}\n"
                          "bounds: [[-300, -300], [300, 300]]\nstart: {position: [-200, 0], heading: 0}\n"
                          "goal: {position: [200, 50], tolerance: 10}\nvessel: {speed: 10}\n";
  const CliRun r = runCli("simulate " + quoted(scene) + " --global astar-time --local none --json - --csv " + quoted(csv));
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["origin"]["lat"], 55.2);
  EXPECT_EQ(j["origin"]["lon"], 10.85);
  const auto& traj = j["trajectory"];
  const auto& geo = j["trajectory_geo"];
  ASSERT_EQ(geo.size(), traj.size());
  const usvplan::LocalProjection proj(usvplan::GeoOrigin{55.2, 10.85});
  for (std::size_t i = 0; i < traj.size(); i += 37) {
    const usvplan::LatLon want = proj.toLatLon({traj[i][1].get<double>(), traj[i][2].get<double>()});
    EXPECT_NEAR(geo[i][0].get<double>(), want.lat, 1e-12);
    EXPECT_NEAR(geo[i][1].get<double>(), want.lon, 1e-12);
  }
  // 200 m west of the origin: the same latitude to a metre, about 0.0031 degrees of longitude west.
  EXPECT_NEAR(geo[0][0].get<double>(), 55.2, 1e-5);
  EXPECT_NEAR(geo[0][1].get<double>(), 10.85 - 200.0 / (111320.0 * std::cos(55.2 * 3.141592653589793 / 180.0)), 2e-5);
  EXPECT_EQ(j["global_path_geo"].size(), j["global_path"].size());
  EXPECT_EQ(j["global_paths_geo"].size(), j["global_paths"].size());
  std::istringstream lines(slurp(csv));
  std::string header, first;
  std::getline(lines, header);
  std::getline(lines, first);
  EXPECT_EQ(header, "t,x,y,heading,u,r,lat,lon");
  std::vector<double> row;
  std::istringstream cells(first);
  for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::stod(cell));
  ASSERT_EQ(row.size(), 8u) << first;
  EXPECT_EQ(row[6], geo[0][0].get<double>());
  EXPECT_EQ(row[7], geo[0][1].get<double>());
  // plan --json too; a scenario in metres only has none of these keys.
  const CliRun p = runCli("plan " + quoted(scene) + " --planner astar --json -");
  ASSERT_EQ(p.code, 0) << p.err;
  const nlohmann::json plan = nlohmann::json::parse(p.out);  // one planner: one object
  ASSERT_TRUE(plan.contains("path_geo")) << p.out;
  EXPECT_EQ(plan["path_geo"].size(), plan["path"].size());
  EXPECT_NEAR(plan["path_geo"][0][0].get<double>(), geo[0][0].get<double>(), 1e-12);
  const CliRun metres = runCli("simulate " + kScene1 + " --global astar --local none --json -");
  ASSERT_EQ(metres.code, 0) << metres.err;
  const nlohmann::json m = nlohmann::json::parse(metres.out);
  EXPECT_FALSE(m.contains("origin") || m.contains("trajectory_geo") || m.contains("global_path_geo"));
}

TEST(CliSimulate, GoalNotReachedInTimeExitsOne) {
  // scene 1 with a 5 s time limit: the run ends far from the goal.
  const fs::path file = scratchDir() / "scene1-short.yaml";
  std::ofstream(file) << slurp(kScenes / "scene1-currents.yaml") << "  sim_time_limit: 5\n";
  const CliRun r = runCli("simulate " + quoted(file) + " --global astar --local none --json -");
  ASSERT_EQ(r.code, 1) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j["reached_goal"].get<bool>());
  EXPECT_NEAR(j["sailing_time"].get<double>(), 5.0, 1e-9);
}

TEST(CliSimulate, BadInputExitsTwoWithOneLine) {
  struct BadRun {
    std::string args;       ///< after "simulate "
    const char* in_error;  ///< what the message names; "" for nothing in particular
  };
  const BadRun cases[] = {
      {kScene1 + " --global astar --local no-such", "--local"},
      {kScene1 + " --global no-such --local none", "no-such"},
      {quoted(scratchDir() / "nowhere.yaml") + " --local none", ""},
      {kScene1 + " --local none --start 1,two", "--start"},
      {kScene1 + " --local none --goal 900,0", "--goal"},
      {kScene1 + " --local none --json - --csv -", ""},
  };
  for (const BadRun& c : cases) {
    const CliRun r = runCli("simulate " + c.args);
    EXPECT_EQ(r.code, 2) << c.args;
    EXPECT_NE(r.err.find(c.in_error), std::string::npos) << c.args << ": " << r.err;
  }
}

TEST(CliSimulate, SameSeedSameOutput) {
  const std::string args =
      "simulate " + kScene1 + " --global coc-rrtstar --iterations 500 --local none --seed 11 --csv -";
  const CliRun a = runCli(args), b = runCli(args);
  ASSERT_EQ(a.code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
}

TEST(CliVessel, PrintsTurningCircleAndStoppingDistance) {
  const CliRun k = runCli("vessel --model kinematic --speed 10");
  ASSERT_EQ(k.code, 0) << k.err;
  EXPECT_NE(k.out.find("turning diameter"), std::string::npos) << k.out;
  EXPECT_NE(k.out.find("stopping distance"), std::string::npos) << k.out;
  EXPECT_NE(k.out.find("25.0000 m"), std::string::npos) << k.out;  // 2u/r = u^2/(2a) = 25 m at 10 m/s
  const CliRun d = runCli("vessel --model 3dof");
  ASSERT_EQ(d.code, 0) << d.err;
  EXPECT_NE(d.out.find("crash-stop distance"), std::string::npos) << d.out;
  EXPECT_NE(d.out.find("viknes830-fast"), std::string::npos) << d.out;
  EXPECT_EQ(runCli("vessel --model hovercraft").code, 2);
  EXPECT_EQ(runCli("vessel --speed -1").code, 2);
  EXPECT_EQ(runCli("vessel --model 3dof --preset dinghy").code, 2);
}
