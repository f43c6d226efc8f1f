// S-57 charts as coastlines (src/data/ogr_coastline.cpp). Built only with GDAL (tests/CMakeLists.txt).
// The charts are written here, per test, with GDAL's own S57 driver: its writer takes the
// chart's topology as OGR features of the primitive layers (ConnectedNode, IsolatedNode, Edge)
// and feature records that point at them (NAME_RCNM/NAME_RCID/ORNT/USAG/MASK), and the reader
// assembles the polygons from those edges as it does for a real ENC cell.
#include <gdal.h>
#include <gtest/gtest.h>
#include <ogr_api.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "usvplan/core/error.hpp"
#include "usvplan/env/obstacles.hpp"
#include "usvplan/data/coastline_reader.hpp"
#include "usvplan/data/geo.hpp"
#include "test_support.hpp"
#include "usvplan/data/scenario_loader.hpp"

namespace usvplan {
namespace {

namespace fs = std::filesystem;

const GeoOrigin kOslo{59.9, 10.6};
const Bounds kArea{{-4000, -4000}, {4000, 4000}};

fs::path scratch() { return test_support::perTestScratch("s57"); }
using test_support::refusal;


// ---------------------------------------------------------------------------------------------
// An S-57 cell writer over GDAL's S57 driver. Positions are {lon, lat} in degrees.

constexpr int kRcnmIsolatedNode = 110, kRcnmConnectedNode = 120, kRcnmEdge = 130;
constexpr int kObjlCoalne = 30, kObjlLndare = 71, kObjlMcovr = 302;
constexpr int kPrimPoint = 1, kPrimLine = 2, kPrimArea = 3;
constexpr int kUsagExterior = 1, kUsagInterior = 2;

class ChartWriter {
 public:
  explicit ChartWriter(const fs::path& file) {
    GDALAllRegister();
    GDALDriverH driver = GDALGetDriverByName("S57");
    EXPECT_NE(driver, nullptr) << "GDAL has no S57 driver";
    if (driver != nullptr) ds_ = GDALCreate(driver, file.c_str(), 0, 0, 0, GDT_Unknown, nullptr);
    EXPECT_NE(ds_, nullptr) << "cannot create " << file << ": " << CPLGetLastErrorMsg();
  }
  ~ChartWriter() {
    if (ds_ != nullptr) GDALClose(ds_);  // writes the file
  }
  ChartWriter(const ChartWriter&) = delete;
  ChartWriter& operator=(const ChartWriter&) = delete;

  /// A closed ring as one edge from and to one connected node at ring[0]; returns the edge.
  int ring(const std::vector<Vec2>& ring) {
    const int node = primitiveNode("ConnectedNode", kRcnmConnectedNode, ring.front());
    return edge(node, node, {ring.begin() + 1, ring.end()});
  }
  /// An open line as one edge between two connected nodes; returns the edge.
  int line(const std::vector<Vec2>& pts) {
    const int a = primitiveNode("ConnectedNode", kRcnmConnectedNode, pts.front());
    const int b = primitiveNode("ConnectedNode", kRcnmConnectedNode, pts.back());
    return edge(a, b, {pts.begin() + 1, pts.end() - 1});
  }
  int isolatedNode(Vec2 p) { return primitiveNode("IsolatedNode", kRcnmIsolatedNode, p); }

  /// An area feature bounded by `edges` (edge, usage: exterior or interior).
  void area(const char* cls, int objl, const std::vector<std::pair<int, int>>& edges, int catcov = 0) {
    std::vector<int> rcid, usag;
    for (const auto& [e, u] : edges) rcid.push_back(e), usag.push_back(u);
    feature(cls, objl, kPrimArea, std::vector<int>(edges.size(), kRcnmEdge), rcid, usag, catcov);
  }
  void lineFeature(const char* cls, int objl, int edge_id) {
    feature(cls, objl, kPrimLine, {kRcnmEdge}, {edge_id}, {255}, 0);
  }
  void pointFeature(const char* cls, int objl, int node) {
    feature(cls, objl, kPrimPoint, {kRcnmIsolatedNode}, {node}, {255}, 0);
  }

