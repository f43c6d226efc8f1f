// The robustness runner (study/robust.hpp, `usvplan robust`): the generator is deterministic
// and produces all three kinds of scenario, the invariant checks catch broken results (each
// checker is shown to fail on a fabricated bad result), a short run finds no violation, and
// LongRobust runs 1000 scenarios.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string>

#include "cli_support.hpp"
#include "sim_support.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/cost/sailing_time.hpp"
#include "usvplan/data/scenario_loader.hpp"
#include "usvplan/sim/simulator.hpp"
#include "usvplan/study/robust.hpp"

namespace {

namespace fs = std::filesystem;
using namespace usvplan;
using study::Violation;

const char* kBox =
    "format: 1\n"
    "bounds: [[0, 0], [200, 200]]\n"
    "start: {position: [10, 100], heading: 0}\n"
    "goal: {position: [190, 100], tolerance: 5}\n"
    "vessel: {speed: 10, radius: 2}\n"
    "current: {uniform: [0.5, 0.2]}\n"
    "obstacles: {inflation: 1.2, static: [{polygon: [[90, 90], [110, 90], [110, 110], [90, 110]]}]}\n";

Scenario box(const std::string& extra = "") { return loadScenarioFromString(std::string(kBox) + extra, ".", "box.yaml"); }

/// A feasible result with the figures a planner would report for `path`.
PlanResult honest(const Scenario& s, std::vector<Vec2> path) {
  PlanResult r;
  r.planner = "fabricated";
  r.feasible = true;
  r.path = std::move(path);
  r.path_length = pathLength(r.path);
  r.sailing_time = pathTime(*s.current, r.path, s.vessel.speed);
  return r;
}

std::set<std::string> kinds(const std::vector<Violation>& vs) {
  std::set<std::string> k;
  for (const Violation& v : vs) k.insert(v.kind);
  return k;
}

std::string describe(const study::RobustSummary& s) {
  std::string out;
  for (const auto& v : s.violations)
    out += "scenario " + std::to_string(v.index) + " [" + v.violation.run + "] " + v.violation.kind + ": " +
           v.violation.detail + "\n" + v.yaml + "\n";
  return out;
}

// ---------------------------------------------------------------------------------------------
// The checkers can fail

TEST(RobustCheck, HonestDetourPasses) {
  const Scenario s = box();
  const PlanRequest req = PlanRequest::fromScenario(s);
  const auto v = study::checkPlan(s, req, honest(s, {{10, 100}, {100, 130}, {190, 100}}), "t");
  EXPECT_TRUE(v.empty()) << v.front().kind << ": " << v.front().detail;
}

TEST(RobustCheck, PathThroughAnIslandIsCaught) {
  const Scenario s = box();
  const PlanRequest req = PlanRequest::fromScenario(s);
  const auto v = study::checkPlan(s, req, honest(s, {{10, 100}, {190, 100}}), "t");
  EXPECT_EQ(kinds(v), std::set<std::string>{"leg-in-island"});
  // Through the inflated rim only (the real island is 90...110; inflated by 1.2 it is 88...112).
  const auto rim = study::checkPlan(s, req, honest(s, {{10, 100}, {100, 111}, {190, 100}}), "t");
  EXPECT_EQ(kinds(rim), std::set<std::string>{"leg-in-island"});
}

TEST(RobustCheck, WrongFiguresAndEndsAreCaught) {
  const Scenario s = box();
  const PlanRequest req = PlanRequest::fromScenario(s);
  const std::vector<Vec2> good{{10, 100}, {100, 130}, {190, 100}};
  PlanResult longer = honest(s, good);
  longer.path_length *= 1.01;
  EXPECT_EQ(kinds(study::checkPlan(s, req, longer, "t")), std::set<std::string>{"length-mismatch"});
  PlanResult faster = honest(s, good);
  faster.sailing_time *= 0.99;
  EXPECT_EQ(kinds(study::checkPlan(s, req, faster, "t")), std::set<std::string>{"time-mismatch"});
  PlanResult inf = honest(s, good);
  inf.sailing_time = kInfinity;
  EXPECT_EQ(kinds(study::checkPlan(s, req, inf, "t")), std::set<std::string>{"infinite-time-feasible"});
  EXPECT_EQ(kinds(study::checkPlan(s, req, honest(s, {{10, 100}, {100, 130}, {180, 100}}), "t")),
            std::set<std::string>{"path-goal"});
  EXPECT_EQ(kinds(study::checkPlan(s, req, honest(s, {{12, 100}, {100, 130}, {190, 100}}), "t")),
            std::set<std::string>{"path-start"});
  EXPECT_EQ(kinds(study::checkPlan(s, req, honest(s, {{10, 100}, {100, 201}, {190, 100}}), "t")),
            std::set<std::string>{"path-outside-bounds"});
  PlanResult silent;
  silent.feasible = false;
  EXPECT_EQ(kinds(study::checkPlan(s, req, silent, "t")), std::set<std::string>{"infeasible-without-message"});
  silent.message = "no route";
  EXPECT_TRUE(study::checkPlan(s, req, silent, "t").empty());
}

TEST(RobustCheck, NonFiniteJsonIsCaughtAndNullIsNot) {
  nlohmann::json j = {{"a", 1.5}, {"b", nullptr}, {"c", {1.0, 2.0}}};
  EXPECT_TRUE(study::checkJsonFinite(j, "t").empty());
  j["c"][1] = std::numeric_limits<double>::quiet_NaN();
  const auto v = study::checkJsonFinite(j, "t");
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].kind, "non-finite-json");
  EXPECT_NE(v[0].detail.find("$.c[1]"), std::string::npos) << v[0].detail;
}

