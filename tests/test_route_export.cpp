// Routes out (report/route_export, report/route_from_run; docs/routes.md): each format read
// back — the XML with pugixml, the JSON with nlohmann — to 1e-6 degrees; the QGroundControl
// items; the refusals; and `plan|simulate --export` end to end.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <pugixml.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/data/gpx_reader.hpp"
#include "usvplan/data/geo.hpp"
#include "usvplan/report/route_export.hpp"
#include "usvplan/report/route_from_run.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace usvplan;
namespace cli_test = usvplan::cli_test;

constexpr double kDeg = 1e-6;  // what a round trip must keep, degrees
constexpr double kPi = 3.14159265358979323846;

fs::path scratch() { return cli_test::scratchDir("route-export"); }

RouteExport sample() {
  RouteExport r;
  r.name = "harbour & <approach>";
  r.description = "test route";
  r.cruise_speed_mps = 3.5;
  r.route = {{"start", {55.2, 10.85}, 5, 0},
             {"WP1", {55.2012345678, 10.8512345678}, 5, 30},
             {"goal", {55.21, -0.0000001}, 12.5, 0}};
  r.track = {{1717228800.0, {55.2, 10.85}, 0.0, 3.0},          // bow east
             {1717228800.1, {55.2000001, 10.8500015}, kPi / 2, 3.1},  // north
             {1717228801.5, {55.2000002, 10.850003}, -kPi / 2, 2.9}};  // south
  return r;
}

std::vector<std::pair<double, double>> lonLatPairs(const std::string& text) {
  std::vector<std::pair<double, double>> out;
  std::istringstream in(text);
  for (std::string tuple; in >> tuple;) {
    double lon = 0, lat = 0;
    EXPECT_EQ(std::sscanf(tuple.c_str(), "%lf,%lf", &lon, &lat), 2) << tuple;
    out.emplace_back(lon, lat);
  }
  return out;
}

pugi::xml_document parse(const std::string& text) {
  pugi::xml_document doc;
  const pugi::xml_parse_result res = doc.load_string(text.c_str());
  EXPECT_TRUE(res) << res.description() << "\n" << text;
  return doc;
}

}  // namespace

TEST(RouteExport, GpxIsVersion11WithANamedRouteAndATimedTrack) {
  const RouteExport r = sample();
  const pugi::xml_document doc = parse(routeToGpx(r));
  const pugi::xml_node gpx = doc.child("gpx");
  ASSERT_TRUE(gpx);
  EXPECT_STREQ(gpx.attribute("version").value(), "1.1");
  EXPECT_STREQ(gpx.attribute("xmlns").value(), "http://www.topografix.com/GPX/1/1");
  EXPECT_STREQ(gpx.attribute("xsi:schemaLocation").value(),
               "http://www.topografix.com/GPX/1/1 http://www.topografix.com/GPX/1/1/gpx.xsd");
  EXPECT_FALSE(std::string(gpx.attribute("creator").value()).empty());
  EXPECT_EQ(std::string(gpx.child("metadata").child_value("name")), r.name);  // escaped and back

  const pugi::xml_node rte = gpx.child("rte");
  EXPECT_EQ(std::string(rte.child_value("name")), r.name);
  std::size_t i = 0;
  for (pugi::xml_node p : rte.children("rtept")) {
    ASSERT_LT(i, r.route.size());
    EXPECT_EQ(std::string(p.child_value("name")), r.route[i].name);
    EXPECT_NEAR(p.attribute("lat").as_double(), r.route[i].position.lat, kDeg / 100);
    EXPECT_NEAR(p.attribute("lon").as_double(), r.route[i].position.lon, kDeg / 100);
    const pugi::xml_node ext = p.child("extensions");
    EXPECT_DOUBLE_EQ(ext.child("usvplan:tolerance_m").text().as_double(), r.route[i].tolerance_m);
    EXPECT_DOUBLE_EQ(ext.child("usvplan:dwell_s").text().as_double(), r.route[i].dwell_s);
    EXPECT_NEAR(ext.child("opencpn:arrival_radius").text().as_double() * 1852.0, r.route[i].tolerance_m, 1e-3);
    // GPX 1.1's order: name before desc before extensions.
    EXPECT_STREQ(p.first_child().name(), "name");
    EXPECT_STREQ(p.last_child().name(), "extensions");
    ++i;
  }
  EXPECT_EQ(i, r.route.size());

  std::vector<std::string> times;
  std::vector<double> headings;
  for (pugi::xml_node p : gpx.child("trk").child("trkseg").children("trkpt")) {
    times.emplace_back(p.child_value("time"));
    headings.push_back(p.child("extensions").child("usvplan:heading_deg").text().as_double());
    EXPECT_NEAR(p.attribute("lat").as_double(), r.track[times.size() - 1].position.lat, kDeg / 100);
  }
  EXPECT_EQ(times, (std::vector<std::string>{"2024-06-01T08:00:00Z", "2024-06-01T08:00:00.100Z", "2024-06-01T08:00:01.500Z"}));
  EXPECT_EQ(headings, (std::vector<double>{90.0, 0.0, 180.0}));  // compass: east, north, south
}

