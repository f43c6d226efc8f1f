#pragma once
// Coastlines (land polygons) from ESRI Shapefiles (shapelib) and GeoJSON (RFC 7946) → islands
// in the scenario frame: clipped to the bounds, simplified (Douglas–Peucker) and with holes
// dropped. See docs/real-data.md.
//
// Rings: Polygon and MultiPolygon (GeoJSON), polygon shapes (Shapefile) give land with their
// first / clockwise rings as outlines and the others as holes; closed LineStrings and arcs are
// taken as land outlines too (Natural Earth style coastlines); an open line cannot tell land
// from sea and is refused. Coordinates are longitude/latitude (projected through the
// scenario's origin) or, when asked, already scenario metres.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "usvplan/env/obstacles.hpp"
#include "usvplan/io/geo.hpp"

namespace usvplan {

enum class CoordinateUnits {
  /// GeoJSON: degrees (RFC 7946). Shapefile: the .prj decides (a geographic CRS: degrees; a
  /// projected one is refused); without a .prj, degrees when every coordinate fits
  /// [-180, 360] x [-90, 90] (with a note), else refused.
  Auto,
  Degrees,  ///< longitude/latitude, WGS84
  Metres,   ///< already the scenario frame (x east, y north, m)
};

struct CoastlineOptions {
  /// Douglas–Peucker tolerance (m). Negative = automatic: 0.1% of the bounds' diagonal. 0 = off.
  double tolerance{-1};
  /// When the file is a folder of shapefiles (OGR's convention), the one to read: "GSHHS_c_L1".
  std::string layer;
  CoordinateUnits units{CoordinateUnits::Auto};
};

struct Coastline {
  std::vector<Polygon> land;       ///< counter-clockwise simple polygons inside the bounds
  std::vector<std::string> notes;  ///< one line each: what was read, clipped, simplified, dropped
};

/// Reads `file` (.shp, .geojson or .json; or a folder with options.layer). `projection` is
/// required for coordinates in degrees. Bad input is refused with InputError naming the file
/// and the feature (`features[3]`, `record 12 part 0`).
Coastline readCoastline(const std::filesystem::path& file, const Bounds& bounds,
                        const std::optional<LocalProjection>& projection, const CoastlineOptions& options = {});

}  // namespace usvplan
