// Real data: projection and times (geo), the gridded current field, NetCDF currents, coastlines
// (GeoJSON, Shapefile) and AIS traffic. NetCDF fixtures are CDL text in tests/data/real/,
// turned into NetCDF by `ncgen -o` here; the Shapefiles are written here with shapelib.
#include <gtest/gtest.h>
#include <shapefil.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <string>

#include <fmt/format.h>

#include "usvplan/core/error.hpp"
#include "usvplan/env/grid_field.hpp"
#include "usvplan/data/ais_reader.hpp"
#include "usvplan/data/coastline_reader.hpp"
#include "usvplan/data/geo.hpp"
#include "usvplan/data/netcdf_reader.hpp"
#include "test_support.hpp"
#include "usvplan/data/scenario_loader.hpp"

namespace usvplan {
namespace {

namespace fs = std::filesystem;

const fs::path kData = fs::path(USVPLAN_SOURCE_DIR) / "tests" / "data" / "real";
const GeoOrigin kOslo{59.9, 10.6};
const Bounds kArea{{-4000, -4000}, {4000, 4000}};

fs::path scratch() { return test_support::perTestScratch("real"); }
using test_support::refusal;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void spit(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << "fixture has no '" << from << "'";
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

/// CDL text -> NetCDF file via ncgen (netcdf-bin).
fs::path ncgen(const fs::path& dir, const std::string& stem, const std::string& cdl) {
  const fs::path cdl_file = dir / (stem + ".cdl"), nc = dir / (stem + ".nc");
  spit(cdl_file, cdl);
  const std::string cmd = fmt::format("ncgen -o '{}' '{}' 2>&1", nc.string(), cdl_file.string());
  const int rc = std::system(cmd.c_str());
  if (rc != 0) ADD_FAILURE() << "ncgen failed (is netcdf-bin installed?): " << cmd;
  return nc;
}


// ---------------------------------------------------------------------------------------------
// geo: projection and times

TEST(GeoProjection, OriginIsZeroAndDegreesMatchTheEllipsoid) {
  const LocalProjection proj(kOslo);
  const Vec2 o = proj.toLocal({59.9, 10.6});
  EXPECT_NEAR(o.x, 0.0, 1e-6);
  EXPECT_NEAR(o.y, 0.0, 1e-6);
  // WGS84 at 59.9N: meridian radius M and parallel radius N cos(lat), per 0.01 degree.
  const double a = 6378137.0, e2 = 0.00669437999014, phi = 59.9 * kPi / 180.0;
  const double w = std::sqrt(1.0 - e2 * std::sin(phi) * std::sin(phi));
  const double north = a * (1.0 - e2) / (w * w * w) * 0.01 * kPi / 180.0;
  const double east = a / w * std::cos(phi) * 0.01 * kPi / 180.0;
  const Vec2 n = proj.toLocal({59.91, 10.6}), e = proj.toLocal({59.9, 10.61});
  EXPECT_NEAR(n.y, north, 0.5);  // over 0.01 degree the curvature changes negligibly
  EXPECT_NEAR(n.x, 0.0, 1e-6);
  EXPECT_NEAR(e.x, east, 0.5);
  EXPECT_GT(e.y, 0.0);  // a parallel curves north of the origin's tangent plane
  EXPECT_LT(e.y, 0.05);
}

TEST(GeoProjection, InverseRoundTripsAndWrapsLongitude) {
  const LocalProjection proj(kOslo);
  for (const Vec2 p : {Vec2{0, 0}, Vec2{12345, -6789}, Vec2{-40000, 25000}}) {
    const LatLon g = proj.toLatLon(p);
    const Vec2 back = proj.toLocal(g);
    EXPECT_NEAR(back.x, p.x, 1e-6);
    EXPECT_NEAR(back.y, p.y, 1e-6);
  }
  // 370.6 degrees east is 10.6 degrees east.
  const Vec2 w = proj.toLocal({59.95, 370.6});
  EXPECT_NEAR(w.x, 0.0, 1e-6);
  EXPECT_GT(w.y, 5000.0);
  EXPECT_NEAR(toLatLon(kOslo, {0, 0}).lon, 10.6, 1e-9);
}

TEST(GeoProjection, AzimuthalEquidistantKeepsDistanceFromOrigin) {
  // Geodesic 59.9N 10.6E -> 60.9N 10.6E along the meridian: 111 420.1 m (meridian arc, WGS84).
  const LocalProjection aeqd(kOslo, ProjectionKind::AzimuthalEquidistant);
  const Vec2 p = aeqd.toLocal({60.9, 10.6});
  EXPECT_NEAR(p.norm(), 111420.1, 2.0);
  EXPECT_NE(aeqd.definition().find("+proj=aeqd"), std::string::npos);
}

TEST(GeoProjection, EastAngleIsMeridianConvergence) {
  const LocalProjection proj(kOslo);
  EXPECT_NEAR(proj.eastAngle({0, 0}), 0.0, 1e-9);
  // Transverse Mercator: convergence gamma ~ dlon * sin(lat); east of the central meridian
  // grid north points west of true north, so true east is turned counter-clockwise... by -gamma.
  const Vec2 east_point = proj.toLocal({59.9, 11.1});
  const double gamma = 0.5 * kPi / 180.0 * std::sin(59.9 * kPi / 180.0);
  EXPECT_NEAR(proj.eastAngle(east_point), gamma, 2e-4);
}

TEST(UtcTime, ParsesIsoAndCfUnits) {
  EXPECT_EQ(parseUtcTime("2024-01-01T06:00:00Z").value(), 1704088800.0);
  EXPECT_EQ(parseUtcTime("2024-01-01 06:00:00").value(), 1704088800.0);
  EXPECT_EQ(parseUtcTime("2024/01/01 06:00").value(), 1704088800.0);
  EXPECT_EQ(parseUtcTime("2024-01-01T08:00:00+02:00").value(), 1704088800.0);
  EXPECT_EQ(parseUtcTime("1970-01-01").value(), 0.0);
  EXPECT_NEAR(parseUtcTime("2024-02-29T00:00:00.25").value(), 1709164800.25, 1e-6);
  EXPECT_FALSE(parseUtcTime("2023-02-29"));
  EXPECT_FALSE(parseUtcTime("yesterday"));
  EXPECT_FALSE(parseUtcTime("2024-01-01T25:00"));
  EXPECT_EQ(formatUtcTime(1704088800.0), "2024-01-01T06:00:00Z");

  const auto h = parseCfTimeUnits("hours since 1950-01-01").value();
  EXPECT_EQ(h.seconds_per_unit, 3600.0);
  EXPECT_EQ(h.reference, -631152000.0);
  EXPECT_EQ(parseCfTimeUnits("days since 1970-01-01T00:00:00Z")->seconds_per_unit, 86400.0);
  EXPECT_EQ(parseCfTimeUnits("seconds since 2024-01-01 00:00:00")->reference, 1704067200.0);
  EXPECT_FALSE(parseCfTimeUnits("fortnights since 2024-01-01"));
  EXPECT_FALSE(parseCfTimeUnits("m s-1"));
}

// ---------------------------------------------------------------------------------------------
// GridCurrentField

CurrentGrid bilinearGrid() {
  // u = 1 + 0.002 x - 0.001 y + 1e-6 x y (bilinear: reproduced exactly), v = 0.5 y / 1000,
  // on a non-uniform 3 x 4 grid; two time steps, the second doubling u.
  CurrentGrid g;
  g.x = {-1000, 0, 500};
  g.y = {-1000, -200, 300, 1000};
  g.t = {0, 100};
  for (int k = 0; k < 2; ++k)
    for (double y : g.y)
      for (double x : g.x) {
        g.u.push_back(static_cast<float>((1.0 + 0.002 * x - 0.001 * y + 1e-6 * x * y) * (k + 1)));
        g.v.push_back(static_cast<float>(0.5 * y / 1000.0));
      }
  return g;
}

TEST(GridField, BilinearInSpaceLinearInTime) {
  const GridCurrentField f(bilinearGrid());
  EXPECT_TRUE(f.timeVarying());
  for (const Vec2 p : {Vec2{-1000, -1000}, Vec2{-731, 123}, Vec2{250, -600}, Vec2{499, 999}}) {
    const double u0 = 1.0 + 0.002 * p.x - 0.001 * p.y + 1e-6 * p.x * p.y;
    EXPECT_NEAR(f.at(p, 0).x, u0, 1e-6) << p.x << "," << p.y;
    EXPECT_NEAR(f.at(p, 0).y, 0.5 * p.y / 1000.0, 1e-6);
    EXPECT_NEAR(f.at(p, 25).x, 1.25 * u0, 1e-6);   // a quarter of the way to the doubled step
    EXPECT_NEAR(f.at(p, 100).x, 2.0 * u0, 1e-6);
    EXPECT_NEAR(f.at(p, 500).x, 2.0 * u0, 1e-6);   // held after the last step
    EXPECT_NEAR(f.at(p, -50).x, u0, 1e-6);         // and before the first
    EXPECT_TRUE(f.hasData(p, 0));
  }
}

// The planners' speed bound samples a gridded field at its time steps only: |v| is convex in t
// between steps, so the largest speed over any interval is at its ends or a step (checked here
// against dense sampling), as long as the land mask does not change from step to step.
TEST(GridField, TimeBreakpointsAreTheStepsAndTheSpeedPeaksThere) {
  CurrentGrid g = bilinearGrid();
  g.t = {0, 100, 250};
  const std::size_t per_step = g.x.size() * g.y.size();
  for (std::size_t i = 0; i < per_step; ++i) {  // a third step that turns the flow round
    g.u.push_back(-g.u[i]);
    g.v.push_back(g.v[per_step + i] + 0.3f);
  }
  const GridCurrentField f(g);
  const auto b = f.timeBreakpoints(-10, 300);
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ(*b, (std::vector<double>{0, 100, 250}));
  EXPECT_EQ(*f.timeBreakpoints(50, 200), (std::vector<double>{100}));
  for (const Vec2 p : {Vec2{-731, 123}, Vec2{250, -600}, Vec2{-999, 999}})
    for (const auto& [t0, t1] : {std::pair{30.0, 220.0}, std::pair{0.0, 250.0}, std::pair{120.0, 130.0}}) {
      double dense = 0.0, sparse = std::max(f.at(p, t0).norm(), f.at(p, t1).norm());
      for (double t = t0; t <= t1; t += 0.25) dense = std::max(dense, f.at(p, t).norm());
      const std::vector<double> steps = f.timeBreakpoints(t0, t1).value();
      for (double t : steps) sparse = std::max(sparse, f.at(p, t).norm());
      EXPECT_GE(sparse, dense - 1e-12) << p.x << "," << p.y << " [" << t0 << ", " << t1 << "]";
    }
  // A mask that changes between steps breaks the linearity: no breakpoints are claimed.
  CurrentGrid h = g;
  h.u[2 * per_step] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(GridCurrentField(h).timeBreakpoints(0, 300).has_value());
  // A sum with the eddies of scene 3 is not piecewise linear; a static grid has none.
  CurrentGrid one = bilinearGrid();
  one.t = {0};
  one.u.resize(per_step);
  one.v.resize(per_step);
  EXPECT_TRUE(GridCurrentField(one).timeBreakpoints(0, 100)->empty());
}

TEST(GridField, OutsideTheGridHasNoData) {
  const GridCurrentField f(bilinearGrid());
  for (const Vec2 p : {Vec2{-1001, 0}, Vec2{501, 0}, Vec2{0, 1000.5}, Vec2{0, -2000}}) {
    EXPECT_FALSE(f.hasData(p, 0));
    EXPECT_EQ(f.at(p, 0), Vec2{});
  }
}

TEST(GridField, LandNodesAreLeftOutOfTheAverage) {
  CurrentGrid g;
  g.x = {0, 100};
  g.y = {0, 100};
  g.t = {0};
  const float nan = std::nanf("");
  // Node (100, 100) is land; the other three carry u = 1, 2, 3.
  g.u = {1, 2, 3, nan};
  g.v = {0, 0, 0, nan};
  const GridCurrentField f(g);
  EXPECT_FALSE(f.hasData({100, 100}, 0));  // on the land node itself
  EXPECT_EQ(f.at({100, 100}, 0), Vec2{});
  // Halfway along the top edge: only the sea node (0, 100) counts.
  EXPECT_NEAR(f.at({50, 100}, 0).x, 3.0, 1e-6);
  EXPECT_TRUE(f.hasData({50, 100}, 0));
  // Centre: weights 1/4 each on 1, 2, 3 renormalised to thirds.
  EXPECT_NEAR(f.at({50, 50}, 0).x, 2.0, 1e-6);
  // Near the land node the sea nodes hold 1 - 0.8 * 0.8 = 0.36 of the weight: land.
  EXPECT_FALSE(f.hasData({80, 80}, 0));
  EXPECT_EQ(f.at({80, 80}, 0), Vec2{});
  EXPECT_TRUE(f.hasData({70, 70}, 0));  // 1 - 0.49 = 0.51: sea
  EXPECT_EQ(f.seaNodes(0), 3u);
}

TEST(GridField, LongitudePeriodWrapsQueries) {
  CurrentGrid g;
  g.x = {350, 351};
  g.y = {0, 1};
  g.t = {0};
  g.u = {1, 2, 1, 2};
  g.v = {0, 0, 0, 0};
  g.x_period = 360;
  const GridCurrentField f(g);
  EXPECT_NEAR(f.at({-9.5, 0.5}, 0).x, 1.5, 1e-6);  // -9.5 degrees is 350.5
  EXPECT_NEAR(f.at({710.5, 0.5}, 0).x, 1.5, 1e-6);
}

TEST(GridField, RefusesBadGrids) {
  CurrentGrid g = bilinearGrid();
  g.y = {-1000, 300, -200, 1000};
  EXPECT_THROW(GridCurrentField{g}, std::invalid_argument);
  g = bilinearGrid();
  g.u.pop_back();
  EXPECT_THROW(GridCurrentField{g}, std::invalid_argument);
}

TEST(GridField, FrameTableMapsAndRotates) {
  // A frame that maps scenario metres to grid coordinates scaled by 1/1000 and turned by 0.1 rad.
  std::vector<Vec2> coords;
  std::vector<double> angles;
  const Bounds area{{-2000, -2000}, {2000, 2000}};
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) {
      const Vec2 p{-2000.0 + 2000.0 * i, -2000.0 + 2000.0 * j};
      coords.push_back(p / 1000.0);
      angles.push_back(0.1);
    }
  CurrentGrid g;
  g.x = {-3, 3};
  g.y = {-3, 3};
  g.t = {0};
  g.u = {1, 1, 1, 1};
  g.v = {0, 0, 0, 0};
  const GridCurrentField f(g, GridFrame(area, 3, 3, coords, angles));
  const Vec2 c = f.at({1234, -567}, 0);
  EXPECT_NEAR(c.angle(), 0.1, 1e-12);
  EXPECT_NEAR(c.norm(), 1.0, 1e-6);
  EXPECT_TRUE(f.hasData({2900, 0}, 0));   // grid x 2.9
  EXPECT_FALSE(f.hasData({3100, 0}, 0));  // grid x 3.1: table extended linearly, outside the grid
}

// ---------------------------------------------------------------------------------------------
// NetCDF

TEST(NetcdfReader, LatLonGridPackedWithFillAndTime) {
  const fs::path nc = ncgen(scratch(), "latlon", slurp(kData / "currents_latlon.cdl"));
  const LocalProjection proj(kOslo);
  // Bounds wide enough to hold the whole grid (the reader crops to the bounds plus one node).
  const NetcdfCurrent cur = readNetcdfCurrent(nc, {}, proj, Bounds{{-12000, -12000}, {12000, 12000}});
  ASSERT_TRUE(cur.field);
  EXPECT_EQ(cur.field->grid().x.size(), 4u);
  EXPECT_EQ(readNetcdfCurrent(nc, {}, proj, kArea).field->grid().x.size(), 3u);  // 10.5...10.7 cover +-4 km
  EXPECT_TRUE(cur.field->timeVarying());
  EXPECT_EQ(formatUtcTime(*cur.start_time), "2024-01-01T00:00:00Z");
  // The origin is node (lon 10.6, lat 59.9): uo raw 210 (surface, middle row), vo raw 550 - 500.
  const Vec2 c0 = cur.field->at({0, 0}, 0);
  EXPECT_NEAR(c0.x, 0.210, 1e-4);
  EXPECT_NEAR(c0.y, 0.050, 1e-4);
  EXPECT_NEAR(cur.field->at({0, 0}, 3 * 3600).x, 0.315, 1e-4);  // halfway to 0.420 at 6 h
  EXPECT_NEAR(cur.field->at({0, 0}, 6 * 3600).x, 0.420, 1e-4);
  // Halfway between lon 10.6 and 10.7 on 59.85 (south row): (0.200 + 0.300) / 2.
  const Vec2 mid = proj.toLocal({59.85, 10.65});
  EXPECT_NEAR(cur.field->at(mid, 0).x, 0.250, 2e-4);
  // The land node (59.95, 10.8) has no data; nearer its sea neighbour the sea values extend.
  const Vec2 land = proj.toLocal({59.95, 10.8});
  EXPECT_FALSE(cur.field->hasData(land, 0));
  EXPECT_EQ(cur.field->at(land, 0), Vec2{});
  // Just inside the north row (the row itself is the grid's edge), 0.4 of the way from 10.7 to
  // 10.8: weights 0.98 * (0.6 on sea (0.320, 0.100), 0.4 on land) and 0.02 * (0.6 on
  // (0.310, 0.050), 0.4 on (0.410, 0.050)); renormalised over the sea nodes (0.608).
  const Vec2 coast = proj.toLocal({59.949, 10.74});
  EXPECT_TRUE(cur.field->hasData(coast, 0));
  const Vec2 expect_coast =
      (Vec2{0.320, 0.100} * 0.588 + Vec2{0.310, 0.050} * 0.012 + Vec2{0.410, 0.050} * 0.008) / 0.608;
  const Vec2 got_coast = cur.field->at(coast, 0).rotated(-cur.field->frame().angle(coast));
  EXPECT_NEAR(got_coast.x, expect_coast.x, 2e-4);
  EXPECT_NEAR(got_coast.y, expect_coast.y, 2e-4);
  // North of the grid: no data.
  EXPECT_FALSE(cur.field->hasData(proj.toLocal({59.99, 10.6}), 0));
}

TEST(NetcdfReader, DepthAndStartTimeFromTheScenario) {
  const fs::path nc = ncgen(scratch(), "latlon", slurp(kData / "currents_latlon.cdl"));
  const LocalProjection proj(kOslo);
  NetcdfCurrentOptions o;
  o.depth_m = 9.0;  // nearest level: 10 m, where uo raw is 9999
  EXPECT_NEAR(readNetcdfCurrent(nc, o, proj, kArea).field->at({0, 0}, 0).x, 9.999, 1e-3);
  o = {};
  o.start_time = parseUtcTime("2024-01-01T03:00:00Z");
  const NetcdfCurrent later = readNetcdfCurrent(nc, o, proj, kArea);
  EXPECT_NEAR(later.field->at({0, 0}, 0).x, 0.315, 1e-4);
  EXPECT_NEAR(later.field->at({0, 0}, 3 * 3600).x, 0.420, 1e-4);
  o.start_time = parseUtcTime("2024-01-02T00:00:00Z");
  EXPECT_NE(refusal([&] { readNetcdfCurrent(nc, o, proj, kArea); }).find("outside the file's time span"),
            std::string::npos);
}

TEST(NetcdfReader, Longitudes0To360AreNormalised) {
  // The same grid at 350.5...350.8 E (= -9.5...-9.2), read about an origin at -9.4.
  const std::string cdl = replaced(slurp(kData / "currents_latlon.cdl"), "longitude = 10.5, 10.6, 10.7, 10.8",
                                   "longitude = 350.5, 350.6, 350.7, 350.8");
  const fs::path nc = ncgen(scratch(), "wrap", cdl);
  const LocalProjection proj({59.9, -9.4});
  const NetcdfCurrent cur = readNetcdfCurrent(nc, {}, proj, kArea);
  EXPECT_NEAR(cur.field->at({0, 0}, 0).x, 0.210, 1e-4);
}

TEST(NetcdfReader, ProjectedMetresStaticWithMissingValue) {
  const fs::path nc = ncgen(scratch(), "xy", slurp(kData / "currents_xy.cdl"));
  const NetcdfCurrent cur = readNetcdfCurrent(nc, {}, std::nullopt, Bounds{{-1000, -1000}, {1000, 1000}});
  EXPECT_FALSE(cur.field->timeVarying());
  EXPECT_FALSE(cur.start_time);
  for (const Vec2 p : {Vec2{-1000, -1000}, Vec2{-321, 654}, Vec2{999, -10}, Vec2{-250, 999}}) {
    EXPECT_NEAR(cur.field->at(p, 0).x, 0.001 * p.x + 0.0005 * p.y, 1e-5);
    EXPECT_NEAR(cur.field->at(p, 0).y, 0.25, 1e-6);
  }
  // In the cell with the missing node (1000, 1000): weights 0.5625 (u 0), 0.1875 (u 1) and
  // 0.1875 (u 0.5), renormalised: 0.28125 / 0.9375.
  EXPECT_NEAR(cur.field->at({250, 250}, 0).x, 0.3, 1e-6);
  EXPECT_FALSE(cur.field->hasData({1000, 1000}, 0));  // the missing node
  EXPECT_FALSE(cur.field->hasData({1200, 0}, 0));
}

TEST(NetcdfReader, VariablesByNameFromTheScenario) {
  const fs::path nc = ncgen(scratch(), "xy", slurp(kData / "currents_xy.cdl"));
  NetcdfCurrentOptions o;
  o.u = "water_v";  // deliberately swapped: the names given win over recognition
  o.v = "water_u";
  const NetcdfCurrent cur = readNetcdfCurrent(nc, o, std::nullopt, Bounds{{-1000, -1000}, {1000, 1000}});
  EXPECT_NEAR(cur.field->at({500, 0}, 0).x, 0.25, 1e-6);
  EXPECT_NEAR(cur.field->at({500, 0}, 0).y, 0.5, 1e-6);
}

TEST(NetcdfReader, RefusesAMissingVariable) {
  const fs::path dir = scratch();
  const fs::path nc = ncgen(dir, "xy", slurp(kData / "currents_xy.cdl"));
  NetcdfCurrentOptions o;
  o.u = "uo";
  const std::string named = refusal([&] { readNetcdfCurrent(nc, o, std::nullopt, kArea); });
  EXPECT_NE(named.find(nc.string()), std::string::npos) << named;
  EXPECT_NE(named.find("no variable 'uo'"), std::string::npos) << named;
  // Nothing recognisable at all.
  std::string cdl = slurp(kData / "currents_latlon.cdl");
  cdl = replaced(cdl, "eastward_sea_water_velocity", "sea_surface_temperature");
  for (const char* from : {"short uo(", "uo:standard_name", "uo:units", "uo:scale_factor", "uo:add_offset",
                           "uo:_FillValue", "\n uo ="})
    cdl = replaced(cdl, from, std::string(from).replace(std::string(from).find("uo"), 2, "sst"));
  const std::string none = refusal([&] { readNetcdfCurrent(ncgen(dir, "nou", cdl), {}, LocalProjection(kOslo), kArea); });
  EXPECT_NE(none.find("no eastward current"), std::string::npos) << none;
}

TEST(NetcdfReader, RefusesUnrecognisableUnits) {
  const fs::path dir = scratch();
  const std::string time_cdl = replaced(slurp(kData / "currents_latlon.cdl"), "hours since 2024-01-01 00:00:00",
                                        "fortnights since 2024-01-01");
  const std::string t = refusal([&] { readNetcdfCurrent(ncgen(dir, "t", time_cdl), {}, LocalProjection(kOslo), kArea); });
  EXPECT_NE(t.find("time: time axis has no recognisable units 'fortnights since 2024-01-01'"), std::string::npos) << t;
  const std::string speed_cdl = replaced(slurp(kData / "currents_latlon.cdl"), "uo:units = \"m s-1\"",
                                         "uo:units = \"furlongs per fortnight\"");
  const std::string s = refusal([&] { readNetcdfCurrent(ncgen(dir, "s", speed_cdl), {}, LocalProjection(kOslo), kArea); });
  EXPECT_NE(s.find("uo: no recognisable units 'furlongs per fortnight'"), std::string::npos) << s;
}

TEST(NetcdfReader, RefusesAllFillValues) {
  std::string cdl = slurp(kData / "currents_latlon.cdl");
  const auto at = cdl.find("\n uo =");
  cdl = cdl.substr(0, at) + "}\n";  // no data section for uo/vo: every value is the fill value
  const std::string e = refusal([&] { readNetcdfCurrent(ncgen(scratch(), "fill", cdl), {}, LocalProjection(kOslo), kArea); });
  EXPECT_NE(e.find("are fill values"), std::string::npos) << e;
  EXPECT_NE(e.find("fill.nc: uo:"), std::string::npos) << e;
}

TEST(NetcdfReader, RefusesANonMonotonicAxis) {
  const std::string cdl = replaced(slurp(kData / "currents_latlon.cdl"), "latitude = 59.95, 59.9, 59.85",
                                   "latitude = 59.95, 59.85, 59.9");
  const std::string e = refusal([&] { readNetcdfCurrent(ncgen(scratch(), "mono", cdl), {}, LocalProjection(kOslo), kArea); });
  EXPECT_NE(e.find("latitude: latitude axis is not monotonic: value [2] = 59.9"), std::string::npos) << e;
}

TEST(NetcdfReader, RefusesAClassicHeaderCutShortBeforeNetcdfCSeesIt) {
  // Found by fuzz_netcdf: the header's last attribute runs past the end of the 346-byte file;
  // netCDF-C then took a name length from beyond it and asked for 3.2 GB.
  const fs::path nc = fs::path(USVPLAN_SOURCE_DIR) / "tests/data/fuzz-regressions/netcdf/oom-truncated-header-3gb.nc";
  const std::string why = refusal([&] { readNetcdfCurrent(nc, {}, std::nullopt, kArea); });
  EXPECT_NE(why.find("runs past the end of the file"), std::string::npos) << why;
  EXPECT_NE(why.find("oom-truncated-header-3gb.nc"), std::string::npos) << why;
}

TEST(NetcdfReader, RefusesAnEmptyTimeAxis) {
  // Found by fuzz_netcdf in CI: an UNLIMITED time dimension holding no record; the reader took
  // the first time of an empty axis (a null read).
  const fs::path nc = fs::path(USVPLAN_SOURCE_DIR) / "tests/data/fuzz-regressions/netcdf/crash-empty-time-axis.nc";
  const std::string why = refusal([&] { readNetcdfCurrent(nc, {}, LocalProjection(kOslo), kArea); });
  EXPECT_NE(why.find("time: has no values (its dimension has length 0)"), std::string::npos) << why;
}

TEST(NetcdfReader, RefusesAnAxisThatOverflowsInMetres) {
  // Found by fuzz_netcdf in CI: y = 3.8e305 km is infinite in metres; the grid's own check threw
  // std::invalid_argument out of the reader.
  const fs::path nc = fs::path(USVPLAN_SOURCE_DIR) / "tests/data/fuzz-regressions/netcdf/crash-axes-not-increasing.nc";
  const std::string why = refusal([&] { readNetcdfCurrent(nc, {}, std::nullopt, kArea); });
  EXPECT_NE(why.find("y: value [2] is not finite"), std::string::npos) << why;
}

TEST(NetcdfReader, RefusesLatLonWithoutOriginAndGridsElsewhere) {
  const fs::path nc = ncgen(scratch(), "latlon", slurp(kData / "currents_latlon.cdl"));
  EXPECT_NE(refusal([&] { readNetcdfCurrent(nc, {}, std::nullopt, kArea); }).find("needs origin"), std::string::npos);
  const std::string far = refusal([&] { readNetcdfCurrent(nc, {}, LocalProjection({40.0, 10.6}), kArea); });
  EXPECT_NE(far.find("does not reach the scenario's bounds"), std::string::npos) << far;
  EXPECT_NE(refusal([&] { readNetcdfCurrent("/nonexistent/x.nc", {}, std::nullopt, kArea); }).find("file not found"),
            std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// Coastlines

TEST(CoastlineReader, RefusesAFeatureWhoseTypeIsNotAString) {
  // Found by fuzz_geojson in CI: a feature's "type" is an object; json's value("type", "") threw
  // its type_error out of the reader instead of an InputError.
  const fs::path gj = fs::path(USVPLAN_SOURCE_DIR) / "tests/data/fuzz-regressions/geojson/feature-type-not-a-string.geojson";
  const std::string why = refusal([&] { readCoastline(gj, kArea, LocalProjection(kOslo), {}); });
  EXPECT_NE(why.find("features[1]: expected a Feature"), std::string::npos) << why;
}

TEST(CoastlineReader, GeoJsonPolygonsClippedAndProjected) {
  const LocalProjection proj(kOslo);
  CoastlineOptions o;
  o.tolerance = 0;
  const Coastline c = readCoastline(kData / "coast.geojson", kArea, proj, o);
  // square (its lake dropped), two rocks, the closed line, the clipped mainland; not the far one.
  ASSERT_EQ(c.land.size(), 5u);
  for (const Polygon& p : c.land) {
    EXPECT_GT(polygonArea(p), 0.0);  // counter-clockwise
    EXPECT_FALSE(selfIntersecting(p));
    for (const Vec2& v : p) EXPECT_TRUE(kArea.contains(v)) << v.x << "," << v.y;
  }
  // The square: 0.02 deg lon x 0.01 deg lat north of the origin, about 1119.4 m x 1113.3 m.
  EXPECT_NEAR(polygonArea(c.land[0]), 1119.4 * 1113.3, 0.01 * 1119.4 * 1113.3);
  // The mainland is cut at x = 4000 and y = -4000; its north edge (59.88) is ~2226 m south.
  const Polygon& main = c.land[4];
  double xmax = -1e9, ymin = 1e9, ymax = -1e9;
  for (const Vec2& v : main) xmax = std::max(xmax, v.x), ymin = std::min(ymin, v.y), ymax = std::max(ymax, v.y);
  EXPECT_NEAR(xmax, 4000.0, 1e-6);
  EXPECT_NEAR(ymin, -4000.0, 1e-6);
  EXPECT_NEAR(ymax, -2226.6, 3.0);
  bool hole_note = false, point_note = false;
  for (const auto& n : c.notes) {
    hole_note |= n.find("1 hole (lakes) dropped") != std::string::npos;
    point_note |= n.find("features[4].geometry is a Point") != std::string::npos;
  }
  EXPECT_TRUE(hole_note);
  EXPECT_TRUE(point_note);
}

TEST(CoastlineReader, RefusesAPolygonWithOnePoint) {
  const fs::path f = scratch() / "one.geojson";
  spit(f, R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {}, "geometry": {"type": "Polygon", "coordinates": [[[10.6, 59.9]]]}}]})");
  const std::string e = refusal([&] { readCoastline(f, kArea, LocalProjection(kOslo)); });
  EXPECT_NE(e.find("one.geojson: features[0].geometry.coordinates[0]: ring has 1 distinct point"), std::string::npos) << e;
}

TEST(CoastlineReader, RefusesOpenLinesAndBadJson) {
  const fs::path dir = scratch();
  spit(dir / "open.geojson", R"({"type": "LineString", "coordinates": [[10.6, 59.9], [10.61, 59.91], [10.6, 59.92]]})");
  EXPECT_NE(refusal([&] { readCoastline(dir / "open.geojson", kArea, LocalProjection(kOslo)); }).find("not closed"),
            std::string::npos);
  spit(dir / "broken.geojson", R"({"type": "FeatureCollection", "features": [)");
  EXPECT_NE(refusal([&] { readCoastline(dir / "broken.geojson", kArea, LocalProjection(kOslo)); }).find("not valid JSON"),
            std::string::npos);
  // A number beyond double's range is nlohmann's out_of_range, not a parse_error: refused as well
  // (found by fuzz_geojson in CI; it escaped as an uncaught exception).
  spit(dir / "huge.geojson", R"({"type": "Point", "coordinates": [59e905, 1]})");
  EXPECT_NE(refusal([&] { readCoastline(dir / "huge.geojson", kArea, LocalProjection(kOslo)); }).find("not valid JSON"),
            std::string::npos);
  EXPECT_NE(refusal([&] { readCoastline(kData / "coast.geojson", kArea, std::nullopt); }).find("needs origin"),
            std::string::npos);
}

/// A shapefile of polygon records written with shapelib; each record is a list of rings.
void writeShapefile(const fs::path& stem, const std::vector<std::vector<std::vector<Vec2>>>& records, bool with_prj) {
  SHPHandle h = SHPCreate(stem.string().c_str(), SHPT_POLYGON);
  ASSERT_NE(h, nullptr);
  for (const auto& rings : records) {
    std::vector<int> starts;
    std::vector<double> xs, ys;
    for (const auto& ring : rings) {
      starts.push_back(static_cast<int>(xs.size()));
      for (const Vec2& v : ring) xs.push_back(v.x), ys.push_back(v.y);
      xs.push_back(ring.front().x), ys.push_back(ring.front().y);  // shapefile rings are closed
    }
    SHPObject* o = SHPCreateObject(SHPT_POLYGON, -1, static_cast<int>(starts.size()), starts.data(), nullptr,
                                   static_cast<int>(xs.size()), xs.data(), ys.data(), nullptr, nullptr);
    SHPWriteObject(h, -1, o);
    SHPDestroyObject(o);
  }
  SHPClose(h);
  if (with_prj)
    spit(stem.string() + ".prj",
         R"(GEOGCS["GCS_WGS_1984",DATUM["D_WGS_1984",SPHEROID["WGS_1984",6378137.0,298.257223563]],PRIMEM["Greenwich",0.0],UNIT["Degree",0.0174532925199433]])");
}

TEST(CoastlineReader, ShapefileWithHoleInDegrees) {
  const fs::path dir = scratch();
  // Outer ring clockwise (shapefile convention), hole counter-clockwise.
  writeShapefile(dir / "land", {{{{10.59, 59.91}, {10.59, 59.92}, {10.61, 59.92}, {10.61, 59.91}},
                                 {{10.595, 59.913}, {10.605, 59.913}, {10.605, 59.917}, {10.595, 59.917}}},
                                {{{10.56, 59.89}, {10.565, 59.895}, {10.57, 59.89}}}},
                 true);
  const Coastline c = readCoastline(dir / "land.shp", kArea, LocalProjection(kOslo), {0, "", CoordinateUnits::Auto});
  ASSERT_EQ(c.land.size(), 2u);
  EXPECT_NEAR(polygonArea(c.land[0]), 1119.4 * 1113.3, 0.01 * 1119.4 * 1113.3);  // the hole is filled
  // The folder form with a layer name reads the same file.
  CoastlineOptions by_layer;
  by_layer.layer = "land";
  EXPECT_EQ(readCoastline(dir, kArea, LocalProjection(kOslo), by_layer).land.size(), 2u);
  by_layer.layer = "sea";
  EXPECT_NE(refusal([&] { readCoastline(dir, kArea, LocalProjection(kOslo), by_layer); }).find("no shapefile 'sea'"),
            std::string::npos);
}

TEST(CoastlineReader, AVertexFarOutsideDoesNotCoarsenTheClip) {
  // Found by fuzz_shapefile: one vertex 1.5e16 m out left Boost's integer-rescaled clip metres
  // of resolution, and land came out beyond the bounds. The ring is cut to a margin first.
  const fs::path f = scratch() / "far.geojson";
  std::ofstream(f) << R"({"type": "Polygon", "coordinates": [[[-500, -500], [-500, 500], [32.003875732421875, 500],
      [1.4811128685133824e16, -500.0000000000047], [-31.25, -500], [-500, -500]]]})";
  CoastlineOptions o;
  o.units = CoordinateUnits::Metres;
  o.tolerance = 0;
  const Coastline c = readCoastline(f, kArea, std::nullopt, o);
  ASSERT_EQ(c.land.size(), 1u);
  const double eps = 1e-6 * (kArea.width() + kArea.height());
  double xmax = -1e9;
  for (const Vec2& v : c.land[0]) {
    EXPECT_TRUE(v.x >= kArea.min.x - eps && v.x <= kArea.max.x + eps && v.y >= kArea.min.y - eps &&
                v.y <= kArea.max.y + eps) << v.x << "," << v.y;
    xmax = std::max(xmax, v.x);
  }
  EXPECT_NEAR(xmax, kArea.max.x, 1e-6);  // the long edge runs out through x = 4000
}