TEST(RouteExport, GpxWritesTheAntimeridianAsMinus180) {
  RouteExport r = sample();
  r.route[0].position.lon = 180.0;
  r.route[1].position.lon = 179.99999999999;  // rounds to 180 at 9 decimals
  const pugi::xml_document doc = parse(routeToGpx(r));
  const pugi::xml_node first = doc.child("gpx").child("rte").child("rtept");
  EXPECT_STREQ(first.attribute("lon").value(), "-180.000000000");  // GPX's longitudeType is [-180, 180)
  EXPECT_STREQ(first.next_sibling("rtept").attribute("lon").value(), "-180.000000000");
}

TEST(RouteExport, GpxLeavesOutWhatIsEmpty) {
  RouteExport r = sample();
  r.track.clear();
  pugi::xml_document doc = parse(routeToGpx(r));
  EXPECT_TRUE(doc.child("gpx").child("rte"));
  EXPECT_FALSE(doc.child("gpx").child("trk"));
  r = sample();
  r.route.clear();
  doc = parse(routeToGpx(r));
  EXPECT_FALSE(doc.child("gpx").child("rte"));
  EXPECT_TRUE(doc.child("gpx").child("trk"));
}

TEST(RouteExport, KmlHasWaypointPlacemarksARouteLineAndATimedTrack) {
  const RouteExport r = sample();
  const pugi::xml_document doc = parse(routeToKml(r));
  const pugi::xml_node kml = doc.child("kml");
  EXPECT_STREQ(kml.attribute("xmlns").value(), "http://www.opengis.net/kml/2.2");
  EXPECT_STREQ(kml.attribute("xmlns:gx").value(), "http://www.google.com/kml/ext/2.2");
  const pugi::xml_node d = kml.child("Document");
  EXPECT_EQ(std::string(d.child_value("name")), r.name);
  std::map<std::string, pugi::xml_node> folders;
  for (pugi::xml_node f : d.children("Folder")) folders[f.child_value("name")] = f;
  ASSERT_EQ(folders.size(), 3u);

  std::size_t i = 0;
  for (pugi::xml_node pm : folders["Waypoints"].children("Placemark")) {
    ASSERT_LT(i, r.route.size());
    EXPECT_EQ(std::string(pm.child_value("name")), r.route[i].name);
    const auto p = lonLatPairs(pm.child("Point").child_value("coordinates"));
    ASSERT_EQ(p.size(), 1u);
    EXPECT_NEAR(p[0].first, r.route[i].position.lon, kDeg / 100);
    EXPECT_NEAR(p[0].second, r.route[i].position.lat, kDeg / 100);
    EXPECT_DOUBLE_EQ(pm.child("ExtendedData").find_child_by_attribute("Data", "name", "tolerance_m").child("value").text().as_double(),
                     r.route[i].tolerance_m);
    ++i;
  }
  EXPECT_EQ(i, r.route.size());

  const auto line = lonLatPairs(folders["Route"].child("Placemark").child("LineString").child_value("coordinates"));
  ASSERT_EQ(line.size(), r.route.size());
  for (std::size_t k = 0; k < line.size(); ++k) {
    EXPECT_NEAR(line[k].first, r.route[k].position.lon, kDeg / 100);
    EXPECT_NEAR(line[k].second, r.route[k].position.lat, kDeg / 100);
  }

  const pugi::xml_node track = folders["Track"].child("Placemark").child("gx:Track");
  std::vector<std::string> whens;
  for (pugi::xml_node w : track.children("when")) whens.emplace_back(w.text().get());
  ASSERT_EQ(whens.size(), r.track.size());
  EXPECT_EQ(whens.front(), "2024-06-01T08:00:00Z");
  std::size_t k = 0;
  for (pugi::xml_node c : track.children("gx:coord")) {
    double lon = 0, lat = 0, alt = 1;
    ASSERT_EQ(std::sscanf(c.text().get(), "%lf %lf %lf", &lon, &lat, &alt), 3);
    EXPECT_NEAR(lon, r.track[k].position.lon, kDeg / 100);
    EXPECT_NEAR(lat, r.track[k].position.lat, kDeg / 100);
    ++k;
  }
  EXPECT_EQ(k, r.track.size());
  EXPECT_EQ(std::distance(track.children("gx:angles").begin(), track.children("gx:angles").end()),
            static_cast<std::ptrdiff_t>(r.track.size()));
}