TEST(RobustCheck, CollisionRecountAgreesAndCatchesAMiscount) {
  // A ship sailing straight at the own ship along the start-goal line: the plain path
  // follower ("none") runs into it.
  const Scenario s = loadScenarioFromString(
      "format: 1\nbounds: [[0, 0], [400, 200]]\nstart: {position: [10, 100], heading: 0}\n"
      "goal: {position: [390, 100], tolerance: 5}\nvessel: {speed: 10, radius: 2}\n"
      "ships: [{name: T, radius: 4, start: [300, 100], velocity: [-5, 0]}]\nplanner: {sim_time_limit: 60}\n",
      ".", "headon.yaml");
  test_support::NamedRun req{.scenario = &s, .global_planner = "astar", .local_planner = "none"};
  SimResult r = test_support::simulate(req);
  ASSERT_GE(r.collisions, 1) << r.message;
  EXPECT_EQ(study::recountCollisions(s, r.trajectory), r.collisions);
  EXPECT_TRUE(study::checkSimulation(s, r, "t").empty()) << study::checkSimulation(s, r, "t").front().detail;

  SimResult miscounted = r;
  miscounted.collisions += 1;
  EXPECT_EQ(kinds(study::checkSimulation(s, miscounted, "t")).count("collision-recount"), 1u);
  SimResult lost = r;
  lost.collision_events.clear();
  lost.collisions = 0;
  EXPECT_EQ(kinds(study::checkSimulation(s, lost, "t")).count("collision-recount"), 1u);
  SimResult nan = r;
  nan.trajectory[3].y = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(kinds(study::checkSimulation(s, nan, "t")).count("non-finite-trajectory"), 1u);
  SimResult missed = r;  // it reached the goal: claiming it did not must be caught
  ASSERT_TRUE(r.reached_goal) << r.message;
  missed.reached_goal = false;
  EXPECT_EQ(kinds(study::checkSimulation(s, missed, "t")).count("missed-arrival"), 1u);
}

// ---------------------------------------------------------------------------------------------
// The generator

TEST(RobustGenerator, DeterministicBySeedAndIndex) {
  for (std::uint64_t i = 0; i < 20; ++i) {
    EXPECT_EQ(study::generateScenario(7, i).yaml, study::generateScenario(7, i).yaml);
    EXPECT_NE(study::generateScenario(7, i).yaml, study::generateScenario(8, i).yaml);
  }
  EXPECT_NE(study::generateScenario(7, 0).yaml, study::generateScenario(7, 1).yaml);
}