TEST(CoastlineReader, ShapefileInMetresIsSimplifiedWithinTolerance) {
  const fs::path dir = scratch();
  // A 720-vertex circle of radius 1500 m with a 3 m wobble, plus a square crossing the bounds.
  std::vector<Vec2> circle;
  for (int i = 0; i < 720; ++i) {
    const double a = -kTwoPi * i / 720.0;  // clockwise
    circle.push_back(Vec2::polar(1500.0 + 3.0 * std::sin(37.0 * a), a));
  }
  writeShapefile(dir / "metric", {{circle}, {{{3000, -5000}, {3000, -3000}, {5000, -3000}, {5000, -5000}}}}, false);
  CoastlineOptions o;
  o.units = CoordinateUnits::Metres;
  o.tolerance = 25.0;
  const Coastline c = readCoastline(dir / "metric.shp", kArea, std::nullopt, o);
  ASSERT_EQ(c.land.size(), 2u);
  EXPECT_LT(c.land[0].size(), 60u);
  EXPECT_GT(c.land[0].size(), 8u);
  const ObstacleMap simplified({c.land[0]});
  for (const Vec2& v : circle) EXPECT_LE(simplified.nearest(v).distance, 25.0 + 1e-6);
  EXPECT_NEAR(polygonArea(c.land[1]), 1000.0 * 1000.0, 1e-6);  // clipped to [3000, 4000] x [-4000, -3000]
  // Without units and without a .prj, metres beyond +-180 are not mistaken for degrees.
  EXPECT_NE(refusal([&] { readCoastline(dir / "metric.shp", kArea, std::nullopt); }).find("give units"),
            std::string::npos);
}

