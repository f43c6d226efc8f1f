// GSHHG coastlines: shoreline pieces → polygons (shore_rings.hpp, no GMT needed), lakes kept as
// water, and — in a build with GMT — the real data read through GMT's coast module, checked
// point by point against GMT's own land/water test (`gmt select`), a client that is not ours.
#include <gtest/gtest.h>

#include <boost/geometry.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include <fmt/format.h>

#include "test_support.hpp"
#include "usvplan/core/rng.hpp"
#include "usvplan/data/coastline_reader.hpp"
#include "usvplan/data/geo.hpp"
#include "usvplan/data/scenario_loader.hpp"
#include "usvplan/data/shore_rings.hpp"
#include "usvplan/env/boost_polygon.hpp"
#include "usvplan/env/obstacles.hpp"
#include "usvplan/global/planner.hpp"
#include "usvplan/sim/simulator.hpp"

namespace usvplan {
namespace {

namespace fs = std::filesystem;
using test_support::refusal;

double area(const ShoreRing& r) {
  double a = 0.0;
  for (std::size_t i = 0, j = r.size() - 1; i < r.size(); j = i++) a += r[j].cross(r[i]);
  return 0.5 * a;
}

const ShoreBox kBox{{0, 0}, {10, 10}};

TEST(ShoreRings, ClosedRingsPassAndBinPiecesJoin) {
  // A closed island, and another one cut at a bin edge (x = 5) into two pieces.
  const ShorePiece island{{{1, 1}, {2, 1}, {2, 2}, {1, 2}, {1, 1}}};
  const ShorePiece west{{{5, 6}, {4, 7}, {5, 8}}}, east{{{5, 8}, {6, 7}, {5, 6}}};
  const AssembledShore a = assembleShoreRings({island, east, west}, kBox, true, 1e-9);
  ASSERT_EQ(a.rings.size(), 2u);
  EXPECT_EQ(a.joined, 1u);
  EXPECT_EQ(a.closed_on_edge, 0u);
  EXPECT_NEAR(area(a.rings[0]), 1.0, 1e-12);
  EXPECT_NEAR(area(a.rings[1]), 2.0, 1e-12);  // the diamond 4..6 x 6..8
}

TEST(ShoreRings, ALineAcrossTheWindowClosesAlongItsEdgeCounterClockwise) {
  // Land on the left: walking from the top edge down to the bottom edge at x = 3, the land is
  // east of the line, so the ring follows the edge east along the bottom and north up the
  // right side: the corners (10, 0) and (10, 10) are land, (0, 0) is not.
  const ShorePiece coast{{{3, 10}, {3, 0}}};
  const AssembledShore land = assembleShoreRings({coast}, kBox, true, 1e-9);
  ASSERT_EQ(land.rings.size(), 1u);
  EXPECT_EQ(land.closed_on_edge, 1u);
  EXPECT_NEAR(area(land.rings[0]), 70.0, 1e-9);
  const ObstacleMap east({land.rings[0]});
  EXPECT_TRUE(east.inside({9.9, 0.1}));
  EXPECT_TRUE(east.inside({9.9, 9.9}));
  EXPECT_FALSE(east.inside({0.1, 0.1}));
  // The same line as a lake shore (GSHHG keeps land on the left, so the lake is on the right):
  // the lake is the west part.
  const AssembledShore lake = assembleShoreRings({coast}, kBox, false, 1e-9);
  ASSERT_EQ(lake.rings.size(), 1u);
  EXPECT_NEAR(area(lake.rings[0]), 30.0, 1e-9);
}

TEST(ShoreRings, TwoLinesMakeOneRingAndALooseEndIsDropped) {
  // A peninsula from the bottom edge and back: two lines (bin-cut) that meet at (5, 5).
  const ShorePiece up{{{4, 0}, {4, 5}, {5, 5}}}, down{{{5, 5}, {6, 5}, {6, 0}}};
  // Land on the left of 4,0 → 4,5 → 6,5 → 6,0 is outside the peninsula: the water is the bump.
  const AssembledShore a = assembleShoreRings({up, down}, kBox, true, 1e-9);
  ASSERT_EQ(a.rings.size(), 1u);
  EXPECT_NEAR(area(a.rings[0]), 100.0 - 10.0, 1e-9);
  // Two lines that stay apart (both cross the window) close into two rings.
  const ShorePiece l1{{{2, 10}, {2, 0}}}, l2{{{8, 0}, {8, 10}}};
  const AssembledShore b = assembleShoreRings({l1, l2}, kBox, true, 1e-9);
  ASSERT_EQ(b.rings.size(), 1u);  // land between x = 2 and x = 8: one ring through both lines
  EXPECT_NEAR(area(b.rings[0]), 60.0, 1e-9);
  // A line that ends in open water cannot be closed truthfully.
  const ShorePiece loose{{{2, 10}, {2, 5}}};
  const AssembledShore c = assembleShoreRings({loose}, kBox, true, 1e-9);
  EXPECT_EQ(c.rings.size(), 0u);
  EXPECT_EQ(c.dropped, 1u);
}

ShoreRing square(double x0, double y0, double side) { return {{x0, y0}, {x0 + side, y0}, {x0 + side, y0 + side}, {x0, y0 + side}}; }

TEST(LandWithLakes, ALakeStaysWaterAndTheStripsAreExactlyTheLand) {
  const ShoreRing land = square(0, 0, 1000), lake = square(400, 300, 200), islet = square(450, 350, 50);
  const LandPieces p = landWithLakes({{land}, {lake}});
  EXPECT_EQ(p.lakes_kept, 1u);
  double total = 0.0;
  for (const ShoreRing& r : p.polygons) {
    EXPECT_GT(area(r), 0.0);  // counter-clockwise
    EXPECT_FALSE(selfIntersecting(r));
    total += area(r);
  }
  EXPECT_NEAR(total, 1000.0 * 1000.0 - 200.0 * 200.0, 1e-3);
  const ObstacleMap map(p.polygons);
  EXPECT_FALSE(map.inside({500, 400}));  // the lake's middle is water
  EXPECT_TRUE(map.inside({100, 100}));
  EXPECT_TRUE(map.inside({500, 900}));
  EXPECT_TRUE(map.inside({500, 250}));  // land just below the lake
  // A straight line from the lake to the sea is blocked: the strips leave no gap between them.
  EXPECT_FALSE(map.segmentFree({500, 400}, {500, 1500}));
  EXPECT_FALSE(map.segmentFree({500, 400}, {-500, 400}));
  // With level 3 the islet in the lake is land again.
  const LandPieces q = landWithLakes({{land}, {lake}, {islet}});
  double total3 = 0.0;
  for (const ShoreRing& r : q.polygons) total3 += area(r);
  EXPECT_NEAR(total3, total + 50.0 * 50.0, 1e-3);
  EXPECT_TRUE(ObstacleMap(q.polygons).inside({475, 375}));
}

TEST(LandWithLakes, TwoLakesSideBySideAndNoLake) {
  const ShoreRing land = square(0, 0, 1000);
  const LandPieces p = landWithLakes({{land}, {square(100, 100, 100), square(700, 600, 100)}});
  EXPECT_EQ(p.lakes_kept, 2u);
  double total = 0.0;
  for (const ShoreRing& r : p.polygons) total += area(r);
  EXPECT_NEAR(total, 1e6 - 2e4, 1e-3);
  const ObstacleMap map(p.polygons);
  EXPECT_FALSE(map.inside({150, 150}));
  EXPECT_FALSE(map.inside({750, 650}));
  const LandPieces none = landWithLakes({{land}, {}});
  ASSERT_EQ(none.polygons.size(), 1u);
  EXPECT_EQ(none.lakes_kept, 0u);
}

// ---------------------------------------------------------------------------------------------
// The scenario keys (refusals that need no GMT data)

const char* kHead = R"(format: 1
name: gshhg
origin: {lat: 55.2, lon: 10.85}
bounds: [[-25000, -40000], [25000, 45000]]
start: {position: [9630, -36727], heading: 1.5708}
goal: {position: [0, 38966], tolerance: 300}
vessel: {speed: 10.0, radius: 5.0}
)";

std::string loadRefusal(const std::string& coastline_entry, const char* head = kHead) {
  const std::string text = std::string(head) + "coastlines:\n  - " + coastline_entry + "\n";
  return refusal([&] { loadScenarioFromString(text, fs::temp_directory_path(), "gshhg.yaml"); });
}

TEST(GshhgScenario, RefusesWhatCannotBeMeant) {
  EXPECT_NE(loadRefusal("{gshhg: full, file: x.shp}").find("either file: or gshhg:"), std::string::npos);
  EXPECT_NE(loadRefusal("{gshhg: medium}").find("full"), std::string::npos);
  EXPECT_NE(loadRefusal("{gshhg: full, levels: [2]}").find("levels nest"), std::string::npos);
  EXPECT_NE(loadRefusal("{gshhg: full, levels: [1, 3]}").find("levels nest"), std::string::npos);
  EXPECT_NE(loadRefusal("{gshhg: full, levels: []}").find("at least level 1"), std::string::npos);
  EXPECT_NE(loadRefusal("{gshhg: full, layer: L1}").find("does not apply to gshhg"), std::string::npos);
  EXPECT_NE(loadRefusal("{file: x.geojson, levels: [1]}").find("applies to gshhg: only"), std::string::npos);
  const char* no_origin = R"(format: 1
name: gshhg
bounds: [[-25000, -40000], [25000, 45000]]
start: {position: [9630, -36727], heading: 1.5708}
goal: {position: [0, 38966], tolerance: 300}
vessel: {speed: 10.0, radius: 5.0}
)";
  EXPECT_NE(loadRefusal("{gshhg: full}", no_origin).find("needs origin"), std::string::npos);
}

