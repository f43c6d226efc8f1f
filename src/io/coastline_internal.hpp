#pragma once
// Private to src/io: what the coastline readers share. Each format's reader fills a Reading
// with land outlines in the file's coordinates (longitude/latitude or scenario metres);
// readCoastline (coastline_reader.cpp) then clips, projects and simplifies them the same way
// for every format.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "usvplan/core/error.hpp"
#include "usvplan/core/vec2.hpp"
#include "usvplan/io/coastline_reader.hpp"

namespace usvplan::coastline_detail {

using Ring = std::vector<Vec2>;  // not closed

/// A land outline as read, in the file's coordinates; `where` names it in messages.
struct SourcePolygon {
  Ring outer;
  std::size_t holes{0};
  std::string where;
};

struct Reading {
  std::string file;  // as given, for messages
  std::vector<SourcePolygon> polygons;
  std::vector<std::string> notes;
  CoordinateUnits units{CoordinateUnits::Auto};
  [[noreturn]] void fail(const std::string& where, const std::string& what) const { throw InputError(file, where, what); }
};

double signedArea(const Ring& r);

/// Drops the closing point and repeated consecutive points; refuses fewer than 3 distinct
/// points or non-finite coordinates.
Ring cleanRing(const Reading& rd, const std::string& where, std::vector<Vec2> pts);

}  // namespace usvplan::coastline_detail