TEST(CoastlineReader, ASliverBoostClipsBadlyStaysInsideTheBounds) {
  // Found by fuzz_shapefile: two edges at x = 500, 1e-11 m apart, running out to 1e161 and 1e282
  // m. Boost's intersection gave a spike to y = 12 000 m, 8 km beyond the bounds.
  const fs::path dir = scratch();
  writeShapefile(dir / "sliver",
                 {{{{500.0000000019063, -663.99999999999989},
                    {-500, 500},
                    {500, 3.2583075614043926e+161},
                    {500.00000000000614, -3.9614081257132169e+31},
                    {-500, 1.134503866941668e+282}}}},
                 false);
  CoastlineOptions o;
  o.units = CoordinateUnits::Metres;
  const Coastline c = readCoastline(dir / "sliver.shp", kArea, LocalProjection(kOslo), o);
  ASSERT_FALSE(c.land.empty());
  for (const Polygon& poly : c.land) {
    ASSERT_GE(poly.size(), 3u);
    for (const Vec2& v : poly) {
      EXPECT_TRUE(v.finite());
      EXPECT_LE(std::abs(v.x), 4000.0 + 1e-6) << v.x << " " << v.y;
      EXPECT_LE(std::abs(v.y), 4000.0 + 1e-6) << v.x << " " << v.y;
    }
  }
}