TEST(RouteExport, GeoJsonIsLonLatWithTheWaypointsAndTheTrackTimes) {
  const RouteExport r = sample();
  const json j = json::parse(routeToGeoJson(r));
  EXPECT_EQ(j["type"], "FeatureCollection");
  const json& f = j["features"];
  ASSERT_EQ(f.size(), 1 + r.route.size() + 1);
  EXPECT_EQ(f[0]["geometry"]["type"], "LineString");
  EXPECT_EQ(f[0]["properties"]["kind"], "route");
  for (std::size_t i = 0; i < r.route.size(); ++i) {
    const json& c = f[0]["geometry"]["coordinates"][i];
    EXPECT_NEAR(c[0].get<double>(), r.route[i].position.lon, 1e-12);  // RFC 7946: longitude first
    EXPECT_NEAR(c[1].get<double>(), r.route[i].position.lat, 1e-12);
    const json& w = f[1 + i];
    EXPECT_EQ(w["geometry"]["type"], "Point");
    EXPECT_EQ(w["properties"]["name"], r.route[i].name);
    EXPECT_EQ(w["properties"]["tolerance_m"].get<double>(), r.route[i].tolerance_m);
    EXPECT_EQ(w["properties"]["dwell_s"].get<double>(), r.route[i].dwell_s);
    EXPECT_EQ(w["geometry"]["coordinates"][0].get<double>(), r.route[i].position.lon);
  }
  const json& t = f.back();
  EXPECT_EQ(t["properties"]["kind"], "track");
  EXPECT_EQ(t["geometry"]["type"], "LineString");
  ASSERT_EQ(t["geometry"]["coordinates"].size(), r.track.size());
  ASSERT_EQ(t["properties"]["times"].size(), r.track.size());
  EXPECT_EQ(t["properties"]["times"][2], "2024-06-01T08:00:01.500Z");
  EXPECT_EQ(t["properties"]["heading_deg"][1].get<double>(), 0.0);
  EXPECT_EQ(t["properties"]["speed_mps"][1].get<double>(), 3.1);
}

TEST(RouteExport, QgcPlanItemsAreNavWaypointsWithTheToleranceAsAcceptanceRadius) {
  const RouteExport r = sample();
  const json j = json::parse(routeToQgcPlan(r));
  EXPECT_EQ(j["fileType"], "Plan");
  EXPECT_EQ(j["version"], 1);
  EXPECT_TRUE(j["groundStation"].is_string());
  EXPECT_TRUE(j["geoFence"].is_object());
  EXPECT_TRUE(j["rallyPoints"].is_object());
  const json& m = j["mission"];
  EXPECT_EQ(m["version"], 2);
  EXPECT_EQ(m["firmwareType"], 3);   // MAV_AUTOPILOT_ARDUPILOTMEGA
  EXPECT_EQ(m["vehicleType"], 11);   // MAV_TYPE_SURFACE_BOAT
  EXPECT_EQ(m["cruiseSpeed"].get<double>(), 3.5);
  EXPECT_EQ(m["plannedHomePosition"][0].get<double>(), r.route[0].position.lat);
  EXPECT_EQ(m["plannedHomePosition"][1].get<double>(), r.route[0].position.lon);
  const json& items = m["items"];
  ASSERT_EQ(items.size(), r.route.size());
  for (std::size_t i = 0; i < items.size(); ++i) {
    const json& it = items[i];
    EXPECT_EQ(it["type"], "SimpleItem");
    EXPECT_EQ(it["command"], 16);  // MAV_CMD_NAV_WAYPOINT
    EXPECT_EQ(it["frame"], 3);     // MAV_FRAME_GLOBAL_RELATIVE_ALT
    EXPECT_EQ(it["autoContinue"], true);
    EXPECT_EQ(it["doJumpId"], i + 1);
    const json& p = it["params"];
    ASSERT_EQ(p.size(), 7u);
    EXPECT_EQ(p[0].get<double>(), r.route[i].dwell_s);
    EXPECT_EQ(p[1].get<double>(), r.route[i].tolerance_m);
    EXPECT_TRUE(p[3].is_null());  // yaw: NaN, unchanged
    EXPECT_NEAR(p[4].get<double>(), r.route[i].position.lat, 1e-12);
    EXPECT_NEAR(p[5].get<double>(), r.route[i].position.lon, 1e-12);
    EXPECT_EQ(p[6].get<double>(), 0.0);
  }
}