 private:
  OGRFeatureH newFeature(const char* layer_name, OGRLayerH* layer) {
    *layer = GDALDatasetGetLayerByName(ds_, layer_name);
    EXPECT_NE(*layer, nullptr) << layer_name;
    return OGR_F_Create(OGR_L_GetLayerDefn(*layer));
  }
  static void set(OGRFeatureH f, const char* field, int value) {
    const int i = OGR_F_GetFieldIndex(f, field);
    ASSERT_GE(i, 0) << field;
    OGR_F_SetFieldInteger(f, i, value);
  }
  static void setList(OGRFeatureH f, const char* field, const std::vector<int>& values) {
    const int i = OGR_F_GetFieldIndex(f, field);
    ASSERT_GE(i, 0) << field;
    OGR_F_SetFieldIntegerList(f, i, static_cast<int>(values.size()), values.data());
  }
  void write(OGRLayerH layer, OGRFeatureH f) {
    EXPECT_EQ(OGR_L_CreateFeature(layer, f), OGRERR_NONE) << CPLGetLastErrorMsg();
    OGR_F_Destroy(f);
  }
  int primitiveNode(const char* layer_name, int rcnm, Vec2 p) {
    if (ds_ == nullptr) return 0;
    OGRLayerH layer = nullptr;
    OGRFeatureH f = newFeature(layer_name, &layer);
    const int id = next_rcid_++;
    set(f, "RCNM", rcnm);
    set(f, "RCID", id);
    OGRGeometryH g = OGR_G_CreateGeometry(wkbPoint);
    OGR_G_SetPoint_2D(g, 0, p.x, p.y);
    OGR_F_SetGeometryDirectly(f, g);
    write(layer, f);
    return id;
  }
  int edge(int from, int to, const std::vector<Vec2>& between) {
    if (ds_ == nullptr) return 0;
    OGRLayerH layer = nullptr;
    OGRFeatureH f = newFeature("Edge", &layer);
    const int id = next_rcid_++;
    set(f, "RCNM", kRcnmEdge);
    set(f, "RCID", id);
    for (int k = 0; k < 2; ++k) {  // begin node (TOPI 1), end node (TOPI 2)
      set(f, fmt::format("NAME_RCNM_{}", k).c_str(), kRcnmConnectedNode);
      set(f, fmt::format("NAME_RCID_{}", k).c_str(), k == 0 ? from : to);
      set(f, fmt::format("ORNT_{}", k).c_str(), 255);
      set(f, fmt::format("USAG_{}", k).c_str(), 255);
      set(f, fmt::format("TOPI_{}", k).c_str(), k + 1);
      set(f, fmt::format("MASK_{}", k).c_str(), 255);
    }
    OGRGeometryH g = OGR_G_CreateGeometry(wkbLineString);
    for (const Vec2& p : between) OGR_G_AddPoint_2D(g, p.x, p.y);
    OGR_F_SetGeometryDirectly(f, g);
    write(layer, f);
    return id;
  }
  void feature(const char* cls, int objl, int prim, const std::vector<int>& rcnm, const std::vector<int>& rcid,
               const std::vector<int>& usag, int catcov) {
    if (ds_ == nullptr) return;
    OGRLayerH layer = nullptr;
    OGRFeatureH f = newFeature(cls, &layer);
    set(f, "RCID", next_rcid_++);
    set(f, "PRIM", prim);
    set(f, "GRUP", objl == kObjlMcovr ? 3 : 1);
    set(f, "OBJL", objl);
    set(f, "AGEN", 540);
    set(f, "FIDN", next_fidn_++);
    set(f, "FIDS", 1);
    setList(f, "NAME_RCNM", rcnm);
    setList(f, "NAME_RCID", rcid);
    setList(f, "ORNT", std::vector<int>(rcid.size(), 1));  // forward
    setList(f, "USAG", usag);
    setList(f, "MASK", std::vector<int>(rcid.size(), 255));
    if (catcov != 0) set(f, "CATCOV", catcov);
    write(layer, f);
  }

