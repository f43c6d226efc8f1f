#pragma once
// Coastlines (land polygons) from ESRI Shapefiles (shapelib), GeoJSON (RFC 7946) and, in a
// build with GDAL (USVPLAN_WITH_GDAL), S-57 electronic navigational charts (layer LNDARE) →
// islands in the scenario frame: clipped to the bounds, simplified (Douglas–Peucker) and with
// holes dropped. See docs/real-data.md.
//
// Rings: Polygon and MultiPolygon (GeoJSON), polygon shapes (Shapefile) give land with their
// first / clockwise rings as outlines and the others as holes; closed LineStrings and arcs are
// taken as land outlines too (Natural Earth style coastlines); an open line cannot tell land
// from sea and is refused. S-57: the Polygon and MultiPolygon features of the layer are land
// (exterior rings as outlines, holes dropped); its points and lines are skipped with a note.
// Coordinates are longitude/latitude (projected through the scenario's origin) or, when asked,
// already scenario metres.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "usvplan/env/obstacles.hpp"
#include "usvplan/data/geo.hpp"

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
  /// For an S-57 chart, the object class (OGR layer) to read; empty means "LNDARE".
  std::string layer;
  CoordinateUnits units{CoordinateUnits::Auto};
};

struct Coastline {
  std::vector<Polygon> land;       ///< counter-clockwise simple polygons inside the bounds
  std::vector<std::string> notes;  ///< one line each: what was read, clipped, simplified, dropped
};

/// Reads `file` (.shp, .geojson or .json; or a folder with options.layer; or an S-57 cell,
/// .000, in a build with GDAL). `projection` is required for coordinates in degrees. Bad input
/// is refused with InputError naming the file and the feature (`features[3]`,
/// `record 12 part 0`, `LNDARE feature 7`).
Coastline readCoastline(const std::filesystem::path& file, const Bounds& bounds,
                        const std::optional<LocalProjection>& projection, const CoastlineOptions& options = {});

/// "GDAL 3.6.2" (the GDAL release in use) when this build reads S-57 charts; empty when it was
/// built without GDAL (cmake -DUSVPLAN_WITH_GDAL=OFF, or AUTO without libgdal-dev).
std::string s57Support();

/// Why a build without GDAL refuses an S-57 chart (the InputError's problem text).
std::string s57NeedsGdalMessage();

}  // namespace usvplan
