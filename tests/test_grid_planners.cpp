// The deterministic grid planners: astar, astar-bspline, astar-time, reference
// (src/global/grid.*, astar.cpp, bspline.*, reference.cpp; docs/global-planners-grid.md).
// Scenarios are built in code so that these tests do not depend on the YAML loader.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <memory>
#include <string>

#include "../src/global/bspline.hpp"
#include "../src/global/grid.hpp"
#include "scene_one.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/cost/sailing_time.hpp"
#include "usvplan/global/planner.hpp"

using namespace usvplan;

namespace {

Scenario openWater(Vec2 lo, Vec2 hi, std::shared_ptr<const CurrentField> current, Vec2 start, Vec2 goal) {
  Scenario s;
  s.name = "test";
  s.bounds = {lo, hi};
  s.start.position = start;
  s.goal = {goal, 10.0};
  s.vessel.speed = 10.0;
  s.current = std::move(current);
  return s;
}

Polygon rect(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

/// Scene 1 as scenarios/scene1-currents.yaml gives it: three eddies (eq. 1), 14 islands, E = 1.3.
Scenario sceneOne() { return test_support::sceneOne("scene1-currents"); }

PlanResult run(const std::string& planner, const Scenario& s, const ParamValues& params = {},
               PlanBudget budget = {}) {
  auto p = makeGlobalPlanner(planner, params);
  PlanRequest req = PlanRequest::fromScenario(s);
  req.budget = budget;
  Rng rng(1);
  return p->plan(req, rng);
}

void expectValidPath(const PlanResult& r, const Scenario& s) {
  ASSERT_TRUE(r.feasible) << r.planner << ": " << r.message;
  ASSERT_GE(r.path.size(), 2u);
  EXPECT_EQ(r.path.front(), s.start.position) << r.planner;
  EXPECT_LE(distance(r.path.back(), s.goal.position), s.goal.tolerance) << r.planner;
  EXPECT_EQ(detail::firstBlockedLeg(s.inflated_islands, r.path), -1) << r.planner;
  EXPECT_TRUE(std::isfinite(r.sailing_time)) << r.planner;
  EXPECT_NEAR(r.path_length, pathLength(r.path), 1e-9);
}

double extra(const PlanResult& r, const std::string& key) {
  for (const auto& [k, v] : r.extra)
    if (k == key) return v;
  ADD_FAILURE() << r.planner << " has no extra '" << key << "'";
  return NAN;
}

const char* const kGridPlanners[] = {"astar", "astar-bspline", "astar-time", "reference"};

}  // namespace

// ---------------------------------------------------------------------------------------------

TEST(GridLattice, MoveSetsAreThePrimitiveVectorsByLength) {
  const auto m8 = detail::latticeMoves(8, 5.0);
  ASSERT_EQ(m8.size(), 8u);
  for (const auto& m : m8) EXPECT_LE(std::max(std::abs(m.di), std::abs(m.dj)), 1);
  const auto m32 = detail::latticeMoves(32, 2.5);
  ASSERT_EQ(m32.size(), 32u);
  std::set<std::pair<int, int>> seen;
  for (const auto& m : m32) {
    EXPECT_LE(std::max(std::abs(m.di), std::abs(m.dj)), 3);  // 32 = every primitive vector with max(|i|,|j|) <= 3
    EXPECT_NEAR(m.length, 2.5 * std::hypot(m.di, m.dj), 1e-12);
    EXPECT_LE(m.sublen, kDefaultSublegLength + 1e-12);
    seen.insert({m.di, m.dj});
  }
  EXPECT_EQ(seen.size(), 32u);
  EXPECT_TRUE(seen.count({3, 2}) && seen.count({-1, 3}));
  EXPECT_EQ(detail::latticeMoves(64, 1.0).back().di * detail::latticeMoves(64, 1.0).back().di +
                detail::latticeMoves(64, 1.0).back().dj * detail::latticeMoves(64, 1.0).back().dj,
            29);  // the 64-set ends with the (5, 2) orbit
  EXPECT_THROW(detail::latticeMoves(12, 1.0), InputError);
}

TEST(GridLattice, BadDirectionCountIsRefusedByTheFactory) {
  ParamValues p;
  p.set("time_directions", 20);
  EXPECT_THROW(makeGlobalPlanner("astar-time", p), InputError);
  p = {};
  p.set("reference_directions", 65);
  EXPECT_THROW(makeGlobalPlanner("reference", p), InputError);
}

TEST(GridLattice, MalformedRequestIsInputError) {
  auto planner = makeGlobalPlanner("astar", {});
  Rng rng(1);
  PlanRequest req;
  EXPECT_THROW(planner->plan(req, rng), InputError);
  const Scenario s = openWater({0, 0}, {100, 100}, std::make_shared<UniformField>(Vec2{0, 0}), {10, 10}, {90, 90});
  req = PlanRequest::fromScenario(s);
  req.goal_tolerance = -1;
  EXPECT_THROW(planner->plan(req, rng), InputError);
}

// ---------------------------------------------------------------------------------------------

TEST(GridBSpline, ClampedCurveInterpolatesEndsAndTripledPointsGiveThePolyline) {
  const std::vector<Vec2> ctrl{{0, 0}, {10, 0}, {10, 10}, {20, 10}, {20, 20}};
  const auto smp = detail::sampleClampedBSpline(ctrl, 1.0);
  EXPECT_EQ(smp.points.front(), ctrl.front());
  EXPECT_EQ(smp.points.back(), ctrl.back());
  EXPECT_LT(pathLength(smp.points), pathLength(ctrl));  // the curve cuts the corners
  // Every control point tripled: the curve is the control polygon itself.
  std::vector<Vec2> tripled;
  for (const Vec2& c : ctrl)
    for (int k = 0; k < 3; ++k) tripled.push_back(c);
  const auto poly = detail::sampleClampedBSpline(tripled, 1.0);
  EXPECT_NEAR(pathLength(poly.points), pathLength(ctrl), 1e-9);
  for (const Vec2& c : ctrl) {
    double nearest = 1e9;
    for (const Vec2& q : poly.points) nearest = std::min(nearest, distance(q, c));
    EXPECT_LT(nearest, 1e-9);
  }
}

TEST(GridBSpline, RefitKeepsTheCurveOffAnIslandInTheCorner) {
  // A route around an island's corner: the free spline would cut the corner through the island.
  const ObstacleMap map({rect(1, 1, 9.5, 9.5)});
  const std::vector<Vec2> route{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  ASSERT_EQ(detail::firstBlockedLeg(map, route), -1);
  const ObstacleMap none;
  ASSERT_GE(detail::firstBlockedLeg(map, detail::smoothWithBSpline(route, none).path), 0);  // it would cut
  const auto smooth = detail::smoothWithBSpline(route, map);
  EXPECT_EQ(detail::firstBlockedLeg(map, smooth.path), -1);
  EXPECT_GT(smooth.refits, 0);
  EXPECT_FALSE(smooth.fell_back);
}

// ---------------------------------------------------------------------------------------------

TEST(GridPlanners, UniformCurrentMatchesTheClosedFormStraightLine) {
  const Vec2 c{2.0, -3.0};
  const Vec2 start{-200, -150}, goal{220, 160};
  const Scenario s = openWater({-250, -250}, {250, 250}, std::make_shared<UniformField>(c), start, goal);
  const Vec2 t = (goal - start).normalized();
  const double cn = c.dot(t.perp());
  const double closed = distance(start, goal) / (c.dot(t) + std::sqrt(100.0 - cn * cn));
  for (const char* name : {"reference", "astar-time"}) {
    const PlanResult r = run(name, s);
    expectValidPath(r, s);
    EXPECT_NEAR(r.sailing_time, closed, 0.005 * closed) << name;
    EXPECT_GE(r.sailing_time, closed * (1 - 1e-9)) << name << " beat the straight line";
  }
}

TEST(GridPlanners, WalledInGoalIsInfeasibleQuickly) {
  // A closed box of four overlapping walls around the goal.
  Scenario s = openWater({-200, -200}, {200, 200}, std::make_shared<UniformField>(Vec2{0.5, 0}), {-150, -150},
                         {100, 100});
  s.setIslands({rect(50, 50, 150, 60), rect(50, 140, 150, 150), rect(50, 50, 60, 150), rect(140, 50, 150, 150)}, 1.0);
  for (const char* name : kGridPlanners) {
    const PlanResult r = run(name, s);
    EXPECT_FALSE(r.feasible) << name;
    EXPECT_TRUE(r.path.empty()) << name;
    EXPECT_NE(r.message.find("no route"), std::string::npos) << name << ": " << r.message;
    EXPECT_NE(r.message.find("walled in"), std::string::npos) << name << ": " << r.message;
    // Each lattice cell is expanded at most once (400 m / 2.5 m = 160 cells a side at the
    // finest, the reference's): the search ends by exhausting the reachable water, it does not hang.
    EXPECT_GT(r.iterations, 1000u) << name;
    EXPECT_LE(r.iterations, 160u * 160u + 2u) << name;
  }
}

TEST(GridPlanners, CurrentStrongerThanTheVesselEverywhereIsInfeasible) {
  // 12 m/s eastward against a 10 m/s vessel, goal upstream (west).
  const Scenario s =
      openWater({-200, -200}, {200, 200}, std::make_shared<UniformField>(Vec2{12, 0}), {150, 0}, {-150, 20});
  for (const char* name : kGridPlanners) {
    const PlanResult r = run(name, s);
    EXPECT_FALSE(r.feasible) << name;
    EXPECT_TRUE(std::isinf(r.sailing_time)) << name;
    EXPECT_NE(r.message.find("current"), std::string::npos) << name << ": " << r.message;
  }
}

TEST(GridPlanners, StartOrGoalOffTheGridIsInfeasibleWithAReason) {
  Scenario s = openWater({0, 0}, {100, 100}, std::make_shared<UniformField>(Vec2{0, 0}), {-10, 50}, {90, 50});
  for (const char* name : kGridPlanners) {
    const PlanResult r = run(name, s);
    EXPECT_FALSE(r.feasible);
    // One rule for every planner (GlobalPlanner::plan: endpointProblem).
    EXPECT_NE(r.message.find("start (-10, 50) is outside the bounds"), std::string::npos) << r.message;
  }
  s.start.position = {10, 50};
  s.goal.position = {50, 130};
  EXPECT_NE(run("astar", s).message.find("goal (50, 130) is outside the bounds"), std::string::npos);
  s.setIslands({rect(0, 40, 20, 60)}, 1.0);
  s.goal.position = {90, 50};
  EXPECT_NE(run("astar-time", s).message.find("inside inflated island 0"), std::string::npos);
}

TEST(GridPlanners, GoalInsideAnIslandEndsWithinTheTolerance) {
  // The goal sits in a 3 m square rock; free water lies within the 10 m tolerance.
  Scenario s = openWater({0, 0}, {200, 200}, std::make_shared<UniformField>(Vec2{1, 0}), {20, 20}, {150, 150});
  s.setIslands({rect(148.5, 148.5, 151.5, 151.5)}, 1.0);
  for (const char* name : kGridPlanners) {
    const PlanResult r = run(name, s);
    expectValidPath(r, s);
    EXPECT_FALSE(s.inflated_islands.inside(r.path.back())) << name;
  }
}

TEST(GridPlanners, GoalInANarrowSlotIsReachedWithinTheTolerance) {
  // The goal is free water in a 2 m slot between two rocks: no 8-connected cell centre sees it
  // (astar ends at a centre within the tolerance); the longer time-planner moves reach it.
  Scenario s = openWater({0, 0}, {200, 200}, std::make_shared<UniformField>(Vec2{0, 0}), {20, 20}, {100, 100});
  s.setIslands({rect(95, 90, 105, 99), rect(95, 101, 105, 110)}, 1.0);
  for (const char* name : kGridPlanners) {
    const PlanResult r = run(name, s);
    expectValidPath(r, s);
  }
  EXPECT_NE(run("astar", s).path.back(), s.goal.position);
  EXPECT_EQ(run("astar-time", s).path.back(), s.goal.position);
}

TEST(GridPlanners, ExpansionBudgetEndsTheSearchWithAMessage) {
  const Scenario s = sceneOne();
  PlanBudget b;
  b.iterations = 200;
  for (const char* name : kGridPlanners) {
    const PlanResult r = run(name, s, {}, b);
    EXPECT_FALSE(r.feasible) << name;
    EXPECT_EQ(r.iterations, 200u) << name;
    EXPECT_NE(r.message.find("expansion budget of 200 reached before the goal"), std::string::npos) << r.message;
  }
  PlanBudget nodes;
  nodes.max_nodes = 500;
  const PlanResult r = run("astar-time", s, {}, nodes);
  EXPECT_FALSE(r.feasible);
  EXPECT_NE(r.message.find("node budget"), std::string::npos) << r.message;
}

TEST(GridPlanners, ATimeVaryingCurrentIsTimedFromTheRequestClock) {
  // Still water until t = 20 s, then a 6 m/s head current: the clock at the start matters.
  class Switching final : public CurrentField {
   public:
    Vec2 at(Vec2, double t) const override { return t < 20.0 ? Vec2{0, 0} : Vec2{-6, 0}; }
    bool timeVarying() const override { return true; }
  };
  const Scenario s = openWater({0, 0}, {400, 100}, std::make_shared<Switching>(), {10, 50}, {390, 50});
  auto planner = makeGlobalPlanner("astar-time", {});
  Rng rng(1);
  PlanRequest early = PlanRequest::fromScenario(s), late = early;
  late.t0 = 25.0;
  const PlanResult a = planner->plan(early, rng), b = planner->plan(late, rng);
  ASSERT_TRUE(a.feasible && b.feasible) << a.message << b.message;
  // 200 m in still water (20 s), 180 m against 6 m/s at 4 m/s (45 s); or 380 m at 4 m/s.
  EXPECT_NEAR(a.sailing_time, 20.0 + 180.0 / 4.0, 0.5);
  EXPECT_NEAR(b.sailing_time, 380.0 / 4.0, 0.5);
  EXPECT_NEAR(b.sailing_time, pathTime(*s.current, b.path, 10.0, 25.0), 1e-9);
}

// ---------------------------------------------------------------------------------------------
// Scene 1 (start -> goal of scenarios/scene1-currents.yaml). The four plans are made once.

class GridSceneOne : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_ = new Scenario(sceneOne());
    results_ = new std::map<std::string, PlanResult>;
    for (const char* name : kGridPlanners) (*results_)[name] = run(name, *scene_, params());
  }
  static void TearDownTestSuite() {
    delete results_;
    delete scene_;
  }
  /// Defaults, except the reference on the 5 m lattice (the 2.5 m default is the Long suite's).
  static ParamValues params() {
    ParamValues p;
    p.set("reference_resolution", 5.0);
    return p;
  }
  static const PlanResult& result(const std::string& name) { return results_->at(name); }
  static Scenario* scene_;
  static std::map<std::string, PlanResult>* results_;
};
Scenario* GridSceneOne::scene_ = nullptr;
std::map<std::string, PlanResult>* GridSceneOne::results_ = nullptr;

