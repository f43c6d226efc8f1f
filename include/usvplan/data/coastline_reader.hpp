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

/// GSHHG (the Global Self-consistent, Hierarchical, High-resolution Geography database) at one
/// of its five resolutions, read through GMT: `coastlines: [{gshhg: full, levels: [1, 2]}]`.
struct GshhgRequest {
  std::string name{"full"};  ///< full, high, intermediate, low or crude
  char letter{'f'};          ///< GMT's -D letter of `name`: f, h, i, l or c
  /// Levels 1..max_level are read: 1 land only (lakes are solid land: the default), 2 with
  /// lakes kept as water, 3 with islands in the lakes, 4 with ponds on those islands.
  int max_level{1};
};

/// The request for a resolution name (full, high, intermediate, low, crude), or nullopt.
std::optional<GshhgRequest> gshhgRequest(const std::string& resolution, int max_level);

/// The land of GSHHG inside the bounds, by GMT's `coast` module over the bounds' longitude/
/// latitude window, joined into polygons by level (shore_rings.hpp), then clipped, projected and
/// simplified as readCoastline does for a file (options.tolerance; layer and units do not
/// apply). Lakes (max_level >= 2) stay water: land around one is cut into strips across it. A
/// build without GMT, or a resolution whose package is not installed, is refused with
/// InputError naming the package.
Coastline readGshhgCoastline(const GshhgRequest& request, const Bounds& bounds, const LocalProjection& projection,
                             const CoastlineOptions& options = {});

/// "GMT 6.4.0" when this build reads GSHHG; empty when built without GMT (libgmt-dev).
std::string gshhgSupport();

/// "GDAL 3.6.2" (the GDAL release in use) when this build reads S-57 charts; empty when it was
/// built without GDAL (cmake -DUSVPLAN_WITH_GDAL=OFF, or AUTO without libgdal-dev).
std::string s57Support();

/// Why a build without GDAL refuses an S-57 chart (the InputError's problem text).
std::string s57NeedsGdalMessage();

}  // namespace usvplan