TEST(RouteExport, MissionPlannerFileIsQgcWpl110WithTheHomeFirst) {
  const RouteExport r = sample();
  std::istringstream in(routeToMissionPlanner(r));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "QGC WPL 110");
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::istringstream c(line);
    for (std::string cell; std::getline(c, cell, '\t');) cells.push_back(cell);
    ASSERT_EQ(cells.size(), 12u) << line;
    rows.push_back(cells);
  }
  ASSERT_EQ(rows.size(), r.route.size() + 1);
  EXPECT_EQ(rows[0][0], "0");
  EXPECT_EQ(rows[0][1], "1");  // the home is the current item
  EXPECT_NEAR(std::stod(rows[0][8]), r.route[0].position.lat, kDeg / 100);
  for (std::size_t i = 0; i < r.route.size(); ++i) {
    const auto& row = rows[i + 1];
    EXPECT_EQ(std::stoul(row[0]), i + 1);
    EXPECT_EQ(row[2], "3");
    EXPECT_EQ(row[3], "16");
    EXPECT_EQ(std::stod(row[4]), r.route[i].dwell_s);
    EXPECT_EQ(std::stod(row[5]), r.route[i].tolerance_m);
    EXPECT_NEAR(std::stod(row[8]), r.route[i].position.lat, kDeg / 100);
    EXPECT_NEAR(std::stod(row[9]), r.route[i].position.lon, kDeg / 100);
    EXPECT_EQ(row[11], "1");
  }
}

TEST(RouteExport, WriteRouteChoosesByExtensionAndRefusesOthers) {
  const RouteExport r = sample();
  for (const char* name : {"r.gpx", "r.KML", "r.geojson", "r.plan", "r.waypoints"}) {
    const fs::path file = scratch() / name;
    writeRoute(file, r);
    EXPECT_GT(fs::file_size(file), 100u) << name;
  }
  EXPECT_EQ(cli_test::slurp(scratch() / "r.gpx"), routeToGpx(r));
  EXPECT_EQ(cli_test::slurp(scratch() / "r.KML"), routeToKml(r));
  try {
    writeRoute(scratch() / "r.txt", r);
    FAIL() << "a .txt route was written";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("r.txt"), std::string::npos) << what;
    EXPECT_NE(what.find(".gpx, .kml, .geojson, .plan, .waypoints"), std::string::npos) << what;
  }
  EXPECT_FALSE(fs::exists(scratch() / "r.txt"));
  EXPECT_THROW(writeRoute(scratch() / "no-such-dir" / "r.gpx", r), InputError);
}

TEST(RouteExport, BadPositionsAndAnEmptyRouteAreRefusedNamingTheItem) {
  RouteExport r = sample();
  r.route[1].position.lat = std::nan("");
  try {
    routeToGpx(r);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "route[1]");
  }
  r = sample();
  r.track[2].position.lon = 181;
  EXPECT_THROW(routeToKml(r), InputError);
  r = sample();
  r.route.clear();
  EXPECT_NO_THROW(routeToGeoJson(r));
  EXPECT_THROW(routeToQgcPlan(r), InputError);
  EXPECT_THROW(routeToMissionPlanner(r), InputError);
  try {
    writeRoute(scratch() / "empty.plan", r);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("empty.plan"), std::string::npos) << e.what();
  }
}