#ifdef USVPLAN_HAVE_GMT

const Bounds kGreatBelt{{-25000, -40000}, {25000, 45000}};
const GeoOrigin kGreatBeltOrigin{55.2, 10.85};

/// GMT's own verdict for longitude/latitude points: true where `gmt select -Df` calls it land
/// (levels 1 and 3; lakes and ponds are water), one per line of `points`.
std::vector<bool> gmtSaysLand(const std::vector<LatLon>& points, const fs::path& dir) {
  const fs::path in = dir / "points.txt", out = dir / "land.txt";
  {
    std::ofstream f(in);
    f.precision(12);
    for (std::size_t i = 0; i < points.size(); ++i) f << points[i].lon << ' ' << points[i].lat << ' ' << i << '\n';
  }
  const std::string cmd =
      fmt::format("gmt select '{}' -Df -Ns/k/s/k/s -R0/30/40/70 > '{}' 2>&1", in.string(), out.string());
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd << " (the gmt program comes with Debian's gmt package)";
  std::vector<bool> land(points.size(), false);
  std::ifstream f(out);
  double lon = 0, lat = 0;
  std::size_t i = 0;
  while (f >> lon >> lat >> i)
    if (i < land.size()) land[i] = true;
  return land;
}

TEST(GshhgThroughGmt, FullResolutionAgreesWithGmtsOwnLandTestPointByPoint) {
  const LocalProjection proj(kGreatBeltOrigin);
  CoastlineOptions o;
  o.tolerance = 0;  // the outlines as GSHHG has them
  const Coastline c = readGshhgCoastline(*gshhgRequest("full", 1), kGreatBelt, proj, o);
  ASSERT_GT(c.land.size(), 20u);  // Funen, Langeland, Zealand, Lolland and the islets between
  std::size_t vertices = 0;
  for (const Polygon& p : c.land) vertices += p.size();
  EXPECT_GT(vertices, 3000u);  // the crude level has 14 for Funen and Zealand together
  const ObstacleMap map(c.land);
  Rng rng(7);
  std::vector<Vec2> xy;
  std::vector<LatLon> geo;
  for (int i = 0; i < 2000; ++i) {
    const Vec2 p{rng.uniform(kGreatBelt.min.x, kGreatBelt.max.x), rng.uniform(kGreatBelt.min.y, kGreatBelt.max.y)};
    xy.push_back(p);
    geo.push_back(proj.toLatLon(p));
  }
  const std::vector<bool> gmt = gmtSaysLand(geo, test_support::perTestScratch("gshhg"));
  std::size_t land = 0, disagree = 0;
  for (std::size_t i = 0; i < xy.size(); ++i) {
    land += gmt[i];
    if (map.inside(xy[i]) == gmt[i]) continue;
    ++disagree;
    // Only a hair from the shore: GMT tests in degrees, we in projected metres.
    EXPECT_LT(map.nearest(xy[i]).distance, 5.0) << "at " << xy[i].x << ", " << xy[i].y << ": GMT says "
                                                 << (gmt[i] ? "land" : "water");
  }
  EXPECT_GT(land, 400u);   // both kinds are well represented
  EXPECT_LT(land, 1600u);
  EXPECT_LE(disagree, 2u);
}

