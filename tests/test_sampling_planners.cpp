// rrt, rrtstar and coc-rrtstar (src/global/sampling_planner.hpp, coc_rrtstar.hpp): valid paths on
// scene 1 for the paper's start/goal pairs, the closed-form optimum in a uniform current,
// determinism by seed, and the parts on their own: the k-d tree, OCConstraints (Algorithm 3),
// the virtual field's angle (eqs. 10-11), eq. 8's ratio sum, SOCMFSample's reach (eqs. 12-13)
// and the asymmetric sailing-time cost. Long* suites reproduce docs/coc-rrtstar.md's table.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "../src/global/coc_rrtstar.hpp"
#include "../src/global/rrt_tree.hpp"
#include "../src/global/sampling_planner.hpp"
#include "scene_one.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/cost/sailing_time.hpp"
#include "usvplan/global/planner.hpp"

namespace {

using namespace usvplan;
using detail::PlanningTree;

Scenario sceneOne() { return test_support::sceneOne("scene1-in-code"); }

struct Pair {
  Vec2 start, goal;
};
/// Scene 1's own pair (Table 4) and the three of Table 5.
const std::vector<Pair> kPairs = {{{-430, -346}, {355, 400}},
                                  {{-94, -27}, {347, -451}},
                                  {{181, -419}, {-84, 103}},
                                  {{400, -400}, {-400, 400}}};

Scenario withPair(Scenario s, const Pair& p) {
  s.start.position = p.start;
  s.goal.position = p.goal;
  return s;
}

PlanResult planWith(const std::string& planner, const Scenario& s, std::uint64_t seed,
                    std::optional<std::uint64_t> iterations = std::nullopt, bool record_tree = false) {
  PlanRequest req = PlanRequest::fromScenario(s);
  req.budget.iterations = iterations;
  req.record_tree = record_tree;
  Rng rng(seed);
  return makeGlobalPlanner(planner, s.params)->plan(req, rng);
}

void expectValidPath(const PlanResult& r, const Scenario& s, const std::string& what) {
  ASSERT_TRUE(r.feasible) << what << ": " << r.message;
  ASSERT_GE(r.path.size(), 2u) << what;
  EXPECT_EQ(r.path.front(), s.start.position) << what;
  EXPECT_LE(distance(r.path.back(), s.goal.position), s.goal.tolerance) << what;
  for (std::size_t i = 1; i < r.path.size(); ++i)
    EXPECT_TRUE(s.inflated_islands.segmentFree(r.path[i - 1], r.path[i])) << what << ": leg " << i << " hits an island";
  EXPECT_TRUE(std::isfinite(r.sailing_time)) << what;
  EXPECT_NEAR(r.sailing_time, pathTime(*s.current, r.path, s.vessel.speed), 1e-9) << what;
  EXPECT_NEAR(r.path_length, pathLength(r.path), 1e-9) << what;
  EXPECT_GT(r.iterations, 0u) << what;
  EXPECT_GT(r.tree_size, 1u) << what;
}

// --------------------------------------------------------------------------------------------
// The planners end to end

TEST(SamplingPlanners, PathsOnSceneOneAreFreeFiniteAndReachTheGoalForEveryPaperPair) {
  const Scenario base = sceneOne();
  for (const std::string planner : {"rrt", "rrtstar", "coc-rrtstar"})
    for (std::size_t k = 0; k < kPairs.size(); ++k) {
      const Scenario s = withPair(base, kPairs[k]);
      expectValidPath(planWith(planner, s, 7), s, planner + " pair " + std::to_string(k));
    }
}

TEST(SamplingPlanners, RrtStopsAtTheFirstPathAndRrtStarRunsItsWholeBudget) {
  const Scenario s = sceneOne();
  const PlanResult rrt = planWith("rrt", s, 3, 3000);
  const PlanResult star = planWith("rrtstar", s, 3, 3000);
  ASSERT_TRUE(rrt.feasible && star.feasible);
  EXPECT_LT(rrt.iterations, 3000u);
  EXPECT_EQ(star.iterations, 3000u);
  EXPECT_LT(star.path_length, rrt.path_length);  // RRT* optimises length, RRT does not
}

TEST(SamplingPlanners, CocRrtStarSailsFasterThanRrtStarOnSceneOne) {
  const Scenario s = sceneOne();
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const PlanResult coc = planWith("coc-rrtstar", s, seed);
    const PlanResult star = planWith("rrtstar", s, seed);
    ASSERT_TRUE(coc.feasible && star.feasible);
    EXPECT_LT(coc.sailing_time, 0.9 * star.sailing_time) << "seed " << seed;
  }
}