TEST(RouteExport, OneWaypointAndOneFixStayValid) {
  RouteExport r = sample();
  r.route.resize(1);
  r.track.resize(1);
  const json g = json::parse(routeToGeoJson(r));
  ASSERT_EQ(g["features"].size(), 2u);  // the waypoint and the fix, both Points
  EXPECT_EQ(g["features"][0]["geometry"]["type"], "Point");
  EXPECT_EQ(g["features"][1]["geometry"]["type"], "Point");
  const pugi::xml_document k = parse(routeToKml(r));
  EXPECT_FALSE(k.select_node("//LineString"));
  EXPECT_EQ(json::parse(routeToQgcPlan(r))["mission"]["items"].size(), 1u);
}

TEST(RouteExport, GpxRoundTripsThroughTheStationsReader) {
  const RouteExport r = sample();
  const fs::path file = scratch() / "round.gpx";
  writeRoute(file, r);
  const std::vector<NamedPosition> s = readGpxStations(file);
  ASSERT_EQ(s.size(), r.route.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_EQ(s[i].name, r.route[i].name);
    EXPECT_NEAR(s[i].position.lat, r.route[i].position.lat, kDeg / 100);
    EXPECT_NEAR(s[i].position.lon, r.route[i].position.lon, kDeg / 100);
  }
}

// ---- From plans and runs -------------------------------------------------------------------

TEST(RouteFromRun, APathBecomesStartNumberedVerticesAndTheGoal) {
  Scenario s;
  s.name = "geo";
  s.origin = GeoOrigin{55.2, 10.85};
  s.goal.tolerance = 12;
  s.vessel.speed = 4;
  const std::vector<Vec2> path{{-200, 0}, {-50, 40}, {60, 45}, {200, 50}};
  const RouteExport r = routeFromPath(s, path);
  ASSERT_EQ(r.route.size(), 4u);
  EXPECT_EQ(r.route[0].name, "start");
  EXPECT_EQ(r.route[1].name, "WP1");
  EXPECT_EQ(r.route[2].name, "WP2");
  EXPECT_EQ(r.route[3].name, "goal");
  EXPECT_EQ(r.route[1].tolerance_m, kRouteVertexTolerance);
  EXPECT_EQ(r.route[3].tolerance_m, 12.0);
  EXPECT_EQ(r.cruise_speed_mps, 4.0);
  const LocalProjection proj(*s.origin);
  for (std::size_t i = 0; i < path.size(); ++i) {
    const LatLon g = proj.toLatLon(path[i]);
    EXPECT_EQ(r.route[i].position.lat, g.lat);
    EXPECT_EQ(r.route[i].position.lon, g.lon);
  }
  EXPECT_TRUE(r.track.empty());
}

TEST(RouteFromRun, WithoutAnOriginThereAreNoDegrees) {
  Scenario s;
  s.file = "metres.yaml";
  try {
    routeFromPath(s, {{0, 0}, {10, 0}});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("origin"), std::string::npos) << e.what();
  }
  try {
    checkRouteExport("out.gpx", s);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "--export");
    EXPECT_NE(std::string(e.what()).find("origin: {lat, lon}"), std::string::npos) << e.what();
  }
  s.origin = GeoOrigin{55.2, 10.85};
  EXPECT_NO_THROW(checkRouteExport("out.gpx", s));
  EXPECT_THROW(checkRouteExport("out.gpz", s), InputError);
}

TEST(RouteFromRun, ATrackIsTimedFromTheStartAndHeadedFromTrueEast) {
  Scenario s;
  s.origin = GeoOrigin{60.0, 10.0};
  SimResult res;
  res.global_paths = {{{0, 0}, {5000, 0}}, {{100, 0}, {5000, 0}}};
  res.trajectory = {{0.0, 0, 0, 0.0, 3, 0}, {0.5, 5000, 0, 0.0, 3.2, 0}};
  const RouteExport r = routeFromSimulation(s, res, 1000.0);
  ASSERT_EQ(r.route.size(), 2u);  // the first plan
  EXPECT_EQ(r.route[0].name, "start");
  ASSERT_EQ(r.track.size(), 2u);
  EXPECT_EQ(r.track[0].utc_seconds, 1000.0);
  EXPECT_EQ(r.track[1].utc_seconds, 1000.5);
  EXPECT_EQ(r.track[1].speed_mps, 3.2);
  // On the origin's meridian the frame's x axis is true east; 5 km east of it, at 60°N, the
  // grid is turned by the convergence (about 0.0035 rad): a bow along +x is not quite east.
  EXPECT_NEAR(r.track[0].heading_rad_ccw_from_east, 0.0, 1e-12);
  const LocalProjection proj(*s.origin);
  EXPECT_NEAR(r.track[1].heading_rad_ccw_from_east, -proj.eastAngle({5000, 0}), 1e-12);
  EXPECT_GT(std::abs(r.track[1].heading_rad_ccw_from_east), 1e-3);
}