TEST(GshhgThroughGmt, ALakeIsWaterWithLevelTwoAndLandWithout) {
  // Arresø, Zealand's largest lake: a voyage inside it.
  const std::string lake = R"(format: 1
name: lake
origin: {lat: 55.97, lon: 12.1}
bounds: [[-12000, -10000], [12000, 10000]]
start: {position: [-3000, 1000], heading: 0}
goal: {position: [3000, -1000], tolerance: 50}
vessel: {speed: 3.0, radius: 2.0}
coastlines:
  - gshhg: full
    levels: LEVELS
    tolerance: 5
)";
  const auto with = [&](const std::string& levels) {
    std::string t = lake;
    t.replace(t.find("LEVELS"), 6, levels);
    return t;
  };
  const Scenario s = loadScenarioFromString(with("[1, 2]"), fs::temp_directory_path(), "lake.yaml");
  EXPECT_FALSE(s.islands.inside(s.start.position));
  EXPECT_FALSE(s.islands.inside(s.goal.position));
  EXPECT_FALSE(s.islands.segmentFree(s.start.position, {-3000, 9000}));  // the lake is closed
  bool noted = false;
  for (const std::string& n : s.notes) noted |= n.find("1 lake inside land kept as water") != std::string::npos;
  EXPECT_TRUE(noted);
  EXPECT_NE(refusal([&] { loadScenarioFromString(with("[1]"), fs::temp_directory_path(), "lake.yaml"); }).find("inside"),
            std::string::npos);
}