TEST_F(GridSceneOne, EveryPlannerReturnsAFreePathFromStartToGoal) {
  for (const char* name : kGridPlanners) {
    SCOPED_TRACE(name);
    expectValidPath(result(name), *scene_);
    EXPECT_EQ(result(name).path.back(), scene_->goal.position);  // the goal itself is free water here
  }
}

TEST_F(GridSceneOne, TimeOptimisersBeatTheDistancePlanners) {
  const double ref = result("reference").sailing_time, at = result("astar-time").sailing_time;
  const double as = result("astar").sailing_time, bs = result("astar-bspline").sailing_time;
  EXPECT_LE(ref, at);
  EXPECT_LE(at, as * 1.01);
  EXPECT_LT(at, bs);
  EXPECT_LE(at, ref * 1.005);  // astar-time within 0.5% of the reference
}

TEST_F(GridSceneOne, BSplineIsShorterThanAStarAndCollisionFree) {
  const PlanResult& a = result("astar");
  const PlanResult& b = result("astar-bspline");
  EXPECT_LT(b.path_length, a.path_length);
  EXPECT_EQ(detail::firstBlockedLeg(scene_->inflated_islands, b.path), -1);
  EXPECT_NEAR(extra(b, "astar_length"), a.path_length, 1e-9);
  for (std::size_t i = 1; i < b.path.size(); ++i) EXPECT_LE(distance(b.path[i - 1], b.path[i]), 3.0);  // ~2 m samples
}