TEST(RouteFromRun, TrackStartTimeComesFromTheFlagThenTheScenarioThen1970) {
  Scenario s;
  std::string warning;
  EXPECT_EQ(trackStartTime("2024-06-01T08:00:00Z", s, &warning), 1717228800.0);
  EXPECT_TRUE(warning.empty());
  s.start_utc = 1717228860.0;
  EXPECT_EQ(trackStartTime("", s, &warning), 1717228860.0);
  EXPECT_TRUE(warning.empty());
  s.start_utc.reset();
  EXPECT_EQ(trackStartTime("", s, &warning), 0.0);
  EXPECT_NE(warning.find("1970-01-01T00:00:00Z"), std::string::npos);
  try {
    trackStartTime("yesterday", s, nullptr);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "--export-start");
  }
}

// ---- The CLI ---------------------------------------------------------------------------------

namespace {

fs::path geoScenario(bool with_origin) {
  const fs::path p = scratch() / (with_origin ? "geo.yaml" : "metres.yaml");
  std::ofstream(p) << "format: 1\nname: geo\n" << (with_origin ? "origin: {lat: 55.2, lon: 10.85}\n" : "")
                   << "bounds: [[-300, -300], [300, 300]]\nstart: {position: [-200, 0], heading: 0}\n"
                      "goal: {position: [200, 50], tolerance: 10}\nvessel: {speed: 10}\n"
                      "obstacles: {static: [{polygon: [[-40, -60], [40, -60], [40, 30], [-40, 30]]}]}\n";
  return p;
}

cli_test::CliRun cli(const std::string& args) { return cli_test::runCli(args, scratch()); }

}  // namespace

TEST(CliExport, PlanWritesTheFirstPlannersPathAsItsJsonGivesIt) {
  const fs::path scene = geoScenario(true);
  const cli_test::CliRun j = cli("plan " + cli_test::quoted(scene) + " --planner astar --json -");
  ASSERT_EQ(j.code, 0) << j.err;
  const json geo = json::parse(j.out)["path_geo"];
  ASSERT_GE(geo.size(), 3u);  // around the island

  const fs::path plan = scratch() / "route.plan", gpx = scratch() / "route.gpx";
  const cli_test::CliRun r = cli("plan " + cli_test::quoted(scene) + " --planner astar,rrt --export " + cli_test::quoted(plan));
  ASSERT_EQ(r.code, 0) << r.err;
  const json items = json::parse(cli_test::slurp(plan))["mission"]["items"];
  ASSERT_EQ(items.size(), geo.size());  // the first planner's path
  for (std::size_t i = 0; i < items.size(); ++i) {
    EXPECT_EQ(items[i]["command"], 16);
    EXPECT_EQ(items[i]["frame"], 3);
    EXPECT_NEAR(items[i]["params"][4].get<double>(), geo[i][0].get<double>(), kDeg);
    EXPECT_NEAR(items[i]["params"][5].get<double>(), geo[i][1].get<double>(), kDeg);
    EXPECT_EQ(items[i]["params"][1].get<double>(), i + 1 == items.size() ? 10.0 : kRouteVertexTolerance);
  }
  ASSERT_EQ(cli("plan " + cli_test::quoted(scene) + " --planner astar --export " + cli_test::quoted(gpx)).code, 0);
  const std::vector<NamedPosition> back = readGpxStations(gpx);
  ASSERT_EQ(back.size(), geo.size());
  EXPECT_EQ(back.front().name, "start");
  EXPECT_EQ(back[1].name, "WP1");
  EXPECT_EQ(back.back().name, "goal");
  for (std::size_t i = 0; i < back.size(); ++i) EXPECT_NEAR(back[i].position.lat, geo[i][0].get<double>(), kDeg);
}

