#pragma once
// Private to src/data: what the coastline readers share. Each format's reader fills a Reading
// with land outlines in the file's coordinates (longitude/latitude or scenario metres);
// readCoastline (coastline_reader.cpp) then clips, projects and simplifies them the same way
// for every format. The S-57 reader (ogr_coastline.cpp, built with GDAL only) uses this too.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "usvplan/core/error.hpp"
#include "usvplan/core/vec2.hpp"
#include "usvplan/data/coastline_reader.hpp"

namespace usvplan::coastline_detail {

using Ring = std::vector<Vec2>;  // not closed

/// A land outline as read, in the file's coordinates; `where` names it in messages.
struct SourcePolygon {
  Ring outer;
  std::size_t holes{0};  ///< holes the file gave with it, dropped (the land around them is solid)
  std::string where;
  /// GSHHG's nesting level: 1 land, 2 a lake in it, 3 an island in the lake, 4 a pond on that
  /// island. Odd levels are land, even levels water taken out of the land around them
  /// (landWithLakes, after the common clip, projection and simplification). Files give level 1.
  int level{1};
};

/// A longitude/latitude box (degrees).
struct GeoBox {
  double lo_lon{0}, lo_lat{0}, hi_lon{0}, hi_lat{0};
};

/// The Debian package that holds GSHHG at resolution `letter` (f, h, i, l, c).
std::string gshhgPackage(char letter);

struct Reading {
  std::string file;  // as given, for messages
  std::vector<SourcePolygon> polygons;
  std::vector<std::string> notes;
  CoordinateUnits units{CoordinateUnits::Auto};
  /// What the file covers, when it says so (an S-57 cell's M_COVR, else its land's extent).
  /// With it, a file whose land all misses the bounds is refused when its coverage misses them
  /// too (wrong file or wrong origin), and noted as open water when it does not.
  std::optional<GeoBox> coverage;
  [[noreturn]] void fail(const std::string& where, const std::string& what) const { throw InputError(file, where, what); }
};

double signedArea(const Ring& r);

/// Drops the closing point and repeated consecutive points; refuses fewer than 3 distinct
/// points or non-finite coordinates.
Ring cleanRing(const Reading& rd, const std::string& where, std::vector<Vec2> pts);

/// Reads the GSHHG shorelines of `window` through GMT (gshhg_coastline.cpp; only in a build
/// with GMT, USVPLAN_HAVE_GMT) into `rd` as rings by level, in longitude/latitude.
void readGshhg(Reading& rd, const GshhgRequest& request, const GeoBox& window);

/// "GMT 6.4.0"; only in a build with GMT.
std::string gshhgVersion();

/// Reads the polygons of `layer` (empty: LNDARE) of an S-57 cell with GDAL/OGR into `rd`
/// (longitude/latitude). Only in a build with GDAL (USVPLAN_HAVE_GDAL).
void readS57(Reading& rd, const std::filesystem::path& file, const std::string& layer);

/// True when GDAL's S57 driver recognises `file` (a base cell under another name). Always
/// false without GDAL.
bool isS57(const std::filesystem::path& file);

}  // namespace usvplan::coastline_detail