  GDALDatasetH ds_{nullptr};
  int next_rcid_{1};
  int next_fidn_{1};
};

// The chart of most tests, around kOslo (59.9 N, 10.6 E; the bounds are about +-0.0716 deg of
// longitude and +-0.0359 deg of latitude):
//   LNDARE 0: a square island 10.59..10.61 E x 59.91..59.92 N with a lake (a hole);
//   LNDARE 1: two triangles in one area feature (two exterior boundaries);
//   LNDARE 2: a mainland 10.62..10.75 E x 59.85..59.88 N, crossing the bounds' south-east corner;
//   LNDARE 3: an islet charted as a point; LNDARE 4: a spit charted as a line;
//   LNDARE 5: an island far away (11.5 E, 60.5 N);
//   COALNE: the square's edge; M_COVR: the cell's coverage, 10.45..10.8 E x 59.84..60.6 N.
const std::vector<Vec2> kSquare{{10.59, 59.91}, {10.61, 59.91}, {10.61, 59.92}, {10.59, 59.92}};
const std::vector<Vec2> kLake{{10.595, 59.913}, {10.595, 59.917}, {10.605, 59.917}, {10.605, 59.913}};
const std::vector<Vec2> kWestTriangle{{10.56, 59.89}, {10.57, 59.89}, {10.565, 59.895}};
const std::vector<Vec2> kEastTriangle{{10.63, 59.89}, {10.64, 59.89}, {10.635, 59.895}};
const std::vector<Vec2> kMainland{{10.62, 59.85}, {10.75, 59.85}, {10.75, 59.88}, {10.62, 59.88}};
const std::vector<Vec2> kFarIsland{{11.5, 60.5}, {11.51, 60.5}, {11.51, 60.51}, {11.5, 60.51}};

fs::path writeChart(const fs::path& file, bool with_coverage = true) {
  ChartWriter w(file);
  if (with_coverage) {
    const int cov = w.ring({{10.45, 59.84}, {11.8, 59.84}, {11.8, 60.6}, {10.45, 60.6}});
    w.area("M_COVR", kObjlMcovr, {{cov, kUsagExterior}}, 1);
  }
  const int square = w.ring(kSquare), lake = w.ring(kLake);
  w.area("LNDARE", kObjlLndare, {{square, kUsagExterior}, {lake, kUsagInterior}});
  w.area("LNDARE", kObjlLndare, {{w.ring(kWestTriangle), kUsagExterior}, {w.ring(kEastTriangle), kUsagExterior}});
  w.area("LNDARE", kObjlLndare, {{w.ring(kMainland), kUsagExterior}});
  w.pointFeature("LNDARE", kObjlLndare, w.isolatedNode({10.62, 59.905}));
  w.lineFeature("LNDARE", kObjlLndare, w.line({{10.58, 59.93}, {10.585, 59.933}, {10.59, 59.935}}));
  w.area("LNDARE", kObjlLndare, {{w.ring(kFarIsland), kUsagExterior}});
  w.lineFeature("COALNE", kObjlCoalne, square);
  return file;
}

Vec2 local(const LocalProjection& proj, Vec2 lonlat) { return proj.toLocal(LatLon{lonlat.y, lonlat.x}); }

/// The polygon of `land` that contains the projection of `lonlat`; fails the test if none.
const Polygon* landAt(const std::vector<Polygon>& land, const LocalProjection& proj, Vec2 lonlat) {
  const int i = ObstacleMap(land).containing(local(proj, lonlat));
  EXPECT_GE(i, 0) << "no land polygon at " << lonlat.x << " E " << lonlat.y << " N";
  return i >= 0 ? &land[static_cast<std::size_t>(i)] : nullptr;
}

double distanceToVertices(const Polygon& p, Vec2 q) {
  double best = 1e300;
  for (const Vec2& v : p) best = std::min(best, distance(v, q));
  return best;
}

bool hasNote(const std::vector<std::string>& notes, const std::string& text) {
  return std::any_of(notes.begin(), notes.end(), [&](const std::string& n) { return n.find(text) != std::string::npos; });
}

// ---------------------------------------------------------------------------------------------

/// The reader's options with Douglas–Peucker tolerance `m` (0: not simplified).
CoastlineOptions simplifiedTo(double m) {
  CoastlineOptions o;
  o.tolerance = m;
  return o;
}

TEST(CoastlineS57, BuildReportsGdal) { EXPECT_EQ(s57Support().rfind("GDAL ", 0), 0u) << s57Support(); }

TEST(CoastlineS57, LandAreasProjectedAndClipped) {
  const fs::path chart = writeChart(scratch() / "oslo.000");
  const LocalProjection proj(kOslo);
  const Coastline c = readCoastline(chart, kArea, proj, simplifiedTo(0));
  // The square, the two triangles and the clipped mainland; not the far island, point or line.
  ASSERT_EQ(c.land.size(), 4u);
  for (const Polygon& p : c.land) {
    EXPECT_GT(polygonArea(p), 0.0);  // counter-clockwise
    EXPECT_FALSE(selfIntersecting(p));
    for (const Vec2& v : p) EXPECT_TRUE(kArea.contains(v)) << v.x << "," << v.y;
  }
  // The square: its corners are where the projection puts the chart's (1e-7 deg) vertices,
  // and its lake is filled (0.02 deg x 0.01 deg is about 1119.4 m x 1113.3 m).
  const Polygon* square = landAt(c.land, proj, {10.600, 59.915});  // the lake's middle: solid
  ASSERT_NE(square, nullptr);
  for (const Vec2& corner : kSquare) EXPECT_LT(distanceToVertices(*square, local(proj, corner)), 0.05) << corner.x;
  EXPECT_NEAR(polygonArea(*square), 1119.4 * 1113.3, 0.01 * 1119.4 * 1113.3);
  // Both triangles of the one feature are land.
  for (const auto* tri : {&kWestTriangle, &kEastTriangle}) {
    const Vec2 mid{((*tri)[0].x + (*tri)[1].x + (*tri)[2].x) / 3, ((*tri)[0].y + (*tri)[1].y + (*tri)[2].y) / 3};
    const Polygon* p = landAt(c.land, proj, mid);
    ASSERT_NE(p, nullptr);
    for (const Vec2& corner : *tri) EXPECT_LT(distanceToVertices(*p, local(proj, corner)), 0.05);
  }
  // The mainland is cut at x = 4000 and y = -4000; its north-west corner stays where it is.
  const Polygon* main = landAt(c.land, proj, {10.65, 59.87});
  ASSERT_NE(main, nullptr);
  double xmax = -1e9, ymin = 1e9, ymax = -1e9;
  for (const Vec2& v : *main) xmax = std::max(xmax, v.x), ymin = std::min(ymin, v.y), ymax = std::max(ymax, v.y);
  EXPECT_NEAR(xmax, 4000.0, 1e-6);
  EXPECT_NEAR(ymin, -4000.0, 1e-6);
  EXPECT_NEAR(ymax, -2226.6, 3.0);
  EXPECT_LT(distanceToVertices(*main, local(proj, {10.62, 59.88})), 0.05);
  // Notes: what was read, skipped and dropped.
  EXPECT_TRUE(hasNote(c.notes, "S-57 layer LNDARE read with GDAL")) << c.notes.front();
  EXPECT_TRUE(hasNote(c.notes, "4 of 6 features are areas"));
  EXPECT_TRUE(hasNote(c.notes, "LNDARE skipped: 1 point, 1 line (land charted as a point or a line has no area"));
  EXPECT_TRUE(hasNote(c.notes, "1 ring outside the outline of its feature read as land of its own"));
  EXPECT_TRUE(hasNote(c.notes, "1 hole (lakes) dropped"));
  EXPECT_TRUE(hasNote(c.notes, "4 of 5 land outlines reach the bounds"));
}

TEST(CoastlineS57, SimplifiedToTheTolerance) {
  const fs::path chart = writeChart(scratch() / "oslo.000");
  const LocalProjection proj(kOslo);
  const Coastline c = readCoastline(chart, kArea, proj, simplifiedTo(25.0));
  ASSERT_EQ(c.land.size(), 4u);
  // The densified square (hundreds of vertices in metres) is back to about its four corners.
  const Polygon* square = landAt(c.land, proj, {10.600, 59.915});
  ASSERT_NE(square, nullptr);
  EXPECT_LE(square->size(), 8u);
  for (const Vec2& corner : kSquare) EXPECT_LT(distanceToVertices(*square, local(proj, corner)), 25.0);
}

TEST(CoastlineS57, AnyFileGdalRecognisesAsS57) {
  const fs::path dir = scratch();
  writeChart(dir / "oslo.000");
  fs::copy_file(dir / "oslo.000", dir / "chart.enc");
  const Coastline c = readCoastline(dir / "chart.enc", kArea, LocalProjection(kOslo));
  EXPECT_EQ(c.land.size(), 4u);
  EXPECT_TRUE(hasNote(c.notes, "not named .000: read without its update cells"));
  // An update cell is not a chart by itself.
  fs::copy_file(dir / "oslo.000", dir / "oslo.001");
  const std::string e = refusal([&] { readCoastline(dir / "oslo.001", kArea, LocalProjection(kOslo)); });
  EXPECT_NE(e.find("oslo.001: is an S-57 update cell (.001): give the base cell (.000)"), std::string::npos) << e;
}

TEST(CoastlineS57, MissingLayerListsTheLayersPresent) {
  const fs::path dir = scratch();
  const fs::path chart = writeChart(dir / "oslo.000");
  const std::string e = refusal([&] { readCoastline(chart, kArea, LocalProjection(kOslo), {.layer = "DEPARE"}); });
  EXPECT_NE(e.find(chart.string() + ": layer: no layer 'DEPARE' in the chart: its layers are "), std::string::npos) << e;
  for (const char* layer : {"COALNE", "LNDARE", "M_COVR"}) EXPECT_NE(e.find(layer), std::string::npos) << e;
  EXPECT_EQ(e.find("DSID"), std::string::npos) << e;  // the header record is not a layer to choose

  // A cell without land: the default layer is missing, and the message says what to do.
  const fs::path sea = dir / "sea.000";
  {
    ChartWriter w(sea);
    w.lineFeature("COALNE", kObjlCoalne, w.line({{10.58, 59.93}, {10.59, 59.935}}));
  }
  const std::string none = refusal([&] { readCoastline(sea, kArea, LocalProjection(kOslo)); });
  EXPECT_NE(none.find("sea.000: has no layer LNDARE (land areas): its layers are COALNE."), std::string::npos) << none;
}

TEST(CoastlineS57, LayerWithoutPolygonsIsRefused) {
  const fs::path chart = writeChart(scratch() / "oslo.000");
  const std::string e = refusal([&] { readCoastline(chart, kArea, LocalProjection(kOslo), {.layer = "COALNE"}); });
  EXPECT_NE(e.find("layer: layer COALNE has no polygon features (1 feature: 0 points, 1 line, 0 without geometry): no "
                   "land to read (S-57 land areas are LNDARE)"),
            std::string::npos)
      << e;
  // Another area class reads like LNDARE: here the coverage, clipped to the bounds.
  const Coastline cov = readCoastline(chart, kArea, LocalProjection(kOslo), {.tolerance = 0, .layer = "M_COVR"});
  ASSERT_EQ(cov.land.size(), 1u);
  EXPECT_NEAR(polygonArea(cov.land[0]), 8000.0 * 8000.0, 1.0);
}

TEST(CoastlineS57, ChartElsewhereIsRefusedOpenWaterIsNoted) {
  const fs::path dir = scratch();
  const fs::path chart = writeChart(dir / "oslo.000");
  // Bounds 100 km away from the chart: the origin is wrong (or the chart).
  const std::string e = refusal([&] { readCoastline(chart, kArea, LocalProjection({59.0, 10.6})); });
  EXPECT_NE(e.find("oslo.000: covers longitude 10.4500 to 11.8000, latitude 59.8400 to 60.6000, which misses the "
                   "bounds"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("no polygon reaches them"), std::string::npos) << e;
  // Bounds inside the coverage but away from all land: open water, accepted with a note.
  const Coastline sea = readCoastline(chart, {{-1000, -1000}, {1000, 1000}}, LocalProjection({60.2, 11.2}));
  EXPECT_TRUE(sea.land.empty());
  EXPECT_TRUE(hasNote(sea.notes, "no land inside the bounds: the file covers them with open water"));
  // Without M_COVR the land's own extent is the coverage.
  const fs::path bare = writeChart(dir / "bare.000", false);
  const std::string e2 = refusal([&] { readCoastline(bare, kArea, LocalProjection({59.0, 10.6})); });
  EXPECT_NE(e2.find("covers longitude 10.5600 to 11.5100, latitude 59.8500 to 60.5100"), std::string::npos) << e2;
}

TEST(CoastlineS57, NotAChartIsRefusedQuietlyWithGdalsReason) {
  const fs::path dir = scratch();
  std::ofstream(dir / "junk.000") << "this is not an ISO 8211 file\n";
  ::testing::internal::CaptureStderr();
  const std::string e = refusal([&] { readCoastline(dir / "junk.000", kArea, LocalProjection(kOslo)); });
  const std::string printed = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(e.find("junk.000: cannot be read as an S-57 chart"), std::string::npos) << e;
  EXPECT_EQ(printed, "") << "GDAL printed to stderr";
  // A unit that S-57 cannot have.
  const fs::path chart = writeChart(dir / "oslo.000");
  CoastlineOptions o;
  o.units = CoordinateUnits::Metres;
  EXPECT_NE(refusal([&] { readCoastline(chart, kArea, std::nullopt, o); }).find("units: an S-57 chart is always WGS84"),
            std::string::npos);
  // And longitude/latitude needs an origin.
  EXPECT_NE(refusal([&] { readCoastline(chart, kArea, std::nullopt); }).find("needs origin"), std::string::npos);
}

TEST(CoastlineS57, ScenarioWithAChartLoadsItsIslands) {
  const fs::path dir = scratch();
  writeChart(dir / "chart.000");
  const std::string yaml = R"(format: 1
origin: {lat: 59.9, lon: 10.6}
bounds: [[-4000, -4000], [4000, 4000]]
start: {position: [-3500, 0], heading: 0}
goal: {position: [3500, 500], tolerance: 20}
vessel: {speed: 5}
coastlines: [{file: chart.000}]
)";
  const Scenario s = loadScenarioFromString(yaml, dir, "scene.yaml");
  ASSERT_EQ(s.islands.size(), 4u);
  const LocalProjection proj(kOslo);
  for (Vec2 lonlat : {Vec2{10.600, 59.915}, Vec2{10.565, 59.8915}, Vec2{10.635, 59.8915}, Vec2{10.65, 59.87}})
    EXPECT_TRUE(s.islands.inside(local(proj, lonlat))) << lonlat.x << " E " << lonlat.y << " N";
  EXPECT_FALSE(s.islands.inside(local(proj, {10.62, 59.905})));  // the point islet is not an obstacle
  EXPECT_TRUE(hasNote(s.notes, "S-57 layer LNDARE read with GDAL"));
  // A start on the chart's land is refused, naming the coastline entry.
  std::string on_land = yaml;
  on_land.replace(on_land.find("[-3500, 0]"), 10, "[0, 1670]");  // inside the square island
  const std::string e = refusal([&] { loadScenarioFromString(on_land, dir, "scene.yaml"); });
  EXPECT_NE(e.find("start.position"), std::string::npos) << e;
  EXPECT_NE(e.find("from coastlines[0] polygon"), std::string::npos) << e;
}

}  // namespace
}  // namespace usvplan