TEST(CoastlineReader, S57NeedsGdalMessage) {
  // The refusal a build without GDAL gives an S-57 chart names the build option and the package.
  EXPECT_EQ(s57NeedsGdalMessage(),
            "S-57 charts need a build with GDAL (cmake -DUSVPLAN_WITH_GDAL=ON; Debian package libgdal-dev)");
#ifdef USVPLAN_HAVE_GDAL
  EXPECT_EQ(s57Support().rfind("GDAL ", 0), 0u) << s57Support();  // tests/test_ogr_coastline.cpp reads charts
#else
  EXPECT_EQ(s57Support(), "");
  const fs::path chart = scratch() / "chart.000";
  spit(chart, "an S-57 cell would be ISO 8211");
  const std::string e = refusal([&] { readCoastline(chart, kArea, LocalProjection(kOslo)); });
  EXPECT_EQ(e, chart.string() + ": " + s57NeedsGdalMessage());
#endif
  // Either way, an unknown format names what is expected.
  const fs::path other = scratch() / "coast.kml";
  spit(other, "<kml/>");
  EXPECT_NE(refusal([&] { readCoastline(other, kArea, LocalProjection(kOslo)); })
                .find("unknown coastline format '.kml' (expected .shp, .geojson, .json or an S-57 chart .000)"),
            std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// AIS

TEST(AisReader, OneShipPerMmsiWithCleanedTracks) {
  const LocalProjection proj(kOslo);
  const AisTraffic t = readAis(kData / "ais.csv", proj, kArea);
  ASSERT_EQ(t.ships.size(), 4u);  // 257000004 never comes inside the bounds
  EXPECT_EQ(formatUtcTime(t.start_time), "2024-01-01T00:00:00Z");
  // Ordered by reports inside the bounds, then MMSI.
  EXPECT_EQ(t.mmsi, (std::vector<std::string>{"257000001", "257000002", "257000003", "257000005"}));
  const Ship& ferry = t.ships[0];
  EXPECT_EQ(ferry.name, "FERRY, TWO");  // a quoted comma in the name
  EXPECT_EQ(ferry.radius, 60.0);        // Length / 2
  EXPECT_EQ(ferry.track.times(), (std::vector<double>{0, 300, 600}));  // the 00:06 jump is a glitch
  const Vec2 at450 = ferry.at(450).position;
  const Vec2 expect450 = (proj.toLocal({59.89, 10.6}) + proj.toLocal({59.90, 10.6})) * 0.5;
  EXPECT_NEAR(distance(at450, expect450), 0.0, 1e-6);
  EXPECT_NEAR(ferry.at(450).velocity.y, proj.toLocal({59.89, 10.6}).y / -300.0, 1e-6);
  // Out-of-order rows sorted; the repeated 00:10 and the LAT 91 report dropped; no name, no length.
  const Ship& two = t.ships[1];
  EXPECT_EQ(two.name, "MMSI 257000002");
  EXPECT_EQ(two.radius, 10.0);
  EXPECT_EQ(two.track.times(), (std::vector<double>{600, 1200}));
  EXPECT_NEAR(distance(two.at(600).position, proj.toLocal({59.91, 10.56})), 0.0, 1e-6);
  // A single report with SOG 10 kn and COG 90 (east) sails on east at 5.144 m/s.
  const Ship& tug = t.ships[2];
  EXPECT_NEAR(tug.at(0).velocity.x, 10.0 * 1852.0 / 3600.0, 1e-9);
  EXPECT_NEAR(tug.at(0).velocity.y, 0.0, 1e-9);
  EXPECT_NEAR(distance(tug.at(120).position, proj.toLocal({59.895, 10.59})), 0.0, 1e-6);
  // SOG 102.3 / COG 360 are "not available": the moored ship stays put.
  EXPECT_EQ(t.ships[3].at(5000).velocity, Vec2{});
}

TEST(AisReader, StartTimeAndMaxShips) {
  AisOptions o;
  o.start_time = parseUtcTime("2024-01-01T00:05:00Z");
  o.max_ships = 2;
  const AisTraffic t = readAis(kData / "ais.csv", LocalProjection(kOslo), kArea, o);
  ASSERT_EQ(t.ships.size(), 2u);
  EXPECT_EQ(t.ships[0].track.times(), (std::vector<double>{-300, 0, 300}));
  EXPECT_EQ(t.mmsi[1], "257000002");
}

TEST(AisReader, SkipsAReportTooFarFromTheOriginToProject) {
  // Found by fuzz_ais in CI: a report 95 deg of longitude from the origin, where the transverse
  // Mercator gives infinity; with the glitch filter off it made the ship's track infinite.
  const fs::path dir = scratch();
  spit(dir / "far.csv",
       "MMSI,BaseDateTime,LAT,LON\n1,2024-01-01T00:00:00,0.88,105.69\n1,2024-01-01T00:05:00,59.89,10.6\n"
       "1,2024-01-01T00:10:00,59.90,10.6\n");
  AisOptions o;
  o.max_speed = 0;  // no glitch filter: the far report is not dropped as a jump
  const AisTraffic t = readAis(dir / "far.csv", LocalProjection(kOslo), kArea, o);
  ASSERT_EQ(t.ships.size(), 1u);
  EXPECT_EQ(t.ships[0].track.times(), (std::vector<double>{0, 300}));
  for (const double at : {-100.0, 0.0, 600.0}) EXPECT_TRUE(t.ships[0].at(at).position.finite()) << at;
  const bool noted = std::any_of(t.notes.begin(), t.notes.end(), [](const std::string& n) {
    return n.find("1 reports too far from the origin to project skipped") != std::string::npos;
  });
  EXPECT_TRUE(noted) << ::testing::PrintToString(t.notes);
}

TEST(AisReader, RefusesAMissingColumnAndBadValues) {
  const fs::path dir = scratch();
  spit(dir / "nolat.csv", "MMSI,BaseDateTime,LON,SOG\n1,2024-01-01T00:00:00,10.6,3\n");
  const std::string e = refusal([&] { readAis(dir / "nolat.csv", LocalProjection(kOslo), kArea); });
  EXPECT_NE(e.find("nolat.csv: line 1: missing column 'LAT' (the header has: MMSI, BaseDateTime, LON, SOG)"),
            std::string::npos)
      << e;
  spit(dir / "badtime.csv", "MMSI,BaseDateTime,LAT,LON\n1,2024-01-01T00:00:00,59.9,10.6\n1,noon,59.9,10.6\n");
  EXPECT_NE(refusal([&] { readAis(dir / "badtime.csv", LocalProjection(kOslo), kArea); })
                .find("line 3: BaseDateTime 'noon' is not a time"),
            std::string::npos);
  spit(dir / "badlat.csv", "MMSI,BaseDateTime,LAT,LON\n1,2024-01-01T00:00:00,north,10.6\n");
  EXPECT_NE(refusal([&] { readAis(dir / "badlat.csv", LocalProjection(kOslo), kArea); }).find("LAT 'north' is not a number"),
            std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// Scenario keys: current.grid, coastlines, ais (the loader's real-data hook)

/// A scenario around kOslo with the given extra YAML; files resolve against `dir`.
Scenario loadWith(const fs::path& dir, const std::string& extra) {
  const std::string yaml = R"(format: 1
bounds: [[-4000, -4000], [4000, 4000]]
start: {position: [-3500, 0], heading: 0}
goal: {position: [3500, 500], tolerance: 20}
vessel: {speed: 5}
)" + extra;
  return loadScenarioFromString(yaml, dir, "scene.yaml");
}

TEST(RealDataScenario, GridSummedWithUniformAndNoOriginForMetres) {
  const fs::path dir = scratch();
  ncgen(dir, "xy", slurp(kData / "currents_xy.cdl"));
  const Scenario s = loadWith(dir, "current: {uniform: [0.1, 0], grid: {file: xy.nc}}\n");
  EXPECT_NEAR(s.current->at({500, 0}, 0).x, 0.5 + 0.1, 1e-6);
  EXPECT_NEAR(s.current->at({500, 0}, 0).y, 0.25, 1e-6);
  EXPECT_FALSE(s.current->hasData({1000, 1000}, 0));  // the grid's missing node
  EXPECT_FALSE(s.current->hasData({3000, 0}, 0));     // beyond the grid
  EXPECT_FALSE(s.start_utc);
}

TEST(RealDataScenario, CoastlinesAndAisShareTheGridClock) {
  const fs::path dir = scratch();
  ncgen(dir, "latlon", slurp(kData / "currents_latlon.cdl"));
  const Scenario s = loadWith(dir, fmt::format(R"(origin: {{lat: 59.9, lon: 10.6}}
current: {{grid: {{file: latlon.nc, u: uo, v: vo, depth: 0, start_time: "2024-01-01T03:00:00Z"}}}}
obstacles: {{inflation: 1.0, static: [{{circle: {{center: [0, -1000], radius: 50}}}}]}}
coastlines: [{{file: {}, tolerance: 0}}]
ais: {{file: {}, max_ships: 3}}
)",
                                                (kData / "coast.geojson").string(), (kData / "ais.csv").string()));
  EXPECT_EQ(s.islands.size(), 1u + 5u);
  ASSERT_EQ(s.ships.size(), 3u);
  EXPECT_EQ(formatUtcTime(*s.start_utc), "2024-01-01T03:00:00Z");
  EXPECT_EQ(s.ships[0].track.times().front(), -3.0 * 3600.0);  // the ferry's 00:00 report
  EXPECT_NEAR(s.current->at({0, 0}, 0).x, 0.315, 1e-4);
  EXPECT_TRUE(s.current->timeVarying());
  EXPECT_FALSE(s.notes.empty());
}

TEST(RealDataScenario, ReaderErrorsNameTheKeyAndTheDataFile) {
  const fs::path dir = scratch();
  const fs::path nc = ncgen(dir, "xy", slurp(kData / "currents_xy.cdl"));
  const std::string e = refusal([&] { loadWith(dir, "current: {grid: {file: xy.nc, u: uo}}\n"); });
  EXPECT_EQ(e.rfind("scene.yaml: current.grid: ", 0), 0u) << e;
  EXPECT_NE(e.find(nc.string() + ": no variable 'uo'"), std::string::npos) << e;
  const std::string clock = refusal([&] {
    loadWith(dir, "origin: {lat: 59.9, lon: 10.6}\ncurrent: {grid: {file: xy.nc, start_time: \"2024-01-01T00:00:00Z\"}}\n"
                  "ais: {file: " + (kData / "ais.csv").string() + ", start_time: \"2024-01-01T01:00:00Z\"}\n");
  });
  EXPECT_NE(clock.find("ais.start_time: differs from current.grid.start_time"), std::string::npos) << clock;
  EXPECT_NE(refusal([&] { loadWith(dir, "ais: {file: ais.csv}\n"); }).find("needs origin"), std::string::npos);
  EXPECT_NE(refusal([&] { loadWith(dir, "coastlines: [{file: a.geojson, simplify: 3}]\n"); }).find("unknown key"),
            std::string::npos);
}

TEST(RealDataScenario, StartOnACoastlineIslandIsRefusedAndFallbackIsUsed) {
  const fs::path dir = scratch();
  fs::copy_file(kData / "coast.geojson", dir / "copy.geojson");
  // The start (-3500, 0) is outside every fixture polygon; move it onto the mainland (y < -2300).
  const std::string yaml = R"(format: 1
origin: {lat: 59.9, lon: 10.6}
bounds: [[-4000, -4000], [4000, 4000]]
start: {position: [0, -3000]}
goal: {position: [3500, 500]}
vessel: {speed: 5}
coastlines: [{file: missing.shp, fallback: copy.geojson}]
)";
  const std::string e = refusal([&] { loadScenarioFromString(yaml, dir, "scene.yaml"); });
  EXPECT_NE(e.find("start.position"), std::string::npos) << e;
  EXPECT_NE(e.find("from coastlines[0] polygon 4"), std::string::npos) << e;
  const Scenario s = loadWith(dir, "origin: {lat: 59.9, lon: 10.6}\ncoastlines: [{file: missing.shp, fallback: copy.geojson}]\n");
  EXPECT_EQ(s.islands.size(), 5u);
  EXPECT_NE(s.notes.front().find("not found; using the fallback"), std::string::npos);
}

TEST(RealDataScenario, DemoCoastLoads) {
  const Scenario s = loadScenario(fs::path(USVPLAN_SOURCE_DIR) / "scenarios" / "demo-coast" / "demo-crude.yaml");
  EXPECT_GE(s.islands.size(), 3u);  // Zealand, Funen, Langeland (and a corner of Aeroe)
  EXPECT_EQ(s.ships.size(), 3u);
  EXPECT_TRUE(s.current->timeVarying());
  EXPECT_TRUE(s.current->hasData(s.start.position, 0));
  EXPECT_FALSE(s.current->hasData({-20000, 10000}, 0));  // on Funen
  EXPECT_EQ(formatUtcTime(*s.start_utc), "2024-01-01T00:00:00Z");
}

#ifdef USVPLAN_HAVE_GMT
// The demo itself: GSHHG at full resolution with a 150 m margin (a build with GMT).
TEST(RealDataScenario, DemoCoastAtFullResolutionLoads) {
  const Scenario s = loadScenario(fs::path(USVPLAN_SOURCE_DIR) / "scenarios" / "demo-coast" / "demo.yaml");
  EXPECT_GE(s.islands.size(), 50u);  // the crude level has 4 pieces here
  std::size_t vertices = 0;
  for (const Polygon& p : s.islands.polygons()) vertices += p.size();
  EXPECT_GT(vertices, 3000u);
  ASSERT_EQ(s.island_margins.size(), s.islands.size());
  for (double m : s.island_margins) EXPECT_EQ(m, 150.0);
  EXPECT_EQ(s.inflation, 1.0);
  EXPECT_EQ(s.ships.size(), 3u);
  // Every planning outline keeps 150 m from its real one.
  for (std::size_t i = 0; i < s.islands.size(); ++i)
    for (const Vec2& v : s.inflated_islands.polygons()[i]) {
      const ObstacleMap one({s.islands.polygons()[i]});
      ASSERT_GE(one.nearest(v).distance, 150.0 - 1e-6) << "island " << i;
    }
}
#endif

TEST(RealDataScenario, DemoCoastExtractMatchesTheSystemGshhs) {
  const fs::path gshhs = "/usr/share/cartopy/data/shapefiles/gshhs/c/GSHHS_c_L1.shp";
  if (!fs::exists(gshhs)) GTEST_SKIP() << gshhs << " not installed (python-cartopy-data)";
  const fs::path demo = fs::path(USVPLAN_SOURCE_DIR) / "scenarios" / "demo-coast";
  const Bounds bounds{{-25000, -40000}, {25000, 45000}};
  const LocalProjection proj({55.2, 10.85});
  CoastlineOptions o;
  o.tolerance = 100;
  const Coastline system = readCoastline(gshhs, bounds, proj, o);
  const Coastline copy = readCoastline(demo / "gshhs-great-belt.geojson", bounds, proj, o);
  ASSERT_EQ(system.land.size(), copy.land.size());
  for (std::size_t i = 0; i < system.land.size(); ++i)
    EXPECT_NEAR(polygonArea(system.land[i]), polygonArea(copy.land[i]), 1e-6 * polygonArea(system.land[i])) << i;
}

}  // namespace
}  // namespace usvplan
