// Parameter sweeps: a parameter with a known monotone effect comes out monotone; bad keys are refused.
#include <gtest/gtest.h>

#include "usvplan/core/error.hpp"
#include "usvplan/study/sweep.hpp"

using namespace usvplan;

namespace {
Scenario stillWater() {
  Scenario s;
  s.name = "still";
  s.bounds = {{0, 0}, {400, 400}};
  s.start = {{20, 20}, 0.0};
  s.goal = {{380, 300}, 5.0};
  s.current = std::make_shared<UniformField>(Vec2{0, 0});
  s.setIslands({Polygon{{150, 100}, {250, 100}, {250, 200}, {150, 200}}}, 1.3);
  return s;
}
}  // namespace

TEST(Sweep, VesselSpeedAgainstSailingTimeIsMonotone) {
  study::SweepOptions o;
  o.axes = {study::parseSweepAxis("vessel.speed=2,4,6,8,10")};
  o.planner = "astar";
  o.runs = 2;
  const auto rows = study::summarise(study::runSweep(stillWater(), o), 1);
  ASSERT_EQ(rows.size(), 5u);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].ok, 2);
    EXPECT_DOUBLE_EQ(rows[i].time_sd, 0.0);  // astar is deterministic
    // Still water: time = length / speed, and the route does not depend on the speed.
    EXPECT_NEAR(rows[i].time_mean * rows[i].point[0], rows[0].time_mean * rows[0].point[0], 1e-6);
    if (i > 0) {
      EXPECT_LT(rows[i].time_mean, rows[i - 1].time_mean);
    }
  }
}

TEST(Sweep, GridIsTheProductOfAxesLastFastest) {
  study::SweepOptions o;
  o.axes = {study::parseSweepAxis("vessel.speed=5,10"), study::parseSweepAxis("planner.grid_resolution=5,10")};
  o.planner = "astar";
  o.runs = 1;
  const auto runs = study::runSweep(stillWater(), o);
  ASSERT_EQ(runs.size(), 4u);
  EXPECT_EQ(runs[1].point, (std::vector<double>{5, 10}));
  EXPECT_EQ(runs[2].point, (std::vector<double>{10, 5}));
}

TEST(Sweep, RefusesBadAxesAndValues) {
  EXPECT_THROW(study::parseSweepAxis("planner.current_gain"), InputError);
  EXPECT_THROW(study::parseSweepAxis("planner.current_gain=1,x"), InputError);
  EXPECT_THROW(study::parseSweepAxis("planner.current_gain=nan"), InputError);
  const Scenario s = stillWater();
  EXPECT_THROW(study::withParameter(s, "planner.no_such_thing", 1.0), InputError);
  EXPECT_THROW(study::withParameter(s, "vessel.speed", -1.0), InputError);
  EXPECT_THROW(study::withParameter(s, "planner.goal_bias", 2.0), InputError);
  EXPECT_THROW(study::withParameter(s, "bounds", 1.0), InputError);
  EXPECT_DOUBLE_EQ(*study::withParameter(s, "planner.current_gain", 0.6).params.find("current_gain"), 0.6);
  EXPECT_TRUE(study::withParameter(s, "inflation", 1.5).inflated_islands.inside({140, 150}));
}