TEST(SamplingPlanners, CocRrtStarMatchesTheStraightLineOptimumInAUniformCurrent) {
  // In a uniform current the straight track is time-optimal: t = L / (c.t + sqrt(V^2 - (c x t)^2)).
  Scenario s;
  s.bounds = {{-500, -500}, {500, 500}};
  s.start.position = {-400, -300};
  s.goal = {{400, 350}, 10.0};
  const Vec2 c{3.0, -2.0};
  s.current = std::make_shared<UniformField>(c);
  const Vec2 d = s.goal.position - s.start.position;
  const Vec2 t = d.normalized();
  const double closed_form = d.norm() / (c.dot(t) + std::sqrt(100.0 - c.cross(t) * c.cross(t)));
  for (std::uint64_t seed : {1u, 2u}) {
    const PlanResult r = planWith("coc-rrtstar", s, seed);
    expectValidPath(r, s, "uniform current");
    EXPECT_GE(r.sailing_time, closed_form * (1.0 - 1e-9));
    EXPECT_LE(r.sailing_time, closed_form * 1.005) << "closed form " << closed_form;
  }
}

TEST(SamplingPlanners, SameSeedGivesTheSamePathBitForBitAndAnotherSeedAnotherTree) {
  const Scenario s = sceneOne();
  for (const std::string planner : {"rrt", "rrtstar", "coc-rrtstar"}) {
    const PlanResult a = planWith(planner, s, 11, 1500, true);
    const PlanResult b = planWith(planner, s, 11, 1500, true);
    const PlanResult c = planWith(planner, s, 12, 1500, true);
    ASSERT_TRUE(a.feasible) << planner;
    EXPECT_EQ(a.path, b.path) << planner;  // Vec2 == compares the doubles exactly
    EXPECT_EQ(a.tree, b.tree) << planner;
    EXPECT_EQ(a.sailing_time, b.sailing_time) << planner;
    EXPECT_EQ(a.iterations, b.iterations) << planner;
    EXPECT_NE(a.tree, c.tree) << planner;
  }
}

TEST(SamplingPlanners, AWarmStartIsRefinedNotRediscovered) {
  // Replanning seeds the tree with the old route: one iteration then returns a route at least
  // as fast as it, where a cold start of one iteration finds nothing.
  const Scenario s = sceneOne();
  for (const std::string planner : {"rrt", "rrtstar", "coc-rrtstar"}) {
    SCOPED_TRACE(planner);
    const PlanResult first = planWith(planner, s, 5);
    ASSERT_TRUE(first.feasible) << first.message;
    PlanRequest req = PlanRequest::fromScenario(s);
    req.budget.iterations = 1;
    Rng cold_rng(5);
    EXPECT_FALSE(makeGlobalPlanner(planner, s.params)->plan(req, cold_rng).feasible);
    req.warm_start = first.path;
    Rng warm_rng(5);
    const auto warm_planner = makeGlobalPlanner(planner, s.params);
    EXPECT_TRUE(warm_planner->traits().warm_starts);
    const PlanResult warm = warm_planner->plan(req, warm_rng);
    if (planner == "rrt") {  // the warm route reaches the goal: RRT stops at its first path
      ASSERT_TRUE(warm.feasible) << warm.message;
      EXPECT_EQ(warm.iterations, 0u);
    } else {
      expectValidPath(warm, s, planner + " warm");
    }
    // No worse in the planner's own objective (rrtstar: length; coc-rrtstar: time).
    if (planner == "rrtstar") EXPECT_LE(warm.path_length, first.path_length + 1e-9);
    else EXPECT_LE(warm.sailing_time, first.sailing_time + 1e-9);
  }
  // A warm route through an island is joined only up to the blocked leg; the search goes on
  // from there and the answer stays free.
  PlanRequest req = PlanRequest::fromScenario(s);
  req.warm_start = {s.start.position, {-260, -240}, s.goal.position};  // (-260, -240) is inside an island
  ASSERT_TRUE(s.islands.inside({-260, -240}));
  Rng rng(5);
  expectValidPath(makeGlobalPlanner("coc-rrtstar", s.params)->plan(req, rng), s, "blocked warm start");
  req.warm_start = {{std::numeric_limits<double>::quiet_NaN(), 0.0}};
  EXPECT_THROW(makeGlobalPlanner("coc-rrtstar", s.params)->plan(req, rng), InputError);
  EXPECT_FALSE(makeGlobalPlanner("astar-time", s.params)->traits().warm_starts);
}

