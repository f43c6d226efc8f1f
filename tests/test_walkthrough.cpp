// The walk-throughs of docs/architecture.md, proved: a global planner, a parameter and a critic
// defined entirely in this file, each registered with one line, then found by the registries
// and set and selected from a scenario file, as a user's own part would be.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "usvplan/core/error.hpp"
#include "usvplan/data/scenario_loader.hpp"
#include "usvplan/global/planner.hpp"
#include "usvplan/local/critics.hpp"
#include "usvplan/local/planner.hpp"
#include "usvplan/sim/parameter_catalog.hpp"
#include "usvplan/sim/simulator.hpp"
#include "usvplan/vessel/model.hpp"

namespace usvplan {
namespace {

// ---- a parameter: one row of a group the new planner owns ---------------------------------
#define WALKTHROUGH_PARAMS(X) X(double, walkthrough_detour, 0.0, "m", -500, 500, "sideways offset of the middle waypoint")
USVPLAN_PARAMETERS(WalkthroughParams, "walkthrough", "the test planner of tests/test_walkthrough.cpp", WALKTHROUGH_PARAMS);

// ---- a global planner: start, one waypoint offset sideways by the parameter, goal ----------
class DetourPlanner final : public GlobalPlanner {
 public:
  explicit DetourPlanner(const WalkthroughParams& p) : p_(p) {}
  std::string name() const override { return "walkthrough-detour"; }
  GlobalPlannerTraits traits() const override { return {.deterministic = true}; }

 protected:
  PlanResult solve(const PlanRequest& req, Rng&, const Stopwatch&) override {
    const Vec2 along = req.goal - req.start;
    const Vec2 middle = req.start + along * 0.5 + along.normalized().perp() * p_.walkthrough_detour;
    PlanResult r;
    r.path = {req.start, middle, req.goal};
    r.feasible = true;
    return r;
  }

 private:
  WalkthroughParams p_;
};

// The one registration line (run by registerParts() below).
const GlobalPlannerEntry& registerDetour() {
  return registerGlobalPlanner({"walkthrough-detour", "test: start, an offset midpoint, goal", {&WalkthroughParams::group()},
                                [](const ParamValues& v) { return std::make_unique<DetourPlanner>(WalkthroughParams::from(v)); }});
}

// ---- a critic: prefers samples that turn to port (a deliberately odd taste, easy to see) ----
class PortTurnCritic final : public Critic {
 public:
  explicit PortTurnCritic(const CriticSettings& s) : weight_(s.weight.value_or(1.0)) {}
  const char* name() const override { return "walkthrough-port"; }
  double weight() const override { return weight_; }
  double score(const Candidate& c) const override { return std::max(0.0, c.cmd.r + 1.0); }