TEST(CliExport, WithoutAnOriginOrWithAnUnknownExtensionItExitsTwoBeforePlanning) {
  const cli_test::CliRun metres = cli("plan " + cli_test::quoted(geoScenario(false)) + " --planner astar --export out.gpx");
  EXPECT_EQ(metres.code, 2);
  EXPECT_NE(metres.err.find("--export"), std::string::npos) << metres.err;
  EXPECT_NE(metres.err.find("origin"), std::string::npos) << metres.err;
  EXPECT_FALSE(fs::exists(scratch() / "out.gpx"));
  EXPECT_EQ(metres.out, "");  // refused before the summary, so before planning

  const cli_test::CliRun sim = cli("simulate " + cli_test::quoted(geoScenario(false)) + " --global astar --local none --export out.kml");
  EXPECT_EQ(sim.code, 2);
  EXPECT_NE(sim.err.find("origin"), std::string::npos) << sim.err;

  const cli_test::CliRun ext = cli("plan " + cli_test::quoted(geoScenario(true)) + " --planner astar --export out.shp");
  EXPECT_EQ(ext.code, 2);
  EXPECT_NE(ext.err.find(".gpx, .kml, .geojson, .plan, .waypoints"), std::string::npos) << ext.err;

  const cli_test::CliRun bad_time = cli("simulate " + cli_test::quoted(geoScenario(true)) +
                                        " --global astar --local none --export t.gpx --export-start noon");
  EXPECT_EQ(bad_time.code, 2);
  EXPECT_NE(bad_time.err.find("--export-start"), std::string::npos) << bad_time.err;
  EXPECT_NE(cli("simulate " + cli_test::quoted(geoScenario(true)) + " --export-start 2024-06-01").code, 0);
}

TEST(CliExport, SimulateWritesTheFirstPlanAndTheTimedTrack) {
  const fs::path scene = geoScenario(true), out = scratch() / "run.geojson";
  const cli_test::CliRun r = cli("simulate " + cli_test::quoted(scene) + " --global astar-time --local none --json - --export " +
                                 cli_test::quoted(out) + " --export-start 2024-06-01T08:00:00Z");
  ASSERT_EQ(r.code, 0) << r.err;
  const json run = json::parse(r.out);
  const json g = json::parse(cli_test::slurp(out));
  const json& features = g["features"];
  const json& route = features.front();
  const json& track = features.back();
  ASSERT_EQ(route["properties"]["kind"], "route");
  ASSERT_EQ(track["properties"]["kind"], "track");
  ASSERT_EQ(route["geometry"]["coordinates"].size(), run["global_path_geo"].size());
  const json& fixes = track["geometry"]["coordinates"];
  ASSERT_EQ(fixes.size(), run["trajectory_geo"].size());
  for (std::size_t i = 0; i < fixes.size(); i += 17) {
    EXPECT_NEAR(fixes[i][0].get<double>(), run["trajectory_geo"][i][1].get<double>(), kDeg);
    EXPECT_NEAR(fixes[i][1].get<double>(), run["trajectory_geo"][i][0].get<double>(), kDeg);
  }
  EXPECT_EQ(track["properties"]["times"][0], "2024-06-01T08:00:00Z");
  const double t1 = run["trajectory"][1][0].get<double>();
  EXPECT_EQ(track["properties"]["times"][1], formatUtcTime(1717228800.0 + t1));
  EXPECT_EQ(r.err.find("1970"), std::string::npos) << r.err;

  // No --export-start and no clock in the scenario: 1970, said on stderr.
  const fs::path gpx = scratch() / "run.gpx";
  const cli_test::CliRun e = cli("simulate " + cli_test::quoted(scene) + " --global astar-time --local none --export " + cli_test::quoted(gpx));
  ASSERT_EQ(e.code, 0) << e.err;
  EXPECT_NE(e.err.find("1970-01-01T00:00:00Z"), std::string::npos) << e.err;
  const pugi::xml_document doc = parse(cli_test::slurp(gpx));
  EXPECT_STREQ(doc.child("gpx").child("trk").child("trkseg").child("trkpt").child_value("time"), "1970-01-01T00:00:00Z");
}