TEST(RobustGenerator, EveryIntentAppearsAndTheLoaderAgreesWithIt) {
  std::map<study::ScenarioIntent, int> seen;
  std::set<std::string> defects;
  for (std::uint64_t i = 0; i < 300; ++i) {
    const auto g = study::generateScenario(3, i);
    ++seen[g.intent];
    if (g.intent == study::ScenarioIntent::Refused) {
      defects.insert(g.defect);
      EXPECT_THROW(loadScenarioFromString(g.yaml, ".", "g.yaml"), InputError) << g.defect << "\n" << g.yaml;
    } else {
      EXPECT_NO_THROW(loadScenarioFromString(g.yaml, ".", "g.yaml")) << g.yaml;
    }
  }
  EXPECT_GT(seen[study::ScenarioIntent::Valid], 200);
  EXPECT_GT(seen[study::ScenarioIntent::Refused], 5);
  EXPECT_GT(seen[study::ScenarioIntent::Infeasible], 5);
  EXPECT_GE(defects.size(), 6u);
}

// ---------------------------------------------------------------------------------------------
// Runs

TEST(Robust, ShortRunFindsNoViolation) {
  study::RobustOptions o;
  o.seed = 1;
  o.count = 15;
  o.simulate_every = 8;  // two of the scenarios, with every local planner
  const auto s = study::runRobustness(o);
  EXPECT_EQ(s.scenarios, 15u);
  EXPECT_GT(s.plan_runs, 15u * 5u);
  EXPECT_GT(s.sim_runs, 0u);
  EXPECT_GT(s.feasible_plans, 0u);
  EXPECT_TRUE(s.violations.empty()) << describe(s);
}

TEST(Robust, InfeasibleScenariosAreReportedInfeasible) {
  // Find a few deliberately infeasible scenarios and run just those.
  std::vector<std::uint64_t> idx;
  for (std::uint64_t i = 0; idx.size() < 3 && i < 500; ++i)
    if (study::generateScenario(11, i).intent == study::ScenarioIntent::Infeasible) idx.push_back(i);
  ASSERT_EQ(idx.size(), 3u);
  for (std::uint64_t i : idx) {
    study::RobustOptions o;
    o.seed = 11;
    o.first = i;
    o.count = 1;
    o.simulate_every = 1;
    o.locals = {"dwa"};
    const auto s = study::runRobustness(o);
    EXPECT_EQ(s.feasible_plans, 0u) << i;
    EXPECT_GT(s.infeasible_plans, 5u);
    EXPECT_EQ(s.goals_reached, 0u);
    EXPECT_TRUE(s.violations.empty()) << describe(s);
  }
}

TEST(Robust, SameSeedSameSummary) {
  study::RobustOptions o;
  o.seed = 5;
  o.count = 4;
  o.simulate_every = 0;
  o.reference_every = 0;
  const auto a = study::runRobustness(o), b = study::runRobustness(o);
  EXPECT_EQ(a.plan_runs, b.plan_runs);
  EXPECT_EQ(a.feasible_plans, b.feasible_plans);
  EXPECT_EQ(a.refused, b.refused);
  EXPECT_EQ(a.by_kind, b.by_kind);
}

using cli_test::CliRun;
CliRun cli(const std::string& args) { return cli_test::runCli(args, cli_test::scratchDir("robust")); }

TEST(RobustCli, SummaryAndExitCodes) {
  const CliRun ok = cli("robust --count 3 --seed 4 --simulate-every 0 --planners astar,rrt --out rob");
  EXPECT_EQ(ok.code, 0) << ok.out << ok.err;
  EXPECT_NE(ok.out.find("scenarios   3"), std::string::npos) << ok.out;
  EXPECT_NE(ok.out.find("violations  0"), std::string::npos) << ok.out;
  EXPECT_NE(ok.out.find("violations.jsonl"), std::string::npos) << ok.out;
  const CliRun unknown = cli("robust --count 1 --planners astar,nope");
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.err.find("unknown global planner 'nope'"), std::string::npos) << unknown.err;
  const CliRun zero = cli("robust --count 0");
  EXPECT_EQ(zero.code, 2) << zero.err;
}

// ---------------------------------------------------------------------------------------------
// Long: 1000 scenarios (label long: excluded from the default run).

TEST(LongRobust, ThousandScenarios) {
  study::RobustOptions o;
  o.seed = 20240901;
  o.count = 1000;
  const auto s = study::runRobustness(o);
  std::cout << "LongRobust: " << s.scenarios << " scenarios, " << s.refused << " refused, " << s.plan_runs
            << " plans (" << s.feasible_plans << " feasible), " << s.sim_runs << " simulations, " << s.time_limit_stops
            << " time-limit stops, " << s.cpu_seconds << " s CPU\n";
  EXPECT_TRUE(s.violations.empty()) << describe(s);
}

}  // namespace