 private:
  double weight_;
};

// The one registration line (run by registerParts() below).
const CriticEntry& registerPortCritic() {
  return registerCritic({"walkthrough-port", "test: prefers port turns", false, {},
                         [](const CriticSettings& s) -> std::unique_ptr<Critic> { return std::make_unique<PortTurnCritic>(s); }});
}

/// Registers both parts once per process, when a test of this file first runs (not at static
/// initialisation: the other suites, each run in a process of its own by ctest, must see the
/// library's parts only, e.g. the documented parameter table).
struct Parts {
  const GlobalPlannerEntry& planner;
  const CriticEntry& critic;
};
const Parts& registerParts() {
  static const Parts parts{registerDetour(), registerPortCritic()};
  return parts;
}

const char* kScenario = R"(format: 1
name: walkthrough
bounds: [[-200, -200], [200, 200]]
start: {position: [-150, 0], heading: 0}
goal: {position: [150, 0], tolerance: 10}
vessel: {speed: 5}
planner: {walkthrough_detour: 40}
local_planners:
  port-happy:
    critics:
      - {critic: admissibility}
      - {critic: walkthrough-port, weight: 5}
      - {critic: heading}
)";

TEST(Walkthrough, APlannerDefinedInATestIsFoundByTheRegistry) {
  const Parts& parts = registerParts();
  EXPECT_EQ(&globalPlannerRegistry().get("walkthrough-detour"), &parts.planner);
  EXPECT_TRUE(globalPlannerTraits("walkthrough-detour").deterministic);
  const auto names = globalPlannerNames();
  EXPECT_EQ(names.back(), "walkthrough-detour");
  // A name taken is refused.
  EXPECT_THROW(registerGlobalPlanner({"astar", "", {}, parts.planner.make}), Error);
}

TEST(Walkthrough, ItsParameterIsOneRowFoundByTheCatalogAndSetFromTheScenarioFile) {
  registerParts();
  const ParamInfo* info = findParameter("walkthrough_detour");
  ASSERT_NE(info, nullptr);
  EXPECT_EQ(info->group, "walkthrough");
  EXPECT_EQ(info->unit, "m");
  EXPECT_NE(parameterTableMarkdown().find("`walkthrough_detour`"), std::string::npos);
  const Scenario s = loadScenarioFromString(kScenario, ".", "walkthrough.yaml");
  auto planner = makeGlobalPlanner("walkthrough-detour", s.params);
  Rng rng(1);
  const PlanResult r = planner->plan(voyagePlanRequest(s), rng);
  ASSERT_TRUE(r.feasible) << r.message;
  ASSERT_EQ(r.path.size(), 3u);
  EXPECT_NEAR(r.path[1].y, 40.0, 1e-12);  // the scenario's value, not the default 0
  EXPECT_NEAR(r.path_length, 2.0 * std::hypot(150.0, 40.0), 1e-9);  // the base class's figures
  // The loader checks it like any other parameter.
  const std::string bad = std::string(kScenario).replace(std::string(kScenario).find("40}"), 3, "900}");
  EXPECT_THROW(loadScenarioFromString(bad, ".", "bad.yaml"), InputError);
}

TEST(Walkthrough, ACriticDefinedInATestRunsInAScenarioDefinedLocalPlanner) {
  EXPECT_EQ(&criticRegistry().get("walkthrough-port"), &registerParts().critic);
  const Scenario s = loadScenarioFromString(kScenario, ".", "walkthrough.yaml");
  ASSERT_EQ(s.local_planners.size(), 1u);
  EXPECT_EQ(s.local_planners[0].critics.size(), 3u);
  // Through the simulator, by name at the edge: the own planner with the own critic.
  SimOptions o;
  o.seed = 1;
  const SimResult with_critic = simulate(s, "walkthrough-detour", "port-happy", o);
  EXPECT_EQ(with_critic.global_planner, "walkthrough-detour");
  EXPECT_EQ(with_critic.local_planner, "port-happy");
  EXPECT_FALSE(with_critic.trajectory.empty());
  // Its taste shows in one decision: in open water, heading straight at the lookahead point,
  // plain DWA holds course while the list with the port-loving critic turns to port (r > 0).
  const auto model = makeVesselModel(s.vessel);
  LocalContext ctx;
  ctx.scenario = &s;
  ctx.model = model.get();
  ctx.own.position = s.start.position;
  ctx.own.u = s.vessel.speed;
  ctx.lookahead = s.start.position + Vec2{40, 0};
  ctx.goal = s.goal.position;
  const double r_port = makeLocalPlanner("port-happy", s)->decide(ctx).command.r;
  const double r_plain = makeLocalPlanner("dwa", s)->decide(ctx).command.r;
  EXPECT_GT(r_port, 0.05);
  EXPECT_NEAR(r_plain, 0.0, 1e-9);
}

TEST(Walkthrough, ScenarioCriticListsAreChecked) {
  registerParts();
  auto withList = [](const std::string& list) {
    std::string text = kScenario;
    const auto at = text.find("local_planners:");
    return text.substr(0, at) + "local_planners:\n  mine:\n    critics: " + list + "\n";
  };
  EXPECT_NO_THROW(loadScenarioFromString(withList("[{critic: heading, weight: 0.5}]"), ".", "ok.yaml"));
  EXPECT_THROW(loadScenarioFromString(withList("[{critic: headign}]"), ".", "typo.yaml"), InputError);
  EXPECT_THROW(loadScenarioFromString(withList("[{critic: colregs, weight: 1}]"), ".", "filter.yaml"), InputError);
  EXPECT_THROW(loadScenarioFromString(withList("[]"), ".", "empty.yaml"), InputError);
  std::string shadow = kScenario;
  shadow.replace(shadow.find("port-happy"), 10, "proposed");
  EXPECT_THROW(loadScenarioFromString(shadow, ".", "shadow.yaml"), InputError);
}

}  // namespace
}  // namespace usvplan