TEST(SamplingPlanners, BudgetsStopTheSearch) {
  const Scenario s = sceneOne();
  PlanRequest req = PlanRequest::fromScenario(s);
  req.budget.max_nodes = 200;
  Rng rng(1);
  const PlanResult capped = makeGlobalPlanner("coc-rrtstar", s.params)->plan(req, rng);
  EXPECT_LE(capped.tree_size, 200u);
  EXPECT_NE(capped.message.find("node limit"), std::string::npos) << capped.message;

  PlanRequest timed = PlanRequest::fromScenario(s);
  timed.budget.iterations = 100000000;
  timed.budget.time_limit = 0.05;
  Rng rng2(1);
  const PlanResult r = makeGlobalPlanner("rrtstar", s.params)->plan(timed, rng2);
  EXPECT_LT(r.iterations, 100000000u);
  EXPECT_LT(r.compute_time, 1.0);
  EXPECT_NE(r.message.find("time limit"), std::string::npos) << r.message;
}

TEST(SamplingPlanners, WalledInGoalIsInfeasibleWithAMessage) {
  Scenario s;
  s.bounds = {{-200, -200}, {200, 200}};
  s.start.position = {-150, -150};
  s.goal = {{100, 100}, 5.0};
  s.current = std::make_shared<UniformField>(Vec2{});
  // Four overlapping walls round the goal.
  s.islands = ObstacleMap({{{70, 70}, {130, 70}, {130, 80}, {70, 80}},
                           {{70, 120}, {130, 120}, {130, 130}, {70, 130}},
                           {{70, 70}, {80, 70}, {80, 130}, {70, 130}},
                           {{120, 70}, {130, 70}, {130, 130}, {120, 130}}});
  s.inflated_islands = s.islands;
  for (const std::string planner : {"rrt", "rrtstar", "coc-rrtstar"}) {
    const PlanResult r = planWith(planner, s, 1, 800);
    EXPECT_FALSE(r.feasible) << planner;
    EXPECT_TRUE(r.path.empty()) << planner;
    EXPECT_TRUE(std::isinf(r.sailing_time)) << planner;
    EXPECT_NE(r.message.find("goal region"), std::string::npos) << r.message;
  }
}

TEST(SamplingPlanners, StartInsideAnIslandIsInfeasibleAndNoScenarioIsInputError) {
  Scenario s = sceneOne();
  s.start.position = {-270, -235};  // inside island 1
  const PlanResult r = planWith("coc-rrtstar", s, 1, 100);
  EXPECT_FALSE(r.feasible);
  EXPECT_NE(r.message.find("start"), std::string::npos) << r.message;
  PlanRequest bad;
  Rng rng(1);
  EXPECT_THROW(makeGlobalPlanner("rrt", s.params)->plan(bad, rng), InputError);
}

TEST(SamplingPlanners, TreeCostsAreForwardSailingTimesAfterRewiring) {
  // ChooseParent and Rewire price legs parent -> child; with the polish switched off the best
  // tree path's stored cost must equal its forward sailing time at the tree's sub-leg length.
  // (Pricing any leg child -> parent would break this in scene 1's eddies.)
  Scenario s = sceneOne();
  const SamplingParams p = SamplingParams::from(s.params);
  detail::SamplingPlannerSpec spec;
  spec.name = "coc-rrtstar-unpolished";
  spec.make_parts = [p](const PlanRequest& r) {
    detail::SamplingParts parts;
    parts.sampler = std::make_unique<detail::SocmfSampler>(*r.scenario, p);
    parts.constraint = std::make_unique<detail::OcConstraints>(*r.scenario->current, p);
    parts.cost = std::make_unique<detail::SailingTimeCost>(*r.scenario, p.tree_sublength);
    return parts;
  };
  detail::SamplingPlanner planner(std::move(spec), p);
  PlanRequest req = PlanRequest::fromScenario(s);
  Rng rng(5);
  const PlanResult r = planner.plan(req, rng);
  ASSERT_TRUE(r.feasible) << r.message;
  double stored = -1;
  for (const auto& [name, v] : r.extra)
    if (name == "tree_path_cost") stored = v;
  EXPECT_NEAR(stored, pathTime(*s.current, r.path, s.vessel.speed, 0.0, p.tree_sublength), 1e-6);
  const std::vector<Vec2> reversed(r.path.rbegin(), r.path.rend());
  EXPECT_GT(std::abs(stored - pathTime(*s.current, reversed, s.vessel.speed, 0.0, p.tree_sublength)), 1.0);
}

