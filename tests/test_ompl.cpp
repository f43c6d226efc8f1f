// The OMPL peers (src/global/ompl_planners.cpp): each returns a collision-free path with a finite
// sailing time on a small scene, a seed reproduces a run, and the objective handed to OMPL is
// eq. 6 in the direction of travel (asymmetric in an eddy, +inf against a current the vessel
// cannot stem, with an admissible heuristic).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "../src/global/ompl_planners.hpp"
#include "small_scene.hpp"
#include "usvplan/cost/sailing_time.hpp"
#include "usvplan/global/planner.hpp"
#include "usvplan/data/scenario_loader.hpp"

#ifdef USVPLAN_HAVE_OMPL

namespace usvplan {
namespace {

// 300 m x 300 m, one island between start and goal, one eddy (eq. 1, scene 1's strength scaled).
const std::string kSmallScene = test_support::smallSceneYaml({.name = "ompl-small",
                                                              .start = "{position: [-120, -120], heading: 0.78}",
                                                              .goal = "{position: [120, 120], tolerance: 5}",
                                                              .eddy = "{center: [60, -70], a: [200, 200], core_radius: 40}",
                                                              .island = "[[-20, -20], [20, -20], [20, 20], [-20, 20]]"});

Scenario smallScene() { return loadScenarioFromString(kSmallScene, ".", "ompl-small.yaml"); }

class OmplPlannerTest : public ::testing::TestWithParam<std::string> {};

TEST_P(OmplPlannerTest, ReturnsCollisionFreePathWithFiniteSailingTime) {
  const Scenario s = smallScene();
  auto planner = makeGlobalPlanner(GetParam(), s.params);
  PlanRequest request = PlanRequest::fromScenario(s);
  request.budget.iterations = 1500;
  Rng rng(7);
  const PlanResult r = planner->plan(request, rng);
  ASSERT_TRUE(r.feasible) << r.message;
  EXPECT_EQ(r.planner, GetParam());
  ASSERT_GE(r.path.size(), 2u);
  EXPECT_EQ(r.path.front(), request.start);
  EXPECT_EQ(r.path.back(), request.goal);  // the goal itself, like every usvplan planner
  for (std::size_t i = 1; i < r.path.size(); ++i) {
    EXPECT_TRUE(s.bounds.contains(r.path[i]));
    EXPECT_TRUE(s.inflated_islands.segmentFree(r.path[i - 1], r.path[i])) << "leg " << i;
  }
  EXPECT_TRUE(std::isfinite(r.sailing_time));
  EXPECT_DOUBLE_EQ(r.sailing_time, pathTime(*s.current, r.path, s.vessel.speed));
  EXPECT_DOUBLE_EQ(r.path_length, pathLength(r.path));
  // The straight line crosses the island: the path must be longer than it.
  EXPECT_GT(r.path_length, distance(request.start, request.goal));
  EXPECT_EQ(r.iterations, 1500u);
  EXPECT_GT(r.tree_size, 1u);
}

TEST_P(OmplPlannerTest, SameSeedSamePathOtherSeedOtherPath) {
  const Scenario s = smallScene();
  auto planner = makeGlobalPlanner(GetParam(), s.params);
  PlanRequest request = PlanRequest::fromScenario(s);
  request.budget.iterations = 1500;  // BIT* counts its iterations finer than RRT*: 600 can be too few
  Rng a(3), b(3), c(4);
  const PlanResult ra = planner->plan(request, a);
  const PlanResult rb = makeGlobalPlanner(GetParam(), s.params)->plan(request, b);
  const PlanResult rc = planner->plan(request, c);
  ASSERT_TRUE(ra.feasible && rb.feasible && rc.feasible);
  EXPECT_EQ(ra.path, rb.path);  // bit for bit
  EXPECT_EQ(ra.sailing_time, rb.sailing_time);
  EXPECT_NE(ra.path, rc.path);
}

TEST_P(OmplPlannerTest, RecordsTheTreeWhenAsked) {
  const Scenario s = smallScene();
  PlanRequest request = PlanRequest::fromScenario(s);
  request.budget.iterations = 300;
  request.record_tree = true;
  Rng rng(1);
  const PlanResult r = makeGlobalPlanner(GetParam(), s.params)->plan(request, rng);
  EXPECT_FALSE(r.tree.empty());
  for (const auto& [a, b] : r.tree) EXPECT_TRUE(s.inflated_islands.segmentFree(a, b));
}

INSTANTIATE_TEST_SUITE_P(Peers, OmplPlannerTest,
                         ::testing::Values("ompl-rrtstar", "ompl-informed-rrtstar", "ompl-bitstar"),
                         [](const auto& param_info) {
                           std::string n = param_info.param;
                           for (char& ch : n) if (ch == '-') ch = '_';
                           return n;
                         });

TEST(OmplObjective, IsAsymmetricInAnEddy) {
  const Scenario s = smallScene();
  // A chord 20 m north of the eddy's centre: the counter-clockwise spiral sets west there, so
  // westward is faster. (A chord through the centre would be symmetric: its along-track current
  // is odd about the centre.)
  const Vec2 a{20, -50}, b{100, -50};
  const auto ab = detail::probeOmplObjective(s, a, b);
  const auto ba = detail::probeOmplObjective(s, b, a);
  EXPECT_FALSE(ab.symmetric);
  EXPECT_TRUE(std::isfinite(ab.motion_cost));
  EXPECT_TRUE(std::isfinite(ba.motion_cost));
  EXPECT_GT(std::abs(ab.motion_cost - ba.motion_cost), 0.1);  // seconds, not rounding
  EXPECT_DOUBLE_EQ(ab.motion_cost, legTime(*s.current, a, b, s.vessel.speed));
  EXPECT_DOUBLE_EQ(ba.motion_cost, legTime(*s.current, b, a, s.vessel.speed));
  // The heuristic is symmetric and admissible both ways.
  EXPECT_DOUBLE_EQ(ab.heuristic, ba.heuristic);
  EXPECT_LE(ab.heuristic, ab.motion_cost);
  EXPECT_LE(ba.heuristic, ba.motion_cost);
  EXPECT_GT(ab.heuristic, 0.0);
}

TEST(OmplObjective, CurrentTooStrongIsInfiniteCostNotInvalidMotion) {
  // 12 m/s eastward current, still-water speed 10 m/s: westward legs cannot be sailed.
  const Scenario s = loadScenarioFromString(R"(
format: 1
name: ompl-stream
bounds: [[-100, -100], [100, 100]]
start: {position: [50, 0], heading: 3.14}
goal: {position: [-50, 0], tolerance: 5}
vessel: {speed: 10, max_yaw_rate: 0.8, max_accel: 2, max_yaw_accel: 1.6, radius: 3}
current: {uniform: [12, 0]}
)",
                                            ".", "ompl-stream.yaml");
  const auto west = detail::probeOmplObjective(s, {50, 0}, {-50, 0});
  const auto east = detail::probeOmplObjective(s, {-50, 0}, {50, 0});
  EXPECT_TRUE(std::isinf(west.motion_cost));
  EXPECT_TRUE(west.motion_valid);  // the validator judges geometry only (RRTstar reuses it reversed)
  EXPECT_NEAR(east.motion_cost, 100.0 / 22.0, 1e-9);
  // Heuristic bound: V + 1.1 c_max = 10 + 13.2.
  EXPECT_NEAR(east.heuristic, 100.0 / 23.2, 1e-9);