TEST_F(GridSceneOne, AStarIsTheRawGridPath) {
  // Raw 8-connected path: every interior leg is a whole number of straight or diagonal cells.
  const auto& path = result("astar").path;
  const double h = 5.0;
  for (std::size_t i = 2; i + 1 < path.size(); ++i) {
    const Vec2 d = (path[i] - path[i - 1]) / h;
    const bool axis = std::abs(d.x) < 1e-9 || std::abs(d.y) < 1e-9;
    const bool diagonal = std::abs(std::abs(d.x) - std::abs(d.y)) < 1e-9;
    EXPECT_TRUE(axis || diagonal) << "leg " << i;
    EXPECT_NEAR(d.x, std::round(d.x), 1e-9);
    EXPECT_NEAR(d.y, std::round(d.y), 1e-9);
  }
}

TEST_F(GridSceneOne, SailingTimeMatchesAFineIndependentRecomputation) {
  for (const char* name : kGridPlanners) {
    const PlanResult& r = result(name);
    const double fine = pathTime(*scene_->current, r.path, scene_->vessel.speed, 0.0, 0.2);
    EXPECT_NEAR(r.sailing_time, fine, 0.005 * fine) << name;
  }
}

TEST_F(GridSceneOne, ReferenceStatesItsDiscretisationError) {
  const PlanResult& r = result("reference");
  const double lattice = extra(r, "time_lattice"), polished = extra(r, "time_polished");
  const double coarse = extra(r, "time_at_2h");
  // It returns the faster of its two polished routes.
  EXPECT_NEAR(std::min(polished, extra(r, "time_at_2h_polished")), r.sailing_time, 1e-9 * polished);
  EXPECT_LE(polished, lattice);
  EXPECT_NEAR(extra(r, "discretisation_error"), std::abs(coarse - lattice) / lattice, 1e-12);
  EXPECT_NEAR(extra(r, "polish_gain"), (lattice - polished) / lattice, 1e-12);
  EXPECT_GT(extra(r, "polish_gain"), 0.0);
  EXPECT_LT(extra(r, "polished_spread"), 0.01);
}