// --------------------------------------------------------------------------------------------
// The parts

TEST(SamplingPlanningTree, NearestAndWithinMatchBruteForceAndBreakTiesByIndex) {
  PlanningTree tree;
  Rng rng(42);
  std::vector<Vec2> pts;
  tree.add({0, 0}, PlanningTree::kNoParent, 0);
  pts.push_back({0, 0});
  for (int i = 1; i < 3000; ++i) {
    const Vec2 p{std::round(rng.uniform(-100, 100)), std::round(rng.uniform(-100, 100))};  // many exact ties
    tree.add(p, static_cast<int>(rng.below(static_cast<std::uint64_t>(i))), 0);
    pts.push_back(p);
  }
  std::vector<int> found;
  for (int q = 0; q < 300; ++q) {
    const Vec2 x{std::round(rng.uniform(-110, 110)), std::round(rng.uniform(-110, 110))};
    int best = 0;
    for (int i = 1; i < static_cast<int>(pts.size()); ++i)
      if ((pts[static_cast<std::size_t>(i)] - x).squaredNorm() < (pts[static_cast<std::size_t>(best)] - x).squaredNorm()) best = i;
    EXPECT_EQ(tree.nearest(x), best);
    tree.within(x, 12.0, found);
    std::vector<int> brute;
    for (int i = 0; i < static_cast<int>(pts.size()); ++i)
      if ((pts[static_cast<std::size_t>(i)] - x).squaredNorm() < 144.0) brute.push_back(i);
    EXPECT_EQ(found, brute);
  }
}

TEST(SamplingPlanningTree, ReparentShiftsEveryDescendantsCost) {
  PlanningTree t;
  t.add({0, 0}, PlanningTree::kNoParent, 0);  // 0
  t.add({1, 0}, 0, 5);                        // 1
  t.add({2, 0}, 1, 7);                        // 2
  t.add({3, 0}, 2, 10);                       // 3
  t.add({0, 1}, 0, 1);                        // 4
  t.reparent(1, 4, 2);                        // 1 now costs 2: shift -3 below it
  EXPECT_EQ(t.parent(1), 4);
  EXPECT_DOUBLE_EQ(t.cost(2), 4);
  EXPECT_DOUBLE_EQ(t.cost(3), 7);
  EXPECT_DOUBLE_EQ(t.cost(4), 1);
  EXPECT_EQ(t.pathTo(3), (std::vector<Vec2>{{0, 0}, {0, 1}, {1, 0}, {2, 0}, {3, 0}}));
}

/// A current of `speed` m/s eastward inside the disc (centre, radius), still water outside; it
/// remembers every point it was asked about.
class DiscCurrent final : public CurrentField {
 public:
  DiscCurrent(Vec2 centre, double radius, double speed) : c_(centre), r_(radius), s_(speed) {}
  Vec2 at(Vec2 p, double) const override {
    asked.push_back(p);
    return distance(p, c_) < r_ ? Vec2{s_, 0} : Vec2{};
  }
  mutable std::vector<Vec2> asked;

 private:
  Vec2 c_;
  double r_, s_;
};

TEST(SamplingOcConstraints, RejectsANodeWhereTheCurrentExceedsTheLimitAndProbesTheDiscOnly) {
  SamplingParams p;
  p.current_limit = 9.0;
  p.constraint_samples = 8;
  p.sampling_range = 60;
  PlanningTree tree;
  tree.add({0, 0}, PlanningTree::kNoParent, 0);  // q_T
  PlanRequest req;
  const detail::SearchView view{tree, req, [](int) { return 0.0; }};
  const Vec2 q_new{40, 0};
  const Vec2 mid{20, 0};
  Rng rng(3);
  {
    DiscCurrent strong(mid, 61.0, 9.5);  // covers the whole probe disc, above the limit
    detail::OcConstraints oc(strong, p);
    EXPECT_FALSE(oc.accept(q_new, view, rng));
  }
  {
    DiscCurrent fine(mid, 61.0, 8.5);  // below the limit
    detail::OcConstraints oc(fine, p);
    EXPECT_TRUE(oc.accept(q_new, view, rng));
    ASSERT_EQ(fine.asked.size(), 8u);
    for (const Vec2& q : fine.asked) EXPECT_LE(distance(q, mid), 60.0 + 1e-9);
  }
  {
    DiscCurrent outside(mid + Vec2{200, 0}, 139.0, 20.0);  // strong only beyond M of the midpoint
    detail::OcConstraints oc(outside, p);
    for (int k = 0; k < 100; ++k) EXPECT_TRUE(oc.accept(q_new, view, rng));
  }
}