TEST(GshhgThroughGmt, AMissingResolutionNamesItsPackage) {
  const fs::path empty = test_support::perTestScratch("gshhg-empty");
  ::setenv("USVPLAN_GSHHG_DIR", empty.c_str(), 1);
  const LocalProjection proj(kGreatBeltOrigin);
  const std::string full = refusal([&] { readGshhgCoastline(*gshhgRequest("full", 1), kGreatBelt, proj); });
  const std::string crude = refusal([&] { readGshhgCoastline(*gshhgRequest("crude", 1), kGreatBelt, proj); });
  ::unsetenv("USVPLAN_GSHHG_DIR");
  EXPECT_NE(full.find("apt-get install gmt-gshhg-full"), std::string::npos) << full;
  EXPECT_NE(crude.find("apt-get install gmt-gshhg-low"), std::string::npos) << crude;
}

TEST(GshhgThroughGmt, OpenSeaAndAllLandWindows) {
  // The middle of the North Sea: no shoreline, and the centre is water: no land.
  const LocalProjection sea({56.5, 3.5});
  const Coastline none = readGshhgCoastline(*gshhgRequest("low", 1), {{-5000, -5000}, {5000, 5000}}, sea);
  EXPECT_TRUE(none.land.empty());
  // Inland Jutland, far from any shore at 10 km: all land.
  const LocalProjection inland({56.2, 9.3});
  const Coastline all = readGshhgCoastline(*gshhgRequest("low", 1), {{-2000, -2000}, {2000, 2000}}, inland);
  ASSERT_EQ(all.land.size(), 1u);
  EXPECT_TRUE(ObstacleMap(all.land).inside({0, 0}));
}

// The archipelago voyage (scenarios/archipelago): a chart of thousands of islands, and a route
// through its channels that keeps the 50 m margin from every real shore, measured by
// Boost.Geometry (not by usvplan's own obstacle queries).
TEST(GshhgThroughGmt, TheArchipelagoRouteKeepsFiftyMetresFromEveryShore) {
  const Scenario s = loadScenario(fs::path(USVPLAN_SOURCE_DIR) / "scenarios" / "archipelago" / "turku-uto.yaml");
  ASSERT_GT(s.islands.size(), 2000u);
  std::size_t vertices = 0;
  for (const Polygon& p : s.islands.polygons()) vertices += p.size();
  EXPECT_GT(vertices, 30000u);
  EXPECT_EQ(s.ships.size(), 20u);
  EXPECT_TRUE(s.current->timeVarying());
  Rng rng(1);
  const PlanResult r = makeGlobalPlanner("astar", s.params)->plan(voyagePlanRequest(s), rng);
  ASSERT_TRUE(r.feasible) << r.message;
  EXPECT_GT(r.path_length, 80000.0);
  std::vector<BoostPolygon> shores;
  for (const Polygon& p : s.islands.polygons()) shores.push_back(toBoost(p));
  double least = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < r.path.size(); ++k) {
    const BoostSegment leg(BoostPoint(r.path[k].x, r.path[k].y), BoostPoint(r.path[k + 1].x, r.path[k + 1].y));
    for (const BoostPolygon& shore : shores) least = std::min(least, boost::geometry::distance(leg, shore));
  }
  EXPECT_GE(least, 50.0 - 1e-6);
  EXPECT_LT(least, 60.0);  // the channels are narrow: the route does go near the margin
}

#else

TEST(GshhgWithoutGmt, IsRefusedNamingTheLibrary) {
  const std::string why = refusal([&] {
    readGshhgCoastline(*gshhgRequest("full", 1), {{-1000, -1000}, {1000, 1000}}, LocalProjection({55.2, 10.85}));
  });
  EXPECT_NE(why.find("libgmt-dev"), std::string::npos) << why;
}

#endif

}  // namespace
}  // namespace usvplan
