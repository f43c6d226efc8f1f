// Absurd inputs and budgets (docs/reliability.md): huge island counts, ship counts, iteration
// budgets and maps are refused with a clear InputError or handled within the budget; every
// planner honours time_limit and max_nodes; and the JSON of `plan` and `simulate` is identical
// across runs with the same seed.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli_support.hpp"
#include "sim_support.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/core/timer.hpp"
#include "usvplan/global/planner.hpp"
#include "usvplan/data/scenario_loader.hpp"
#include "usvplan/sim/simulator.hpp"

namespace {

namespace fs = std::filesystem;
using namespace usvplan;
using nlohmann::json;

using usvplan::cli_test::kScenes;

std::string header(double side) {
  return "format: 1\nbounds: [[0, 0], [" + std::to_string(side) + ", " + std::to_string(side) +
         "]]\nstart: {position: [5, 5]}\ngoal: {position: [" + std::to_string(side - 10) + ", " +
         std::to_string(side - 10) + "]}\nvessel: {speed: 10}\n";
}

/// `n` small triangles on a square lattice of pitch `pitch` m, clear of the start corner.
std::string islands(int n, double pitch) {
  const int per_row = static_cast<int>(std::ceil(std::sqrt(n)));
  std::string y = "obstacles:\n  inflation: 1.1\n  static:\n";
  for (int k = 0; k < n; ++k) {
    const double x0 = 30 + pitch * (k % per_row), y0 = 30 + pitch * (k / per_row);
    y += "    - polygon: [[" + std::to_string(x0) + ", " + std::to_string(y0) + "], [" + std::to_string(x0 + 8) + ", " +
         std::to_string(y0) + "], [" + std::to_string(x0 + 4) + ", " + std::to_string(y0 + 7) + "]]\n";
  }
  return y;
}

std::string refusal(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

/// CPU seconds past which a run counts as hung: a guard against a planner that ignores its
/// budget (which would spin for hours on 10^9 iterations), not a speed target; generous enough
/// for the ASan + UBSan Debug build on a loaded 2-core machine (28 s seen for the lattice over
/// 100 000 islands, whose rasterisation is not interruptible).
constexpr double kHangGuardCpu = 180.0;

PlanResult planWith(const Scenario& s, const std::string& name, const PlanBudget& budget, double* cpu = nullptr) {
  PlanRequest req = PlanRequest::fromScenario(s);
  req.budget = budget;
  Rng rng(1);
  const Stopwatch sw;
  PlanResult r = makeGlobalPlanner(name, s.params)->plan(req, rng);
  if (cpu) *cpu = sw.cpu();
  return r;
}

// ---------------------------------------------------------------------------------------------
// Budgets: every planner

TEST(Limits, EveryPlannerHonoursTheTimeLimit) {
  // Scene 1 (islands, eddies), an iteration budget no planner can spend: the clock must stop it.
  const Scenario s = loadScenario(kScenes / "scene1-currents.yaml");
  PlanBudget b;
  b.iterations = 1'000'000'000;
  b.time_limit = 0.3;
  for (const std::string& name : globalPlannerNames()) {
    double cpu = 0;
    const PlanResult r = planWith(s, name, b, &cpu);
    // What shows the clock stopped it is the unspent iteration budget below; setup (lattice,
    // tables) and one last expansion or polish step may overrun the limit itself.
    EXPECT_LT(cpu, kHangGuardCpu) << name;
    EXPECT_TRUE(r.feasible || !r.message.empty()) << name;
    if (name != "astar" && name != "astar-bspline") {  // the distance A* finishes before 0.3 s
      EXPECT_LT(r.iterations, *b.iterations) << name;
    }
  }
}

TEST(Limits, EveryPlannerHonoursMaxNodes) {
  const Scenario s = loadScenario(kScenes / "scene1-currents.yaml");
  PlanBudget b;
  b.max_nodes = 60;
  b.iterations = 1'000'000'000;
  b.time_limit = 20;  // a safety net: the node cap must stop them first
  for (const std::string& name : globalPlannerNames()) {
    double cpu = 0;
    const PlanResult r = planWith(s, name, b, &cpu);
    // A lattice expansion adds up to its neighbourhood (the start joins ~120 centres) before the
    // cap is checked; OMPL's BIT* adds a batch of samples; the others stop at the cap.
    EXPECT_LE(r.tree_size, *b.max_nodes + 200) << name;
    EXPECT_LT(cpu, kHangGuardCpu) << name;
    EXPECT_TRUE(!r.feasible || !r.path.empty()) << name;
    EXPECT_TRUE(r.feasible || !r.message.empty()) << name;
  }
}

TEST(Limits, DefaultNodeCapBoundsAHugeIterationBudget) {
  // No time limit and 10^9 iterations: the tree planners stop at kDefaultMaxNodes at the latest
  // (a memory bound). Shown here with a small cap standing in for the default: the same code path.
  const Scenario s = loadScenario(kScenes / "scene2-ships.yaml");
  PlanBudget b;
  b.iterations = 1'000'000'000;
  b.max_nodes = 2000;
  const PlanResult r = planWith(s, "rrtstar", b);
  EXPECT_EQ(r.tree_size, 2000u);
  EXPECT_NE(r.message.find("node limit reached"), std::string::npos) << r.message;
  static_assert(kDefaultMaxNodes >= 100000 && kDefaultMaxNodes <= 10'000'000);
}

// ---------------------------------------------------------------------------------------------
// Absurd inputs

TEST(Limits, TenMillionMetreMap) {
  const Scenario s = loadScenarioFromString(header(1e7), ".", "huge.yaml");
  // The lattice planners would need 4e12 cells: refused, naming the key and the cap.
  for (const char* name : {"astar", "astar-bspline", "astar-time", "reference"}) {
    const std::string why = refusal([&] { planWith(s, name, {}); });
    EXPECT_NE(why.find("cells"), std::string::npos) << name << ": " << why;
    EXPECT_NE(why.find("resolution"), std::string::npos) << name << ": " << why;
  }
  // The tree planners run within their time limit (their current-speed table is bounded).
  PlanBudget b;
  b.time_limit = 0.5;
  for (const std::string& name : globalPlannerNames()) {
    if (name.rfind("astar", 0) == 0 || name == "reference") continue;
    double cpu = 0;
    const PlanResult r = planWith(s, name, b, &cpu);
    EXPECT_LT(cpu, kHangGuardCpu) << name;
    EXPECT_TRUE(r.feasible || !r.message.empty()) << name;
  }
}

TEST(Limits, HundredThousandIslands) {
  const double pitch = 30;
  const std::string yaml = header(10000) + islands(100000, pitch);
  const Stopwatch load;
  const Scenario s = loadScenarioFromString(yaml, ".", "islands.yaml");
  std::cout << "100 000 islands loaded in " << load.cpu() << " s CPU\n";
  ASSERT_EQ(s.islands.size(), 100000u);
  PlanBudget b;
  b.time_limit = 0.5;
  b.iterations = 1'000'000'000;
  for (const char* name : {"astar", "coc-rrtstar", "rrt"}) {
    double cpu = 0;
    const PlanResult r = planWith(s, name, b, &cpu);
    EXPECT_LT(cpu, kHangGuardCpu) << name;  // building the 4e6-cell lattice over 1e5 islands is not interruptible
    EXPECT_TRUE(r.feasible || !r.message.empty()) << name;
    if (std::string(name) != "astar") {
      EXPECT_LT(r.iterations, *b.iterations) << name;  // the clock stopped it
    }
  }
}

TEST(Limits, TenThousandShipsAreRefusedBySimulateWithAClearMessage) {
  std::string yaml = header(2000) + "ships:\n";
  for (int i = 0; i < 10000; ++i)
    yaml += "  - {name: S" + std::to_string(i) + ", radius: 2, start: [" + std::to_string(100 + (i % 100) * 18) + ", " +
            std::to_string(100 + (i / 100) * 18) + "], velocity: [1, 0]}\n";
  const Scenario s = loadScenarioFromString(yaml, ".", "ships.yaml");
  ASSERT_EQ(s.ships.size(), 10000u);
  const std::string why =
      refusal([&] { test_support::simulate({.scenario = &s, .global_planner = "astar", .local_planner = "dwa"}); });
  EXPECT_NE(why.find("ships: 10000 ships over 6000 control steps"), std::string::npos) << why;
  EXPECT_NE(why.find("at most"), std::string::npos) << why;
}

TEST(Limits, OverlongSimulationIsRefused) {
  const Scenario s = loadScenarioFromString(header(500) + "planner: {sim_time_limit: 1000000, control_rate: 1000}\n", ".",
                                            "long.yaml");
  const std::string why =
      refusal([&] { test_support::simulate({.scenario = &s, .global_planner = "astar", .local_planner = "none"}); });
  EXPECT_NE(why.find("planner.sim_time_limit"), std::string::npos) << why;
  EXPECT_NE(why.find("control steps"), std::string::npos) << why;
}

// ---------------------------------------------------------------------------------------------
// The CLI: exit codes and messages

using cli_test::CliRun;
fs::path scratch() { return cli_test::scratchDir("limits"); }
CliRun cli(const std::string& args) { return cli_test::runCli(args, scratch()); }

TEST(LimitsCli, AbsurdInputsGetAMessageAndExitCode) {
  std::ofstream(scratch() / "huge.yaml") << header(1e7);
  const CliRun grid = cli("plan huge.yaml --planner astar");
  EXPECT_EQ(grid.code, 2);
  EXPECT_NE(grid.err.find("planner.grid_resolution"), std::string::npos) << grid.err;
  const CliRun iters = cli("plan '" + (kScenes / "scene1-currents.yaml").string() +
                           "' --planner rrtstar --iterations 1000000000 --time-limit 0.5 --json -");
  EXPECT_TRUE(iters.code == 0 || iters.code == 1) << iters.err;
  EXPECT_NE(json::parse(iters.out)["message"].get<std::string>().find("time limit reached"), std::string::npos);
  // Infeasible: a current twice the vessel's speed flowing from the goal.
  std::ofstream(scratch() / "against.yaml") << header(500) << "current: {uniform: [-14.2, -14.2]}\n";
  const CliRun against = cli("plan against.yaml --planner astar-time,coc-rrtstar");
  EXPECT_EQ(against.code, 1);
  EXPECT_NE(against.err.find("astar-time: no feasible path"), std::string::npos) << against.err;
  EXPECT_NE(against.err.find("coc-rrtstar: no feasible path"), std::string::npos) << against.err;
  const CliRun sim = cli("simulate against.yaml --global astar-time --local dwa");
  EXPECT_EQ(sim.code, 1);
  EXPECT_NE(sim.out.find("no feasible global plan"), std::string::npos) << sim.out << sim.err;
}

// ---------------------------------------------------------------------------------------------
// Determinism

/// Drops every CPU-time field (they measure this machine, not the run).
void dropTimings(json& j) {
  if (j.is_object()) {
    for (const char* k : {"compute_time", "global_compute_time", "local_compute_time", "compute_time_h", "compute_time_2h"})
      j.erase(k);
    for (auto& [k, v] : j.items()) dropTimings(v);
  } else if (j.is_array()) {
    for (auto& v : j) dropTimings(v);
  }
}

/// Runs `args --no-timings` twice: the first run, once both printed the same bytes and neither a
/// CPU-time field.
CliRun untimedTwice(const std::string& args) {
  const CliRun a = cli(args + " --no-timings"), b = cli(args + " --no-timings");
  EXPECT_EQ(a.out, b.out) << args;
  EXPECT_EQ(a.out.find("compute_time"), std::string::npos) << args;
  return a;
}

TEST(Determinism, PlanJsonIsByteIdenticalForTheSameSeed) {
  const std::string args = "plan '" + (kScenes / "scene1-currents.yaml").string() +
                           "' --planner coc-rrtstar,rrtstar,rrt --seed 3 --iterations 600 --json -";
  const CliRun a = untimedTwice(args);
  ASSERT_EQ(a.code, 0) << a.err;
  // With timings, the same once they are removed.
  const CliRun c = cli(args), d = cli(args);
  json jc = json::parse(c.out), jd = json::parse(d.out);
  EXPECT_TRUE(jc[0].contains("compute_time"));
  dropTimings(jc);
  dropTimings(jd);
  EXPECT_EQ(jc.dump(), jd.dump());
  EXPECT_EQ(jc.dump(2) + "\n", a.out);
  // Another seed gives another plan (the comparison can fail).
  const CliRun e = cli("plan '" + (kScenes / "scene1-currents.yaml").string() +
                       "' --planner coc-rrtstar,rrtstar,rrt --seed 4 --iterations 600 --json - --no-timings");
  EXPECT_NE(a.out, e.out);
}

TEST(Determinism, SimulateJsonIsByteIdenticalForTheSameSeed) {
  const std::string args = "simulate '" + (kScenes / "scene2-ships.yaml").string() +
                           "' --global rrtstar --local proposed --seed 2 --iterations 500 --json -";
  const CliRun a = untimedTwice(args);
  ASSERT_EQ(a.code, 0) << a.err;
  const CliRun c = cli(args);
  json jc = json::parse(c.out);
  EXPECT_TRUE(jc.contains("global_compute_time"));
  dropTimings(jc);
  EXPECT_EQ(jc.dump(2) + "\n", a.out);
}

}  // namespace