TEST(SamplingVirtualField, AngleOfTheVectorSumWorksAcrossPlusMinusPi) {
  // The current points at pi - 0.1 and the island pushes toward -pi + 0.1: both roughly west.
  // Eq. 11's weighted mean of the angles would point east (about 0); the vector sum points west.
  const Vec2 q{0, 0};
  const double a = 0.1;
  const Vec2 toward_island = Vec2::polar(1.0, a);  // nearest outline point lies at angle 0.1 from q
  const Vec2 face = q + toward_island * 1.0;       // 1 m away, well inside rho_0 = 15 m
  const Vec2 along = toward_island.perp();
  Scenario s;
  s.bounds = {{-100, -100}, {100, 100}};
  // 1.7 m/s makes U_c (2.04) about as strong as U_o (0.5 * 1.1 * 4 * (1/1 - 1/15) = 2.05).
  s.current = std::make_shared<UniformField>(Vec2::polar(1.7, kPi - a));
  const Polygon square = {face - along * 20, face - along * 20 + toward_island * 40, face + along * 20 + toward_island * 40,
                          face + along * 20};
  s.islands = ObstacleMap({square});
  s.inflated_islands = s.islands;
  s.inflation = 1.0;
  SamplingParams p;
  const detail::VirtualFieldModel model(s, p);
  const detail::VirtualField f = model.at(q, 0.0);
  EXPECT_NEAR(f.current.angle(), kPi - a, 1e-12);
  EXPECT_NEAR(angleDiff(f.obstacle.angle(), -kPi + a), 0.0, 1e-9);
  EXPECT_GT(f.obstacle.norm(), 0.0);
  EXPECT_LE(std::abs(angleDiff(f.angle(), kPi)), a + 1e-9) << "angle " << f.angle();
  const double weighted_mean = (f.current.angle() * f.current.norm() + f.obstacle.angle() * f.obstacle.norm()) /
                               (f.current.norm() + f.obstacle.norm());
  EXPECT_GT(std::abs(angleDiff(weighted_mean, kPi)), 2.0);  // what eq. 11 literally gives: wrong
}

TEST(SamplingVirtualField, EqEightSumsOnePlusEPerVertexAndVanishesBeyondRhoZero) {
  const Scenario s = sceneOne();
  SamplingParams p;
  const detail::VirtualFieldModel model(s, p);
  for (std::size_t i = 0; i < s.islands.size(); ++i)
    EXPECT_NEAR(model.vertexRatioSum(static_cast<int>(i)), 1.3 * static_cast<double>(s.islands.polygons()[i].size()), 1e-9);
  // 5 m west of island 3's inflated outline: repulsion points west, magnitude by eq. 8.
  const NearestOutline west = s.inflated_islands.nearest({360, 83});
  ASSERT_EQ(west.index, 3);
  const Vec2 q = west.point + (Vec2{360, 83} - west.point).normalized() * 5.0;
  const detail::VirtualField near_island = model.at(q, 0.0);
  const double expected = 0.5 * p.obstacle_gain * 1.3 * 6 * (1.0 / 5.0 - 1.0 / p.influence_range);
  EXPECT_NEAR(near_island.obstacle.norm(), expected, 1e-6);
  EXPECT_GT(near_island.obstacle.dot(q - west.point), 0.0);  // away from the outline
  const Vec2 far = west.point + (q - west.point).normalized() * 16.0;
  EXPECT_EQ(model.at(far, 0.0).obstacle, Vec2{});
  EXPECT_EQ(model.at(far, 0.0).current, s.current->at(far, 0.0) * p.current_gain);
}

