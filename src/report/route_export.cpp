#include "usvplan/report/route_export.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <pugixml.hpp>
#include <sstream>
#include <utility>

#include "usvplan/core/error.hpp"

namespace usvplan {
namespace {

using nlohmann::json;

constexpr double kPi = 3.14159265358979323846;
constexpr double kMetresPerNauticalMile = 1852.0;
// Our extension elements (GPX <extensions>): a URN, since no schema is published for them.
constexpr const char* kUsvplanNamespace = "urn:usvplan:route:1";

/// 9 decimals: 0.1 mm of latitude, far inside the 1e-6 degrees a round trip must keep.
std::string degrees(double v) { return fmt::format("{:.9f}", v); }
/// GPX's longitudeType is [-180, 180): 180 (which the projection can give, and rounding can
/// reach) is written as -180, the same meridian.
std::string gpxLongitude(double lon) {
  const std::string text = degrees(lon);
  return text == "180.000000000" ? "-180.000000000" : text;
}
/// The shortest text that reads back as the same double.
std::string number(double v) { return fmt::format("{}", v); }

/// The bow's direction as mariners give it: degrees clockwise from true north, in [0, 360).
double compassDegrees(double rad_ccw_from_east) {
  double d = std::fmod(90.0 - rad_ccw_from_east * 180.0 / kPi, 360.0);
  if (d < 0) d += 360.0;
  return d >= 360.0 ? 0.0 : d;
}

/// XML 1.0 cannot carry most control characters, even escaped: they become '?'.
std::string xmlText(const std::string& s) {
  std::string out = s;
  for (char& c : out) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 && c != '\t' && c != '\n' && c != '\r') c = '?';
  }
  return out;
}

void checkPosition(const LatLon& g, const std::string& key) {
  if (!std::isfinite(g.lat) || !std::isfinite(g.lon))
    throw InputError("", key, "latitude/longitude is not a finite number");
  if (g.lat < -90.0 || g.lat > 90.0) throw InputError("", key, fmt::format("latitude {} is outside [-90, 90]", g.lat));
  if (g.lon < -180.0 || g.lon > 180.0)
    throw InputError("", key, fmt::format("longitude {} is outside [-180, 180]", g.lon));
}

void check(const RouteExport& r) {
  for (std::size_t i = 0; i < r.route.size(); ++i) {
    const RouteWaypoint& w = r.route[i];
    const std::string key = fmt::format("route[{}]", i);
    checkPosition(w.position, key);
    if (!(std::isfinite(w.tolerance_m) && w.tolerance_m >= 0.0))
      throw InputError("", key + ".tolerance_m", "must be a finite number >= 0");
    if (!(std::isfinite(w.dwell_s) && w.dwell_s >= 0.0))
      throw InputError("", key + ".dwell_s", "must be a finite number >= 0");
  }
  for (std::size_t i = 0; i < r.track.size(); ++i) {
    const TrackFix& f = r.track[i];
    const std::string key = fmt::format("track[{}]", i);
    checkPosition(f.position, key);
    if (!std::isfinite(f.utc_seconds) || !std::isfinite(f.heading_rad_ccw_from_east) || !std::isfinite(f.speed_mps))
      throw InputError("", key, "time, heading and speed must be finite numbers");
  }
  if (!std::isfinite(r.cruise_speed_mps) || r.cruise_speed_mps < 0.0)
    throw InputError("", "cruise_speed_mps", "must be a finite number >= 0");
}

void needRoute(const RouteExport& r, const char* format) {
  if (r.route.empty())
    throw InputError("", "route", fmt::format("{} carries waypoints only, and there are none (no feasible plan?)", format));
}

pugi::xml_node textChild(pugi::xml_node parent, const char* name, const std::string& text) {
  pugi::xml_node n = parent.append_child(name);
  n.text().set(xmlText(text).c_str());
  return n;
}

std::string toText(const pugi::xml_document& doc) {
  std::ostringstream out;
  doc.save(out, "  ", pugi::format_default, pugi::encoding_utf8);
  return out.str();
}

pugi::xml_document xmlDocument() {
  pugi::xml_document doc;
  pugi::xml_node decl = doc.append_child(pugi::node_declaration);
  decl.append_attribute("version") = "1.0";
  decl.append_attribute("encoding") = "UTF-8";
  return doc;
}

std::string waypointNote(const RouteWaypoint& w) {
  return fmt::format("tolerance {} m, dwell {} s", number(w.tolerance_m), number(w.dwell_s));
}

}  // namespace

std::optional<RouteFormat> routeFormatFor(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".gpx") return RouteFormat::Gpx;
  if (ext == ".kml") return RouteFormat::Kml;
  if (ext == ".geojson") return RouteFormat::GeoJson;
  if (ext == ".plan") return RouteFormat::QgcPlan;
  if (ext == ".waypoints") return RouteFormat::MissionPlanner;
  return std::nullopt;
}

