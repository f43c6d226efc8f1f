#pragma once
// Stations from a GPX file (GPX 1.0 or 1.1, read with pugixml): the route points of the first
// <rte>, or, when the file has no route, its <wpt> waypoints — in file order, names kept
// (docs/routes.md, "Stations in"). Positions stay in WGS84 degrees; the caller projects them
// about the scenario's origin.
#include <filesystem>
#include <string>
#include <vector>

#include "usvplan/data/geo.hpp"

namespace usvplan {

struct NamedPosition {
  std::string name;  ///< the point's <name>, trimmed; "WP<n>" (n from 1, in file order) when it has none
  LatLon position;   ///< degrees, WGS84
};

/// Throws InputError(file, key, message) — key such as "rte[0].rtept[2].lat" — for a file that
/// cannot be read, is not well-formed XML (the line is given), has no <gpx> root, holds no
/// station, or has a latitude/longitude that is missing, not a number, not finite, or outside
/// [-90, 90] / [-180, 180].
std::vector<NamedPosition> readGpxStations(const std::filesystem::path& file);

}  // namespace usvplan