TEST_F(GridSceneOne, QuickAStarTimeIsWithinOnePercentOnACoarseLatticeAndAShortPolish) {
  // docs/global-planners-grid.md, "Quick astar-time": a 20 m lattice of its own, one polish level
  // and 1 m steps. The recommended planner of bench_time_to_quality's scene-1 and archipelago rows.
  ParamValues quick = params();
  quick.set("time_resolution", 20.0);
  quick.set("polish_levels", 1.0);
  quick.set("polish_min_step", 1.0);
  const PlanResult q = run("astar-time", *scene_, quick);
  const PlanResult& fine = result("astar-time");
  expectValidPath(q, *scene_);
  EXPECT_LE(q.sailing_time, result("reference").sailing_time * 1.01);
  EXPECT_GE(q.sailing_time, fine.sailing_time);  // the default's finer lattice and polish do better
  // 16x fewer cells, fewer sweeps: that is where the time goes.
  EXPECT_LT(q.iterations * 8, fine.iterations);
  EXPECT_LT(extra(q, "polish_sweeps"), extra(fine, "polish_sweeps"));
  // time_resolution 0 (the default) is grid_resolution: the same plan as without the key.
  ParamValues same = params();
  same.set("time_resolution", 0.0);
  EXPECT_EQ(run("astar-time", *scene_, same).path, fine.path);
  // A lattice too fine to hold is refused under the key that made it.
  ParamValues absurd = params();
  absurd.set("time_resolution", 0.1);
  try {
    run("astar-time", *scene_, absurd);
    ADD_FAILURE() << "a 0.1 m lattice over scene 1 was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("planner.time_resolution"), std::string::npos) << e.what();
  }
}