std::string routeExtensions() { return ".gpx, .kml, .geojson, .plan, .waypoints"; }

RouteFormat routeFormatOf(const std::filesystem::path& file) {
  if (const auto f = routeFormatFor(file)) return *f;
  const std::string ext = file.extension().string();
  throw InputError(file.string(), "",
                   fmt::format("{}: not a route format usvplan writes; the extension must be one of {}",
                               ext.empty() ? std::string("no extension") : "'" + ext + "'", routeExtensions()));
}

namespace {

/// The route's name and description as a GPX element's <name> and <desc>, each when given.
void gpxNameAndDesc(pugi::xml_node element, const RouteExport& r) {
  if (!r.name.empty()) textChild(element, "name", r.name);
  if (!r.description.empty()) textChild(element, "desc", r.description);
}

/// The document's root element `name` with its attributes (version, namespaces), in order.
pugi::xml_node rootElement(pugi::xml_document& doc, const char* name,
                           std::initializer_list<std::pair<const char*, const char*>> attributes) {
  pugi::xml_node root = doc.append_child(name);
  for (const auto& [key, value] : attributes) root.append_attribute(key) = value;
  return root;
}

/// A KML <Folder> named `folder` holding one <Placemark> named `name` in style `style_url`; the
/// placemark, for its geometry.
pugi::xml_node kmlFolderPlacemark(pugi::xml_node document, const char* folder, const std::string& name,
                                  const char* style_url) {
  pugi::xml_node f = document.append_child("Folder");
  textChild(f, "name", folder);
  pugi::xml_node pm = f.append_child("Placemark");
  textChild(pm, "name", name);
  textChild(pm, "styleUrl", style_url);
  return pm;
}

}  // namespace

std::string routeToGpx(const RouteExport& r) {
  check(r);
  pugi::xml_document doc = xmlDocument();
  pugi::xml_node gpx = rootElement(
      doc, "gpx",
      {{"version", "1.1"},
       {"creator", "usvplan"},
       {"xmlns", "http://www.topografix.com/GPX/1/1"},
       {"xmlns:xsi", "http://www.w3.org/2001/XMLSchema-instance"},
       {"xsi:schemaLocation", "http://www.topografix.com/GPX/1/1 http://www.topografix.com/GPX/1/1/gpx.xsd"},
       {"xmlns:opencpn", "http://www.opencpn.org"},  // OpenCPN reads its extensions by this exact prefix
       {"xmlns:usvplan", kUsvplanNamespace}});

  pugi::xml_node meta = gpx.append_child("metadata");
  gpxNameAndDesc(meta, r);

  // GPX 1.1 fixes the order of a point's children: ele, time, ..., name, cmt, desc, ..., extensions.
  if (!r.route.empty()) {
    pugi::xml_node rte = gpx.append_child("rte");
    gpxNameAndDesc(rte, r);
    for (const RouteWaypoint& w : r.route) {
      pugi::xml_node p = rte.append_child("rtept");
      p.append_attribute("lat") = degrees(w.position.lat).c_str();
      p.append_attribute("lon") = gpxLongitude(w.position.lon).c_str();
      textChild(p, "name", w.name);
      textChild(p, "desc", waypointNote(w));
      pugi::xml_node ext = p.append_child("extensions");
      textChild(ext, "opencpn:arrival_radius", fmt::format("{:.6f}", w.tolerance_m / kMetresPerNauticalMile));  // NM
      textChild(ext, "usvplan:tolerance_m", number(w.tolerance_m));
      textChild(ext, "usvplan:dwell_s", number(w.dwell_s));
    }
  }
  if (!r.track.empty()) {
    pugi::xml_node trk = gpx.append_child("trk");
    gpxNameAndDesc(trk, r);
    pugi::xml_node seg = trk.append_child("trkseg");
    for (const TrackFix& f : r.track) {
      pugi::xml_node p = seg.append_child("trkpt");
      p.append_attribute("lat") = degrees(f.position.lat).c_str();
      p.append_attribute("lon") = gpxLongitude(f.position.lon).c_str();
      textChild(p, "time", formatUtcTime(f.utc_seconds));
      pugi::xml_node ext = p.append_child("extensions");
      textChild(ext, "usvplan:heading_deg", fmt::format("{:.3f}", compassDegrees(f.heading_rad_ccw_from_east)));
      textChild(ext, "usvplan:speed_mps", fmt::format("{:.3f}", f.speed_mps));
    }
  }
  return toText(doc);
}

