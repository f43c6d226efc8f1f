#pragma once
// Routes and tracks for the tools at sea (docs/routes.md): a plain data model in WGS84 degrees
// and one writer per format — GPX 1.1 (OpenCPN, chart plotters), KML 2.2 (Google Earth),
// GeoJSON (RFC 7946, GIS), a QGroundControl plan and Mission Planner's `QGC WPL 110` waypoint
// file (ArduPilot Rover boats). The XML is written with pugixml. Coordinates are printed with 9
// decimals (0.1 mm), JSON numbers in full, so a round trip stays well within 1e-6 degrees.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "usvplan/data/geo.hpp"

namespace usvplan {

/// A point to sail to.
struct RouteWaypoint {
  std::string name;
  LatLon position;         ///< degrees, WGS84
  double tolerance_m{10};  ///< acceptance radius: reached within this distance, m
  double dwell_s{0};       ///< time to hold there before going on, s
};

/// One sailed position.
struct TrackFix {
  UtcSeconds utc_seconds{0};           ///< seconds since 1970-01-01T00:00:00Z
  LatLon position;                     ///< degrees, WGS84
  double heading_rad_ccw_from_east{0}; ///< the bow's direction, rad, counter-clockwise from true east
  double speed_mps{0};                 ///< speed through the water (surge), m/s
};

struct RouteExport {
  std::string name;         ///< the route's and track's name (the scenario's)
  std::string description;  ///< one line: what made it
  std::vector<RouteWaypoint> route;
  std::vector<TrackFix> track;
  /// The vessel's still-water speed, m/s: the QGroundControl plan's cruise speed; 0 = unknown.
  double cruise_speed_mps{0};
};

enum class RouteFormat {
  Gpx,             ///< .gpx
  Kml,             ///< .kml
  GeoJson,         ///< .geojson
  QgcPlan,         ///< .plan
  MissionPlanner,  ///< .waypoints
};

/// The format a file name's extension names (case-insensitive), or nullopt.
std::optional<RouteFormat> routeFormatFor(const std::filesystem::path& file);
/// As routeFormatFor, but an unknown extension is an InputError naming `file` and the known
/// extensions.
RouteFormat routeFormatOf(const std::filesystem::path& file);
/// ".gpx, .kml, .geojson, .plan, .waypoints" (for messages and --help).
std::string routeExtensions();

// One function per format, to a string. Each throws InputError (key "route[i]" or
// "track[i]") for a non-finite or out-of-range position, and the two autopilot formats for an
// empty route (they carry no track).

/// GPX 1.1: <rte> of named <rtept> (OpenCPN's arrival radius in its extension), <trk> of
/// <trkpt> with <time>; tolerance, dwell, heading and speed in usvplan's extension namespace.
std::string routeToGpx(const RouteExport& r);
/// KML 2.2: folders Waypoints (a Placemark Point each), Route (a LineString) and Track (a
/// gx:Track with a <when> and a heading per fix).
std::string routeToKml(const RouteExport& r);
/// GeoJSON FeatureCollection: the route LineString, a Point per waypoint (name, tolerance_m,
/// dwell_s), the track LineString with its times, headings and speeds as properties.
std::string routeToGeoJson(const RouteExport& r);
/// QGroundControl plan (JSON, fileType "Plan", version 1): home at the first waypoint, one
/// MAV_CMD_NAV_WAYPOINT (16) SimpleItem per waypoint in MAV_FRAME_GLOBAL_RELATIVE_ALT (3) with
/// hold time = dwell and acceptance radius = tolerance; ArduPilot (3), surface boat (11).
std::string routeToQgcPlan(const RouteExport& r);
/// Mission Planner's waypoint file: "QGC WPL 110", row 0 the home (the first waypoint), then
/// one tab-separated MAV_CMD_NAV_WAYPOINT row per waypoint.
std::string routeToMissionPlanner(const RouteExport& r);

/// Writes `r` to `file` in the format its extension names. InputError (naming the file) for
/// an unknown extension, a route the format cannot carry, or a file that cannot be written.
void writeRoute(const std::filesystem::path& file, const RouteExport& r);

}  // namespace usvplan