TEST(RoutePolish, ALongZigZagInATimeVaryingCurrentIsPulledStraight) {
  // 2 km of 100 zig-zag legs in a current that strengthens with time: every accepted move
  // re-times the rest of the route lazily (route_polisher.hpp), and vertices that found no move
  // are re-tried only when a neighbour moved. Both must still pull the route straight.
  class Rising final : public CurrentField {
   public:
    Vec2 at(Vec2, double t) const override { return {0.5 + 0.002 * t, 0.0}; }
    bool timeVarying() const override { return true; }
  };
  const Scenario s = openWater({0, -200}, {2100, 200}, std::make_shared<Rising>(), {50, 0}, {2050, 0});
  std::vector<Vec2> zigzag;
  for (int i = 0; i <= 100; ++i) zigzag.push_back({50.0 + 20.0 * i, (i % 2 == 0 || i == 100) ? 0.0 : 30.0});
  const PlanRequest req = PlanRequest::fromScenario(s);
  detail::PolishOptions opt;
  opt.initial_step = 8.0;
  detail::PolishReport report;
  const std::vector<Vec2> out = detail::polishRoute(req, zigzag, opt, report);
  const double straight = legTime(*s.current, {50, 0}, {2050, 0}, 10.0, 0.0);
  EXPECT_NEAR(report.time_after, pathTime(*s.current, out, 10.0, 0.0), 1e-9);
  EXPECT_LT(report.time_after, report.time_before);
  EXPECT_NEAR(report.time_after, straight, 1e-3 * straight);
  for (const Vec2& p : out) EXPECT_LT(std::abs(p.y), 1.0) << p.x;
}