std::string routeToKml(const RouteExport& r) {
  check(r);
  pugi::xml_document doc = xmlDocument();
  pugi::xml_node kml =
      rootElement(doc, "kml", {{"xmlns", "http://www.opengis.net/kml/2.2"}, {"xmlns:gx", "http://www.google.com/kml/ext/2.2"}});
  pugi::xml_node d = kml.append_child("Document");
  textChild(d, "name", r.name);
  if (!r.description.empty()) textChild(d, "description", r.description);
  // KML colours are aabbggrr: the route red, the track blue.
  for (const auto& [id, colour] : {std::pair{"route", "ff0000ff"}, std::pair{"track", "ffff0000"}}) {
    pugi::xml_node style = d.append_child("Style");
    style.append_attribute("id") = id;
    pugi::xml_node line = style.append_child("LineStyle");
    textChild(line, "color", colour);
    textChild(line, "width", "2");
  }

  if (!r.route.empty()) {
    pugi::xml_node folder = d.append_child("Folder");
    textChild(folder, "name", "Waypoints");
    for (const RouteWaypoint& w : r.route) {
      pugi::xml_node pm = folder.append_child("Placemark");
      textChild(pm, "name", w.name);
      textChild(pm, "description", waypointNote(w));
      pugi::xml_node data = pm.append_child("ExtendedData");
      for (const auto& [key, value] : {std::pair{"tolerance_m", w.tolerance_m}, std::pair{"dwell_s", w.dwell_s}}) {
        pugi::xml_node item = data.append_child("Data");
        item.append_attribute("name") = key;
        textChild(item, "value", number(value));
      }
      textChild(pm.append_child("Point"), "coordinates",
                fmt::format("{},{},0", degrees(w.position.lon), degrees(w.position.lat)));
    }
    // A LineString needs two positions; a one-point route is its Placemark alone.
    if (r.route.size() >= 2) {
      pugi::xml_node line = kmlFolderPlacemark(d, "Route", r.name, "#route").append_child("LineString");
      textChild(line, "tessellate", "1");
      std::string coords;
      for (const RouteWaypoint& w : r.route)
        coords += fmt::format("{}{},{},0", coords.empty() ? "" : " ", degrees(w.position.lon), degrees(w.position.lat));
      textChild(line, "coordinates", coords);
    }
  }
  if (!r.track.empty()) {
    // gx:Track: all <when>s, then all <gx:coord>s, then all <gx:angles>s (KML's schema order).
    pugi::xml_node track = kmlFolderPlacemark(d, "Track", r.name, "#track").append_child("gx:Track");
    for (const TrackFix& f : r.track) textChild(track, "when", formatUtcTime(f.utc_seconds));
    for (const TrackFix& f : r.track)
      textChild(track, "gx:coord", fmt::format("{} {} 0", degrees(f.position.lon), degrees(f.position.lat)));
    for (const TrackFix& f : r.track)
      textChild(track, "gx:angles", fmt::format("{:.3f} 0 0", compassDegrees(f.heading_rad_ccw_from_east)));
  }
  return toText(doc);
}

std::string routeToGeoJson(const RouteExport& r) {
  check(r);
  const auto position = [](const LatLon& g) { return json::array({g.lon, g.lat}); };  // RFC 7946: lon, lat
  json features = json::array();
  if (r.route.size() >= 2) {
    json coords = json::array();
    for (const RouteWaypoint& w : r.route) coords.push_back(position(w.position));
    features.push_back({{"type", "Feature"},
                        {"geometry", {{"type", "LineString"}, {"coordinates", std::move(coords)}}},
                        {"properties", {{"kind", "route"}, {"name", r.name}}}});
  }
  for (std::size_t i = 0; i < r.route.size(); ++i) {
    const RouteWaypoint& w = r.route[i];
    features.push_back({{"type", "Feature"},
                        {"geometry", {{"type", "Point"}, {"coordinates", position(w.position)}}},
                        {"properties",
                         {{"kind", "waypoint"},
                          {"name", w.name},
                          {"index", i},
                          {"tolerance_m", w.tolerance_m},
                          {"dwell_s", w.dwell_s}}}});
  }
  if (!r.track.empty()) {
    json coords = json::array(), times = json::array(), headings = json::array(), speeds = json::array();
    for (const TrackFix& f : r.track) {
      coords.push_back(position(f.position));
      times.push_back(formatUtcTime(f.utc_seconds));
      headings.push_back(compassDegrees(f.heading_rad_ccw_from_east));
      speeds.push_back(f.speed_mps);
    }
    // A one-fix track is a Point: a LineString needs two positions.
    json geometry = r.track.size() >= 2 ? json{{"type", "LineString"}, {"coordinates", std::move(coords)}}
                                        : json{{"type", "Point"}, {"coordinates", coords.front()}};
    features.push_back({{"type", "Feature"},
                        {"geometry", std::move(geometry)},
                        {"properties",
                         {{"kind", "track"},
                          {"name", r.name},
                          {"times", std::move(times)},
                          {"heading_deg", std::move(headings)},
                          {"speed_mps", std::move(speeds)}}}});
  }
  json out = {{"type", "FeatureCollection"}, {"name", r.name}, {"features", std::move(features)}};
  if (!r.description.empty()) out["description"] = r.description;
  return out.dump(1) + "\n";
}