  // No westward path exists at all: the planners say infeasible instead of returning one.
  PlanRequest request = PlanRequest::fromScenario(s);
  request.budget.iterations = 300;
  for (const char* name : {"ompl-rrtstar", "ompl-informed-rrtstar", "ompl-bitstar"}) {
    Rng rng(1);
    const PlanResult r = makeGlobalPlanner(name, s.params)->plan(request, rng);
    EXPECT_FALSE(r.feasible) << name;
    EXPECT_FALSE(r.message.empty()) << name;
  }
}

TEST(OmplObjective, ValidatorRejectsIslandsAndBounds) {
  const Scenario s = smallScene();
  EXPECT_FALSE(detail::probeOmplObjective(s, {-60, 0}, {60, 0}).motion_valid);  // through the island
  EXPECT_TRUE(detail::probeOmplObjective(s, {-60, 60}, {60, 60}).motion_valid);
  EXPECT_FALSE(detail::probeOmplObjective(s, {0, 0}, {0, 0}).state_valid);       // inside it
  EXPECT_FALSE(detail::probeOmplObjective(s, {0, 60}, {0, 200}).state_valid);    // outside the bounds
}

TEST(OmplPlanners, RefuseStartInsideAnIsland) {
  const Scenario s = smallScene();
  PlanRequest request = PlanRequest::fromScenario(s);
  request.start = {0, 0};
  Rng rng(1);
  const PlanResult r = makeGlobalPlanner("ompl-rrtstar", s.params)->plan(request, rng);
  EXPECT_FALSE(r.feasible);
  EXPECT_NE(r.message.find("start"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace usvplan

#endif  // USVPLAN_HAVE_OMPL