TEST_F(GridSceneOne, PlansAreBitForBitReproducible) {
  for (const char* name : kGridPlanners) {
    const PlanResult again = run(name, *scene_, params());
    EXPECT_EQ(again.path, result(name).path) << name;
    EXPECT_EQ(again.sailing_time, result(name).sailing_time) << name;
    EXPECT_EQ(again.iterations, result(name).iterations) << name;
  }
}

// ---------------------------------------------------------------------------------------------
// Long: the defaults on scene 1 (the reference on its 2.5 m lattice), with figures printed.

TEST(LongGridSceneOne, DefaultFiguresAndOrdering) {
  const Scenario s = sceneOne();
  std::map<std::string, PlanResult> r;
  for (const char* name : kGridPlanners) {
    r[name] = run(name, s);
    expectValidPath(r[name], s);
    std::printf("%-14s length %8.2f m  time %8.3f s  compute %7.3f s  expansions %llu\n", name, r[name].path_length,
                r[name].sailing_time, r[name].compute_time, static_cast<unsigned long long>(r[name].iterations));
    for (const auto& [k, v] : r[name].extra) std::printf("    %s = %.6g\n", k.c_str(), v);
  }
  EXPECT_LE(r["reference"].sailing_time, r["astar-time"].sailing_time);
  EXPECT_LE(r["astar-time"].sailing_time, r["reference"].sailing_time * 1.005);
  EXPECT_LE(r["astar-time"].sailing_time, r["astar"].sailing_time);
  EXPECT_LT(r["astar-bspline"].path_length, r["astar"].path_length);
  EXPECT_LT(r["astar-time"].iterations, r["reference"].iterations);  // far less compute, counted deterministically
}