TEST(SamplingSocmf, SamplesStayWithinReachOfTheNewestNodeTurnedTowardThePathHeading) {
  Scenario s;
  s.bounds = {{-500, -500}, {500, 500}};
  s.current = std::make_shared<UniformField>(Vec2::polar(5.0, 1.0));  // delta = 1 rad
  SamplingParams p;
  p.goal_bias = 0;
  p.uniform_ratio = 0;
  detail::SocmfSampler sampler(s, p);
  PlanningTree tree;
  tree.add({0, 0}, PlanningTree::kNoParent, 0);
  tree.add({-30, 0}, 0, 1);  // q_T: the path heads west into it (psi = pi)
  PlanRequest req;
  req.goal = {400, 400};
  const detail::SearchView view{tree, req, [](int) { return 0.0; }};
  Rng rng(9);
  const double reach = 5.0 * p.current_gain / p.range_coefficient * p.sampling_range;  // U_sum / U_s * M
  const double turn = std::abs(angleDiff(kPi, 1.0)) / 2.0;
  double widest = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const Vec2 d = sampler.sample(view, rng) - tree.position(1);
    ASSERT_LE(d.norm(), reach + 1e-9);
    if (d.norm() < 1e-6) continue;
    const double off = angleDiff(d.angle(), 1.0);  // turned counter-clockwise, toward psi = pi
    EXPECT_GE(off, -1e-9);
    EXPECT_LE(off, turn + 1e-9);
    widest = std::max(widest, off);
  }
  EXPECT_GT(widest, 0.9 * turn);  // the turn really uses its range
}

TEST(SamplingCost, SailingTimeIsAsymmetricInAnEddyAndTheBoundHolds) {
  const Scenario s = sceneOne();
  const detail::SailingTimeCost cost(s, 10.0);
  // North of the first (counter-clockwise) eddy: the water runs west.
  const Vec2 a{-80, -130}, b{30, -130};
  const double ab = cost.leg(a, b, 0.0), ba = cost.leg(b, a, 0.0);
  EXPECT_GT(ab - ba, 2.0) << ab << " vs " << ba;
  EXPECT_LE(cost.lowerBound(a, b), ba);
  EXPECT_NEAR(ab, legTime(*s.current, a, b, s.vessel.speed), 1e-3 * ab);  // 10 m sub-legs vs 2 m
  EXPECT_TRUE(cost.measuresTime());
  const detail::DistanceCost length;
  EXPECT_DOUBLE_EQ(length.leg(a, b, 0.0), length.leg(b, a, 0.0));
}

// --------------------------------------------------------------------------------------------
// The measurement behind docs/coc-rrtstar.md (20 seeds per pair; tens of seconds).

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

TEST(LongSamplingPlanners, CocRrtStarIsWithinThreePercentOfTheReferenceOnTheTable5Pairs) {
  const Scenario base = sceneOne();
  std::printf("%-26s %-12s %10s %10s %10s %8s\n", "pair", "planner", "length_m", "sailing_s", "compute_s", "gap");
  for (const Pair& pair : kPairs) {
    const Scenario s = withPair(base, pair);
    const PlanResult ref = planWith("reference", s, 0);
    const PlanResult astar = planWith("astar", s, 0);
    ASSERT_TRUE(ref.feasible && astar.feasible);
    const std::string name = "(" + std::to_string(static_cast<int>(pair.start.x)) + "," +
                             std::to_string(static_cast<int>(pair.start.y)) + ")->(" +
                             std::to_string(static_cast<int>(pair.goal.x)) + "," +
                             std::to_string(static_cast<int>(pair.goal.y)) + ")";
    std::printf("%-26s %-12s %10.1f %10.2f %10.3f %+7.2f%%\n", name.c_str(), "reference", ref.path_length,
                ref.sailing_time, ref.compute_time, 0.0);
    std::printf("%-26s %-12s %10.1f %10.2f %10.3f %+7.2f%%\n", name.c_str(), "astar", astar.path_length,
                astar.sailing_time, astar.compute_time, 100.0 * (astar.sailing_time / ref.sailing_time - 1.0));
    double star_time = 0.0;
    for (const std::string planner : {"rrtstar", "coc-rrtstar"}) {
      std::vector<double> len, time, cpu;
      for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        const PlanResult r = planWith(planner, s, seed);
        ASSERT_TRUE(r.feasible) << planner << " seed " << seed;
        len.push_back(r.path_length);
        time.push_back(r.sailing_time);
        cpu.push_back(r.compute_time);
      }
      const double t = median(time);
      std::printf("%-26s %-12s %10.1f %10.2f %10.3f %+7.2f%%\n", name.c_str(), planner.c_str(), median(len), t,
                  median(cpu), 100.0 * (t / ref.sailing_time - 1.0));
      if (planner == "rrtstar") star_time = t;
      if (planner == "coc-rrtstar") {
        EXPECT_LE(t, 1.03 * ref.sailing_time) << name;
        EXPECT_LT(t, star_time) << name;
        EXPECT_LT(t, astar.sailing_time) << name;
      }
    }
  }
}

}  // namespace
