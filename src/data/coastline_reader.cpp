#include "usvplan/data/coastline_reader.hpp"

#include <shapefil.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/box.hpp>
#include <boost/geometry/geometries/multi_polygon.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "coastline_internal.hpp"
#include "usvplan/data/shore_rings.hpp"
#include "usvplan/core/error.hpp"

namespace usvplan {

namespace coastline_detail {

double signedArea(const Ring& r) {
  double a = 0.0;
  for (std::size_t i = 0, j = r.size() - 1; i < r.size(); j = i++) a += r[j].cross(r[i]);
  return 0.5 * a;
}

Ring cleanRing(const Reading& rd, const std::string& where, std::vector<Vec2> pts) {
  for (const Vec2& p : pts)
    if (!p.finite()) rd.fail(where, "has a coordinate that is not a finite number");
  Ring r;
  for (const Vec2& p : pts)
    if (r.empty() || !(p == r.back())) r.push_back(p);
  while (r.size() > 1 && r.front() == r.back()) r.pop_back();
  if (r.size() < 3)
    rd.fail(where, fmt::format("ring has {} distinct point{}: a polygon needs at least 3", r.size(),
                               r.size() == 1 ? "" : "s"));
  return r;
}

#ifndef USVPLAN_HAVE_GDAL
// A build without GDAL: S-57 cells are refused (ogr_coastline.cpp has the real ones).
void readS57(Reading& rd, const std::filesystem::path&, const std::string&) { rd.fail("", s57NeedsGdalMessage()); }
bool isS57(const std::filesystem::path&) { return false; }
#endif

}  // namespace coastline_detail

#ifndef USVPLAN_HAVE_GDAL
std::string s57Support() { return {}; }
#endif

#ifndef USVPLAN_HAVE_GMT
// A build without GMT: GSHHG is refused (gshhg_coastline.cpp has the real one).
namespace coastline_detail {
void readGshhg(Reading& rd, const GshhgRequest&, const GeoBox&) {
  rd.fail("gshhg", "GSHHG coastlines need a build with GMT (cmake -DUSVPLAN_WITH_GMT=ON; Debian package libgmt-dev)");
}
std::string gshhgVersion() { return {}; }
}  // namespace coastline_detail
std::string gshhgSupport() { return {}; }
#endif

namespace coastline_detail {
std::string gshhgPackage(char letter) {
  switch (letter) {
    case 'f': return "gmt-gshhg-full";
    case 'h': return "gmt-gshhg-high";
    default: return "gmt-gshhg-low";  // intermediate, low and crude
  }
}
}  // namespace coastline_detail

std::string s57NeedsGdalMessage() {
  return "S-57 charts need a build with GDAL (cmake -DUSVPLAN_WITH_GDAL=ON; Debian package libgdal-dev)";
}

namespace {

namespace bg = boost::geometry;
using BPoint = bg::model::d2::point_xy<double>;
using BPoly = bg::model::polygon<BPoint>;  // clockwise, closed
using BMulti = bg::model::multi_polygon<BPoly>;
using BBox = bg::model::box<BPoint>;
using namespace coastline_detail;

// ---------------------------------------------------------------------------------------------
// Shapefiles

std::string readText(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void readShapefile(Reading& rd, const std::filesystem::path& shp) {
  SHPHandle h = SHPOpen(shp.string().c_str(), "rb");
  if (h == nullptr) rd.fail("", "cannot open as a Shapefile (it needs its .shx beside it)");
  struct Closer {
    SHPHandle h;
    ~Closer() { SHPClose(h); }
  } closer{h};
  int count = 0, type = 0;
  double lo[4] = {}, hi[4] = {};
  SHPGetInfo(h, &count, &type, lo, hi);
  const bool polygons = type == SHPT_POLYGON || type == SHPT_POLYGONZ || type == SHPT_POLYGONM;
  const bool arcs = type == SHPT_ARC || type == SHPT_ARCZ || type == SHPT_ARCM;
  if (!polygons && !arcs)
    rd.fail("", fmt::format("holds {} shapes: a coastline needs polygons or closed lines", SHPTypeName(type)));

  if (rd.units == CoordinateUnits::Auto) {
    std::filesystem::path prj = shp;
    prj.replace_extension(".prj");
    if (std::filesystem::exists(prj)) {
      const std::string wkt = readText(prj);
      if (wkt.find("PROJCS") != std::string::npos || wkt.find("PROJCRS") != std::string::npos)
        rd.fail("", fmt::format("{} names a projected CRS: reproject the file to WGS84 longitude/latitude, or give "
                                "units: metres if its coordinates are already the scenario's metres",
                                prj.filename().string()));
      if (wkt.find("GEOGCS") == std::string::npos && wkt.find("GEOGCRS") == std::string::npos)
        rd.fail("", fmt::format("{} names no CRS that usvplan knows (expected GEOGCS)", prj.filename().string()));
      rd.units = CoordinateUnits::Degrees;
    } else {
      if (lo[0] < -180.0 || hi[0] > 360.0 || lo[1] < -90.0 || hi[1] > 90.0)
        rd.fail("", "has no .prj and its coordinates are not degrees: give units: metres or degrees");
      rd.units = CoordinateUnits::Degrees;
      rd.notes.push_back(fmt::format("coastline {}: no .prj; coordinates fit longitude/latitude, read as degrees", rd.file));
    }
  }

  for (int i = 0; i < count; ++i) {
    SHPObject* o = SHPReadObject(h, i);
    if (o == nullptr) rd.fail(fmt::format("record {}", i), "cannot be read (file truncated?)");
    struct Destroyer {
      SHPObject* o;
      ~Destroyer() { SHPDestroyObject(o); }
    } destroyer{o};
    if (o->nSHPType == SHPT_NULL || o->nVertices == 0) continue;
    bool record_has_outer = false;
    for (int part = 0; part < std::max(o->nParts, 1); ++part) {
      const int first = o->nParts > 0 ? o->panPartStart[part] : 0;
      const int last = part + 1 < o->nParts ? o->panPartStart[part + 1] : o->nVertices;
      const std::string where = fmt::format("record {} part {}", i, part);
      std::vector<Vec2> pts;
      for (int k = first; k < last; ++k) pts.push_back({o->padfX[k], o->padfY[k]});
      if (arcs && (pts.empty() || !(pts.front() == pts.back())))
        rd.fail(where, "is an open line: a coastline line must be closed to tell land from sea");
      Ring ring = cleanRing(rd, where, std::move(pts));
      // Shapefile polygons: outer rings clockwise, holes counter-clockwise after their outer ring.
      const bool hole = polygons && signedArea(ring) > 0.0 && record_has_outer;
      if (hole) {
        ++rd.polygons.back().holes;
        continue;
      }
      rd.polygons.push_back({std::move(ring), 0, where});
      record_has_outer = true;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// GeoJSON

using nlohmann::json;

Ring jsonRing(const Reading& rd, const std::string& where, const json& coords) {
  if (!coords.is_array()) rd.fail(where, "expected an array of positions");
  std::vector<Vec2> pts;
  for (std::size_t k = 0; k < coords.size(); ++k) {
    const json& p = coords[k];
    if (!p.is_array() || p.size() < 2 || !p[0].is_number() || !p[1].is_number())
      rd.fail(fmt::format("{}[{}]", where, k), "expected a position [x, y]");
    pts.push_back({p[0].get<double>(), p[1].get<double>()});
  }
  return cleanRing(rd, where, std::move(pts));
}

void jsonGeometry(Reading& rd, const std::string& where, const json& g) {
  if (g.is_null()) return;  // a feature without geometry
  if (!g.is_object() || !g.contains("type") || !g["type"].is_string()) rd.fail(where, "expected a geometry object");
  const std::string type = g["type"].get<std::string>();
  if (type == "GeometryCollection") {
    if (!g.contains("geometries") || !g["geometries"].is_array()) rd.fail(where, "expected geometries: [...]");
    for (std::size_t i = 0; i < g["geometries"].size(); ++i)
      jsonGeometry(rd, fmt::format("{}.geometries[{}]", where, i), g["geometries"][i]);
    return;
  }
  if (!g.contains("coordinates") || !g["coordinates"].is_array()) rd.fail(where, "expected coordinates: [...]");
  const json& c = g["coordinates"];
  const std::string at = where + ".coordinates";
  auto polygon = [&](const json& rings, const std::string& w) {
    if (!rings.is_array() || rings.empty()) rd.fail(w, "a Polygon needs at least one ring");
    SourcePolygon sp{jsonRing(rd, w + "[0]", rings[0]), rings.size() - 1, where};
    rd.polygons.push_back(std::move(sp));
  };
  auto line = [&](const json& pts, const std::string& w) {
    if (!pts.is_array() || pts.size() < 2) rd.fail(w, "a LineString needs at least two positions");
    if (pts.front() != pts.back())
      rd.fail(w, "LineString is not closed (first position != last): cannot tell land from sea");
    rd.polygons.push_back({jsonRing(rd, w, pts), 0, where});
  };
  if (type == "Polygon") {
    polygon(c, at);
  } else if (type == "MultiPolygon") {
    for (std::size_t i = 0; i < c.size(); ++i) polygon(c[i], fmt::format("{}[{}]", at, i));
  } else if (type == "LineString") {
    line(c, at);
  } else if (type == "MultiLineString") {
    for (std::size_t i = 0; i < c.size(); ++i) line(c[i], fmt::format("{}[{}]", at, i));
  } else if (type == "Point" || type == "MultiPoint") {
    rd.notes.push_back(fmt::format("coastline {}: {} is a {}, not land: skipped", rd.file, where, type));
  } else {
    rd.fail(where, fmt::format("unknown geometry type '{}'", type));
  }
}

void readGeoJson(Reading& rd, const std::filesystem::path& path) {
  constexpr std::uintmax_t kMaxBytes = 512u * 1024u * 1024u;
  if (std::filesystem::file_size(path) > kMaxBytes) rd.fail("", "is larger than 512 MB: cut it down first");
  std::ifstream in(path, std::ios::binary);
  json doc;
  try {
    doc = json::parse(in);
  } catch (const json::exception& e) {  // parse_error, and out_of_range for a number like 59e905
    rd.fail("", fmt::format("is not valid JSON: {}", e.what()));
  }
  if (!doc.is_object() || !doc.contains("type") || !doc["type"].is_string())
    rd.fail("", "is not GeoJSON (no \"type\" member at the top)");
  if (rd.units == CoordinateUnits::Auto) rd.units = CoordinateUnits::Degrees;  // RFC 7946: WGS84 lon/lat
  const std::string type = doc["type"].get<std::string>();
  auto feature = [&](const json& f, const std::string& where) {
    // Not f.value("type", ""): it throws json's type_error when "type" is there but not a string.
    if (!f.is_object() || !f.contains("type") || f["type"] != "Feature") rd.fail(where, "expected a Feature");
    if (!f.contains("geometry")) rd.fail(where, "Feature has no geometry member");
    jsonGeometry(rd, where + ".geometry", f["geometry"]);
  };
  if (type == "FeatureCollection") {
    if (!doc.contains("features") || !doc["features"].is_array()) rd.fail("", "expected features: [...]");
    for (std::size_t i = 0; i < doc["features"].size(); ++i) feature(doc["features"][i], fmt::format("features[{}]", i));
  } else if (type == "Feature") {
    feature(doc, "feature");
  } else {
    jsonGeometry(rd, "geometry", doc);
  }
}

// ---------------------------------------------------------------------------------------------
// Geometry: clip, project, simplify

BPoly toBoost(const Ring& r) {
  BPoly p;
  for (const Vec2& v : r) p.outer().push_back(BPoint(v.x, v.y));
  p.outer().push_back(BPoint(r.front().x, r.front().y));
  bg::correct(p);  // orientation and closure as Boost expects
  return p;
}

Ring fromBoost(const BPoly& p) {
  Ring r;
  for (const BPoint& q : p.outer()) r.push_back({q.x(), q.y()});
  if (r.size() > 1 && r.front() == r.back()) r.pop_back();
  if (signedArea(r) < 0.0) std::reverse(r.begin(), r.end());  // counter-clockwise
  return r;
}

/// Sutherland–Hodgman against an axis-aligned box, in plain doubles: exact for the part of
/// the ring inside the box (the box is convex).
Ring clipToBox(Ring cur, Vec2 lo, Vec2 hi) {
  for (int side = 0; side < 4 && !cur.empty(); ++side) {
    const bool along_x = side < 2;
    const double edge = side == 0 ? lo.x : side == 1 ? hi.x : side == 2 ? lo.y : hi.y;
    auto inside = [&](Vec2 p) {
      const double c = along_x ? p.x : p.y;
      return side % 2 == 0 ? c >= edge : c <= edge;
    };
    Ring next;
    for (std::size_t i = 0; i < cur.size(); ++i) {
      const Vec2 a = cur[i], b = cur[(i + 1) % cur.size()];
      const bool ia = inside(a), ib = inside(b);
      if (ia) next.push_back(a);
      if (ia != ib) {  // a and b on either side: no division by zero
        const double t = along_x ? (edge - a.x) / (b.x - a.x) : (edge - a.y) / (b.y - a.y);
        next.push_back(along_x ? Vec2{edge, a.y + t * (b.y - a.y)} : Vec2{a.x + t * (b.x - a.x), edge});
      }
    }
    cur = std::move(next);
  }
  return cur;
}

BMulti clip(const Reading& rd, const std::string& where, const BPoly& poly, const BBox& box) {
  // Boost's intersection rescales both inputs to integers over their joint extent: a vertex
  // 1e16 m out (found by fuzz_shapefile) left it metres of resolution, and clipped land came
  // out beyond the bounds. Cut the ring to a margin around the box first, in doubles; the
  // part inside the box is unchanged.
  const Vec2 lo{box.min_corner().x(), box.min_corner().y()}, hi{box.max_corner().x(), box.max_corner().y()};
  const double margin = std::max(hi.x - lo.x, hi.y - lo.y);
  Ring ring;
  for (const BPoint& q : poly.outer()) ring.push_back({q.x(), q.y()});
  if (ring.size() > 1 && ring.front() == ring.back()) ring.pop_back();
  ring = clipToBox(std::move(ring), lo - Vec2{margin, margin}, hi + Vec2{margin, margin});
  BMulti out;
  if (ring.size() < 3) return out;
  try {
    bg::intersection(toBoost(ring), box, out);
  } catch (const bg::exception& e) {
    rd.fail(where, fmt::format("cannot be clipped to the bounds ({}): is its ring self-intersecting?", e.what()));
  }
  // Boost is not robust on a sliver: two edges 1e-11 m apart (found by fuzz_shapefile) came out
  // as a spike to the margin box, 8 km beyond the bounds. Only a polygon with a vertex outside
  // the box is cut again, exactly (Sutherland-Hodgman); any other is left as Boost made it.
  BMulti inside;
  for (BPoly& piece : out) {
    const bool beyond = std::any_of(piece.outer().begin(), piece.outer().end(), [&](const BPoint& q) {
      return q.x() < lo.x || q.x() > hi.x || q.y() < lo.y || q.y() > hi.y;
    });
    if (!beyond) {
      inside.push_back(std::move(piece));
      continue;
    }
    Ring r;
    for (const BPoint& q : piece.outer()) r.push_back({q.x(), q.y()});
    if (r.size() > 1 && r.front() == r.back()) r.pop_back();
    r = clipToBox(std::move(r), lo, hi);
    if (r.size() >= 3) inside.push_back(toBoost(r));
  }
  return inside;
}

/// Inserts points so that no edge is longer than `step` (in the ring's own units): an edge
/// straight in degrees is a curve in metres.
Ring densify(const Ring& r, double step) {
  Ring out;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const Vec2 a = r[i], b = r[(i + 1) % r.size()];
    out.push_back(a);
    // At most kMaxDensify points per edge: a clipped ring is inside the window, so a longer
    // edge only comes from a degenerate input (found by fuzz_shapefile: an edge asking for
    // ~1e12 points hung the reader).
    constexpr double kMaxDensify = 10000;
    const double want = std::ceil(distance(a, b) / step);
    const int n = std::isfinite(want) ? static_cast<int>(std::min(want, kMaxDensify)) : 1;
    for (int k = 1; k < n; ++k) out.push_back(a + (b - a) * (static_cast<double>(k) / n));
  }
  return out;
}

/// Douglas–Peucker, halving the tolerance until the result is a valid polygon.
BPoly simplified(const BPoly& p, double tolerance) {
  for (double tol = tolerance; tol > 0.0 && tol >= tolerance / 16.0; tol /= 2.0) {
    BPoly s;
    bg::simplify(p, s, tol);
    if (s.outer().size() >= 4 && bg::is_valid(s) && std::abs(bg::area(s)) > 0.0) return s;
  }
  return p;
}


/// The bounds' image in longitude/latitude, a window around it and the step that densifies a
/// ring before projection.
struct GeoWindow {
  BBox window;
  GeoBox bounds;  // the bounds' image in longitude/latitude
  double step{0};
};

GeoWindow geoWindowOf(const Bounds& bounds, const LocalProjection& projection) {
  double lo_lon = std::numeric_limits<double>::infinity(), hi_lon = -lo_lon, lo_lat = lo_lon, hi_lat = -lo_lon;
  const double lon0 = projection.origin().lon;
  for (int i = 0; i <= 32; ++i) {
    const double s = i / 32.0;
    for (Vec2 p : {Vec2{bounds.min.x + s * bounds.width(), bounds.min.y}, Vec2{bounds.min.x + s * bounds.width(), bounds.max.y},
                   Vec2{bounds.min.x, bounds.min.y + s * bounds.height()}, Vec2{bounds.max.x, bounds.min.y + s * bounds.height()}}) {
      const LatLon g = projection.toLatLon(p);
      const double lon = lon0 + std::remainder(g.lon - lon0, 360.0);
      lo_lon = std::min(lo_lon, lon), hi_lon = std::max(hi_lon, lon);
      lo_lat = std::min(lo_lat, g.lat), hi_lat = std::max(hi_lat, g.lat);
    }
  }
  GeoWindow w;
  w.bounds = {lo_lon, lo_lat, hi_lon, hi_lat};
  const double pad_lon = 0.1 * (hi_lon - lo_lon) + 0.01, pad_lat = 0.1 * (hi_lat - lo_lat) + 0.01;
  w.window = BBox(BPoint(lo_lon - pad_lon, std::max(-90.0, lo_lat - pad_lat)),
                  BPoint(hi_lon + pad_lon, std::min(90.0, hi_lat + pad_lat)));
  w.step = std::min(hi_lon - lo_lon, hi_lat - lo_lat) / 200.0;
  return w;
}

/// What every format shares once read: the cut to the bounds (in degrees first, through the
/// window), the projection, Douglas–Peucker, and for GSHHG the lakes taken out of their land.
Coastline finishCoastline(Reading& rd, const Bounds& bounds, const std::optional<LocalProjection>& projection,
                          const CoastlineOptions& options) {
  const bool degrees = rd.units == CoordinateUnits::Degrees;
  if (degrees && !projection) rd.fail("", "is in longitude/latitude: the scenario needs origin: {lat, lon} to place it");
  const double diagonal = std::hypot(bounds.width(), bounds.height());
  const double tolerance = options.tolerance < 0.0 ? 1e-3 * diagonal : options.tolerance;

  // In degrees, a first cut to a longitude/latitude window around the bounds keeps far-away
  // land (a continent) out of the projection; the exact cut happens in metres.
  GeoWindow gw;
  if (degrees) gw = geoWindowOf(bounds, *projection);
  const BBox& geo_window = gw.window;
  const GeoBox& bounds_geo = gw.bounds;
  const double geo_step = gw.step;
  const BBox box(BPoint(bounds.min.x, bounds.min.y), BPoint(bounds.max.x, bounds.max.y));

  Coastline out;
  std::size_t kept_sources = 0, holes = 0, tiny = 0, before = 0, after = 0;
  std::vector<std::vector<Ring>> by_level{{}};  // in metres; files give level 1 only
  for (const SourcePolygon& sp : rd.polygons) {
    std::vector<Ring> pieces;  // in metres, before the exact clip
    if (degrees) {
      for (const Vec2& v : sp.outer)
        if (std::abs(v.y) > 90.0) rd.fail(sp.where, fmt::format("latitude {} is outside [-90, 90]", v.y));
      // Shift by whole turns so that the polygon meets the window (0...360 data, antimeridian).
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (const Vec2& v : sp.outer) lo = std::min(lo, v.x), hi = std::max(hi, v.x);
      for (double shift : {0.0, -360.0, 360.0}) {
        if (hi + shift < geo_window.min_corner().x() || lo + shift > geo_window.max_corner().x()) continue;
        Ring shifted = sp.outer;
        for (Vec2& v : shifted) v.x += shift;
        for (const BPoly& piece : clip(rd, sp.where, toBoost(shifted), geo_window)) {
          const Ring r = densify(fromBoost(piece), geo_step);
          if (r.size() < 3) continue;
          std::vector<LatLon> g;
          g.reserve(r.size());
          for (const Vec2& v : r) g.push_back({v.y, v.x});
          pieces.push_back(projection->toLocal(g));
        }
      }
    } else {
      pieces.push_back(sp.outer);
    }
    bool kept = false;
    for (const Ring& piece : pieces) {
      for (const BPoly& inside : clip(rd, sp.where, toBoost(piece), box)) {
        before += inside.outer().size() - 1;
        const BPoly s = tolerance > 0.0 ? simplified(inside, tolerance) : inside;
        const double area = std::abs(bg::area(s));
        if (area <= std::max(tolerance * tolerance, 1e-9 * diagonal * diagonal)) {
          ++tiny;
          continue;
        }
        Ring r = fromBoost(s);
        if (r.size() < 3) continue;
        after += r.size();
        const auto level = static_cast<std::size_t>(std::clamp(sp.level, 1, 4));
        if (by_level.size() < level) by_level.resize(level);
        by_level[level - 1].push_back(std::move(r));
        kept = true;
      }
    }
    if (kept) {
      ++kept_sources;
      holes += sp.holes;
    }
  }
  std::size_t lakes_kept = 0;
  if (by_level.size() == 1) {
    out.land = std::move(by_level[0]);
  } else {
    // GSHHG's lakes: water taken out of the land around them, then strips (shore_rings.hpp).
    LandPieces pieces = landWithLakes(by_level);
    out.land = std::move(pieces.polygons);
    lakes_kept = pieces.lakes_kept;
    after = 0;
    for (const Ring& r : out.land) after += r.size();
  }
  if (out.land.empty() && degrees && rd.coverage) {
    // Nothing reached the bounds: tell open water from the wrong file (or the wrong origin).
    const GeoBox& c = *rd.coverage;
    bool meets = false;
    for (double shift : {0.0, -360.0, 360.0})
      meets |= c.hi_lon + shift >= bounds_geo.lo_lon && c.lo_lon + shift <= bounds_geo.hi_lon &&
               c.hi_lat >= bounds_geo.lo_lat && c.lo_lat <= bounds_geo.hi_lat;
    if (!meets)
      rd.fail("", fmt::format("covers longitude {:.4f} to {:.4f}, latitude {:.4f} to {:.4f}, which misses the bounds "
                              "(longitude {:.4f} to {:.4f}, latitude {:.4f} to {:.4f}): no polygon reaches them. "
                              "Another chart, or is origin right?",
                              c.lo_lon, c.hi_lon, c.lo_lat, c.hi_lat, bounds_geo.lo_lon, bounds_geo.hi_lon,
                              bounds_geo.lo_lat, bounds_geo.hi_lat));
    rd.notes.push_back(fmt::format("coastline {}: no land inside the bounds: the file covers them with open water", rd.file));
  }
  out.notes = std::move(rd.notes);
  out.notes.push_back(fmt::format("coastline {}: {} of {} land outlines reach the bounds: {} polygon{} inside, {} → {} "
                                  "vertices (Douglas–Peucker {:.3g} m)",
                                  rd.file, kept_sources, rd.polygons.size(), out.land.size(),
                                  out.land.size() == 1 ? "" : "s", before, after, tolerance));
  if (lakes_kept > 0)
    out.notes.push_back(fmt::format("coastline {}: {} lake{} inside land kept as water: the land around {} cut into "
                                    "strips across {}",
                                    rd.file, lakes_kept, lakes_kept == 1 ? "" : "s", lakes_kept == 1 ? "it is" : "them",
                                    lakes_kept == 1 ? "it" : "each"));
  if (holes > 0)
    out.notes.push_back(fmt::format("coastline {}: {} hole{} (lakes) dropped: the land around them counts as solid",
                                    rd.file, holes, holes == 1 ? "" : "s"));
  if (tiny > 0)
    out.notes.push_back(fmt::format("coastline {}: {} piece{} smaller than the tolerance squared dropped", rd.file, tiny,
                                    tiny == 1 ? "" : "s"));
  return out;
}

}  // namespace

Coastline readCoastline(const std::filesystem::path& file_in, const Bounds& bounds,
                        const std::optional<LocalProjection>& projection, const CoastlineOptions& options) {
  Reading rd;
  rd.file = file_in.string();
  rd.units = options.units;
  std::filesystem::path file = file_in;
  const bool folder = std::filesystem::is_directory(file);
  if (folder) {
    if (options.layer.empty()) rd.fail("", "is a folder: name the shapefile in it with layer: NAME");
    file = file / (options.layer + ".shp");
    rd.file = file.string();
    if (!std::filesystem::exists(file)) rd.fail("layer", fmt::format("no shapefile '{}' in the folder", options.layer));
  }
  if (!std::filesystem::exists(file)) rd.fail("", "file not found");
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  const bool shp = ext == ".shp", geojson = ext == ".geojson" || ext == ".json";
  // S-57: a base cell (.000), or any other name GDAL's S57 driver recognises. An update cell
  // (.001, .002, ...) alone has no geometry to speak of: GDAL applies it when reading the base.
  const bool numbered = ext.size() == 4 && std::all_of(ext.begin() + 1, ext.end(), [](unsigned char c) { return std::isdigit(c); });
  const bool s57 = ext == ".000" || (!shp && !geojson && !folder && isS57(file));
  if (s57 && numbered && ext != ".000")
    rd.fail("", fmt::format("is an S-57 update cell ({}): give the base cell (.000); the updates beside it are applied "
                            "when it is read",
                            ext));
  if (!options.layer.empty() && !folder && !s57) rd.fail("layer", "applies to a folder of shapefiles or an S-57 chart only");
  if (shp) readShapefile(rd, file);
  else if (geojson) readGeoJson(rd, file);
  else if (s57) readS57(rd, file, options.layer);
  else rd.fail("", fmt::format("unknown coastline format '{}' (expected .shp, .geojson, .json or an S-57 chart .000)", ext));
  return finishCoastline(rd, bounds, projection, options);
}

std::optional<GshhgRequest> gshhgRequest(const std::string& resolution, int max_level) {
  static constexpr std::pair<const char*, char> kResolutions[] = {
      {"full", 'f'}, {"high", 'h'}, {"intermediate", 'i'}, {"low", 'l'}, {"crude", 'c'}};
  for (const auto& [name, letter] : kResolutions)
    if (resolution == name) return GshhgRequest{name, letter, max_level};
  return std::nullopt;
}

Coastline readGshhgCoastline(const GshhgRequest& request, const Bounds& bounds, const LocalProjection& projection,
                             const CoastlineOptions& options) {
  Reading rd;
  rd.file = fmt::format("GSHHG {}", request.name);
  rd.units = CoordinateUnits::Degrees;
  if (request.max_level < 1 || request.max_level > 4)
    rd.fail("levels", fmt::format("GSHHG has levels 1 to 4, not {}", request.max_level));
  // GMT's window is a little wider than the pipeline's: rings closed along its edge are cut
  // away again by the exact clip, so no land edge lies on the clip's own edge.
  const GeoWindow gw = geoWindowOf(bounds, projection);
  const double pad = 0.01;
  const GeoBox window{gw.window.min_corner().x() - pad, std::max(-90.0, gw.window.min_corner().y() - pad),
                      gw.window.max_corner().x() + pad, std::min(90.0, gw.window.max_corner().y() + pad)};
  readGshhg(rd, request, window);
  return finishCoastline(rd, bounds, projection, options);
}

}  // namespace usvplan
