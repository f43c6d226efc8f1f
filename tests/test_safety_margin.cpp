// A safety margin in metres (obstacles.margin, coastlines[i].margin): a true offset of each
// outline, combined with eq. 2's scale; planners keep the margin from the real shore, collisions
// are still judged against the real outline, and bad margins are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "scenario_text.hpp"
#include "usvplan/core/rng.hpp"
#include "usvplan/env/obstacles.hpp"
#include "usvplan/global/planner.hpp"

namespace usvplan {
namespace {

using test_support::replaced;
using test_support::scenarioFromText;
using test_support::scenarioRefusal;

Polygon square(Vec2 lo, double side) { return {lo, lo + Vec2{side, 0}, lo + Vec2{side, side}, lo + Vec2{0, side}}; }

/// The least and largest distance from the real outline over points every `step` metres along
/// the offset outline's edges.
std::pair<double, double> distanceRange(const Polygon& offset, const Polygon& real, double step) {
  const ObstacleMap map({real});
  double lo = 1e300, hi = 0.0;
  for (std::size_t i = 0; i < offset.size(); ++i) {
    const Vec2 a = offset[i], b = offset[(i + 1) % offset.size()];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
    for (int k = 0; k < n; ++k) {
      const double d = map.clearance(a + (b - a) * (static_cast<double>(k) / n));
      lo = std::min(lo, d);
      hi = std::max(hi, d);
    }
  }
  return {lo, hi};
}

TEST(OffsetPolygon, EveryPointOfTheOffsetKeepsTheMarginAndNoMore) {
  const Polygon real = square({0, 0}, 100);
  const Polygon off = offsetPolygon(real, 50.0);
  const auto [lo, hi] = distanceRange(off, real, 0.5);
  EXPECT_GE(lo, 50.0 - 1e-9);  // the corner chords too, thanks to the raised offset
  EXPECT_LE(hi, 50.0 * 1.003 + 0.003);
  // Area of the true offset: the square, four 100 x 50 sides and a disc of radius 50 at the corners.
  const double exact = 100.0 * 100.0 + 4 * 100.0 * 50.0 + kPi * 50.0 * 50.0;
  EXPECT_NEAR(polygonArea(off), exact, 0.01 * exact);
  EXPECT_GT(polygonArea(off), 0.0);  // counter-clockwise
}

TEST(OffsetPolygon, ZeroMarginKeepsTheOutlineAndEitherOrientationWorks) {
  const Polygon real = square({0, 0}, 10);
  EXPECT_EQ(offsetPolygon(real, 0.0), real);
  Polygon clockwise(real.rbegin(), real.rend());
  EXPECT_NEAR(polygonArea(offsetPolygon(clockwise, 5.0)), polygonArea(offsetPolygon(real, 5.0)), 1e-6);
}

TEST(OffsetPolygon, ABayNarrowerThanTwiceTheMarginCloses) {
  // A U: a 40 m wide bay, 100 m deep, open to the north.
  const Polygon u{{0, 0}, {140, 0}, {140, 120}, {90, 120}, {90, 20}, {50, 20}, {50, 120}, {0, 120}};
  const ObstacleMap wide({offsetPolygon(u, 10.0)});
  EXPECT_LT(wide.containing({70, 100}), 0) << "a 10 m margin leaves a 20 m channel in the bay";
  const ObstacleMap narrow({offsetPolygon(u, 25.0)});
  EXPECT_EQ(narrow.containing({70, 100}), 0) << "a 25 m margin closes the 40 m bay";
}

const std::string kScene = R"(format: 1
name: margin
bounds: [[-200, -200], [200, 200]]
start: {position: [-150, 0], heading: 0}
goal: {position: [150, 0], tolerance: 5}
vessel: {speed: 10, max_yaw_rate: 0.8, max_accel: 2, max_yaw_accel: 1.6, radius: 3}
obstacles:
  margin: 30
  static:
    - polygon: [[-40, -60], [40, -60], [40, 60], [-40, 60]]
)";

TEST(SafetyMargin, TheLoaderOffsetsEachIslandAfterEquationTwo) {
  const Scenario s = scenarioFromText(kScene);
  EXPECT_EQ(s.margin, 30.0);
  ASSERT_EQ(s.island_margins.size(), 1u);
  EXPECT_EQ(s.islands.polygons()[0].size(), 4u);  // the real outline is kept for collisions
  EXPECT_GE(s.inflated_islands.containing({-69.5, 0}), 0);  // 29.5 m off the west shore: inside the margin
  EXPECT_LT(s.inflated_islands.containing({-70.5, 0}), 0);  // 30.5 m: outside
  // With eq. 2 as well: the scale about the centroid first (west shore at -48), then 30 m.
  const Scenario both = scenarioFromText(replaced(kScene, "  margin: 30", "  inflation: 1.2\n  margin: 30"));
  EXPECT_GE(both.inflated_islands.containing({-77.5, 0}), 0);
  EXPECT_LT(both.inflated_islands.containing({-78.5, 0}), 0);
  // Without a margin, exactly eq. 2 as before.
  const Scenario none = scenarioFromText(replaced(kScene, "  margin: 30\n", ""));
  EXPECT_TRUE(none.island_margins.empty());
  EXPECT_EQ(none.inflated_islands.polygons()[0], none.islands.polygons()[0]);
}

TEST(SafetyMargin, EveryPlannerKeepsTheMarginFromTheRealShore) {
  const Scenario s = scenarioFromText(kScene);
  for (const char* name : {"astar-time", "coc-rrtstar", "reference"}) {
    auto planner = makeGlobalPlanner(name, s.params);
    Rng rng(1);
    const PlanResult r = planner->plan(PlanRequest::fromScenario(s), rng);
    ASSERT_TRUE(r.feasible) << name << ": " << r.message;
    double least = 1e300;
    for (std::size_t i = 0; i + 1 < r.path.size(); ++i)
      least = std::min(least, s.islands.segmentClearance(r.path[i], r.path[i + 1]));
    EXPECT_GE(least, 30.0 - 1e-6) << name;
    EXPECT_LT(least, 40.0) << name << ": the route should hug the margin, not stay far off";
  }
}

TEST(SafetyMargin, ACoastlineEntryHasItsOwnMargin) {
  const auto dir = std::filesystem::temp_directory_path() / "usvplan-margin-test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "rock.geojson") << R"({"type": "Polygon", "coordinates": [[[60, 100], [100, 100], [100, 140], [60, 140], [60, 100]]]})";
  const std::string yaml = kScene + "coastlines:\n  - {file: rock.geojson, units: metres, tolerance: 0, margin: 5}\n";
  const Scenario s = loadScenarioFromString(yaml, dir, "coast.yaml");
  ASSERT_EQ(s.island_margins.size(), 2u);
  EXPECT_EQ(s.island_margins[0], 30.0);  // obstacles.margin
  EXPECT_EQ(s.island_margins[1], 5.0);   // the entry's own
  EXPECT_GE(s.inflated_islands.containing({55.5, 120}), 1);
  EXPECT_LT(s.inflated_islands.containing({54.5, 120}), 1);
}

TEST(SafetyMargin, BadMarginsAndAStartInsideTheMarginAreRefused) {
  EXPECT_NE(scenarioRefusal(replaced(kScene, "margin: 30", "margin: -1")).problem().find("must be >= 0"),
            std::string::npos);
  EXPECT_NE(scenarioRefusal(replaced(kScene, "margin: 30", "margin: 1e6")).problem().find("safety margin is in metres"),
            std::string::npos);
  EXPECT_EQ(scenarioRefusal(replaced(kScene, "margin: 30", "margin: .nan")).key(), "obstacles.margin");
  const std::string why =
      scenarioRefusal(replaced(kScene, "position: [-150, 0], heading: 0", "position: [-60, 0], heading: 0")).problem();
  EXPECT_NE(why.find("margin 30 m"), std::string::npos) << why;
}

}  // namespace
}  // namespace usvplan