std::string routeToQgcPlan(const RouteExport& r) {
  check(r);
  needRoute(r, "a QGroundControl plan");
  constexpr int kNavWaypoint = 16;          // MAV_CMD_NAV_WAYPOINT
  constexpr int kGlobalRelativeAlt = 3;     // MAV_FRAME_GLOBAL_RELATIVE_ALT
  constexpr int kArduPilot = 3;             // MAV_AUTOPILOT_ARDUPILOTMEGA
  constexpr int kSurfaceBoat = 11;          // MAV_TYPE_SURFACE_BOAT
  json items = json::array();
  for (std::size_t i = 0; i < r.route.size(); ++i) {
    const RouteWaypoint& w = r.route[i];
    items.push_back({{"type", "SimpleItem"},
                     {"command", kNavWaypoint},
                     {"frame", kGlobalRelativeAlt},
                     // hold s, acceptance radius m, pass radius (0: through), yaw (NaN = unchanged:
                     // JSON null, as QGC writes it), latitude, longitude, altitude
                     {"params", json::array({w.dwell_s, w.tolerance_m, 0, nullptr, w.position.lat, w.position.lon, 0})},
                     {"autoContinue", true},
                     {"doJumpId", i + 1},
                     {"Altitude", 0},
                     {"AltitudeMode", 1},
                     {"AMSLAltAboveTerrain", nullptr}});
  }
  const RouteWaypoint& home = r.route.front();
  const double speed = r.cruise_speed_mps > 0.0 ? r.cruise_speed_mps : 2.0;  // QGC wants one; 2 m/s ~ 4 kn
  json plan = {{"fileType", "Plan"},
               {"version", 1},
               {"groundStation", "usvplan"},
               {"mission",
                {{"version", 2},
                 {"firmwareType", kArduPilot},
                 {"vehicleType", kSurfaceBoat},
                 {"cruiseSpeed", speed},
                 {"hoverSpeed", speed},
                 {"globalPlanAltitudeMode", 1},
                 {"plannedHomePosition", json::array({home.position.lat, home.position.lon, 0})},
                 {"items", std::move(items)}}},
               {"geoFence", {{"circles", json::array()}, {"polygons", json::array()}, {"version", 2}}},
               {"rallyPoints", {{"points", json::array()}, {"version", 2}}}};
  return plan.dump(4) + "\n";
}

std::string routeToMissionPlanner(const RouteExport& r) {
  check(r);
  needRoute(r, "a Mission Planner waypoint file");
  // INDEX CURRENT FRAME COMMAND P1 P2 P3 P4 LAT LON ALT AUTOCONTINUE, tab-separated. Row 0 is
  // the home (frame 0, MAV_FRAME_GLOBAL); the waypoints are MAV_CMD_NAV_WAYPOINT (16) in
  // MAV_FRAME_GLOBAL_RELATIVE_ALT (3) with hold = dwell and acceptance radius = tolerance.
  std::string out = "QGC WPL 110\n";
  const RouteWaypoint& home = r.route.front();
  out += fmt::format("0\t1\t0\t16\t0\t0\t0\t0\t{}\t{}\t0\t1\n", degrees(home.position.lat), degrees(home.position.lon));
  for (std::size_t i = 0; i < r.route.size(); ++i) {
    const RouteWaypoint& w = r.route[i];
    out += fmt::format("{}\t0\t3\t16\t{}\t{}\t0\t0\t{}\t{}\t0\t1\n", i + 1, number(w.dwell_s), number(w.tolerance_m),
                       degrees(w.position.lat), degrees(w.position.lon));
  }
  return out;
}

void writeRoute(const std::filesystem::path& file, const RouteExport& r) {
  const RouteFormat format = routeFormatOf(file);
  std::string text;
  try {
    switch (format) {
      case RouteFormat::Gpx: text = routeToGpx(r); break;
      case RouteFormat::Kml: text = routeToKml(r); break;
      case RouteFormat::GeoJson: text = routeToGeoJson(r); break;
      case RouteFormat::QgcPlan: text = routeToQgcPlan(r); break;
      case RouteFormat::MissionPlanner: text = routeToMissionPlanner(r); break;
    }
  } catch (const InputError& e) {
    throw InputError(file.string(), e.key(), e.problem());
  }
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError(file.string(), "", "cannot open for writing");
  out << text;
  out.close();
  if (!out) throw InputError(file.string(), "", "error while writing");
}

}  // namespace usvplan
