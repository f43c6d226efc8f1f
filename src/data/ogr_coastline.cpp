// S-57 electronic navigational charts (IHO S-57 ENC cells, .000) through GDAL/OGR's S57 driver:
// the land areas of a cell (object class LNDARE, or the layer named in the scenario) become
// coastline outlines in longitude/latitude; coastline_reader.cpp clips, projects and
// simplifies them like any other format. Compiled only in a build with GDAL
// (USVPLAN_WITH_GDAL, CMakeLists.txt); without it coastline_reader.cpp refuses S-57 cells.
#include <cpl_error.h>
#include <gdal.h>
#include <ogr_api.h>

#include <algorithm>
#include <cctype>
#include <mutex>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "coastline_internal.hpp"

namespace usvplan {

std::string s57Support() { return std::string("GDAL ") + GDALVersionInfo("RELEASE_NAME"); }

namespace coastline_detail {
namespace {

void registerDrivers() {
  static std::once_flag once;
  std::call_once(once, [] { GDALAllRegister(); });
}

/// GDAL's messages while it reads one file: collected for our notes and errors instead of
/// being printed to stderr by GDAL's default handler.
struct GdalMessages {
  std::string failure;                // the last CE_Failure (or worse)
  std::vector<std::string> warnings;  // every CE_Warning, in order
};

std::string oneLine(const char* msg) {
  std::string s = msg == nullptr ? "" : msg;
  std::replace(s.begin(), s.end(), '\n', ' ');
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

void CPL_STDCALL collectMessage(CPLErr level, CPLErrorNum, const char* msg) {
  auto* m = static_cast<GdalMessages*>(CPLGetErrorHandlerUserData());
  if (m == nullptr) return;
  if (level == CE_Warning) m->warnings.push_back(oneLine(msg));
  else if (level == CE_Failure || level == CE_Fatal) m->failure = oneLine(msg);
  // CE_Debug (CPL_DEBUG=ON) and CE_None: dropped.
}

/// While alive, GDAL's errors and warnings on this thread go to `messages` (GDAL keeps its
/// handler stack per thread, so concurrent loads do not see each other's messages).
class QuietGdal {
 public:
  QuietGdal() {
    CPLPushErrorHandlerEx(&collectMessage, &messages);
    CPLErrorReset();
  }
  ~QuietGdal() { CPLPopErrorHandler(); }
  QuietGdal(const QuietGdal&) = delete;
  QuietGdal& operator=(const QuietGdal&) = delete;
  GdalMessages messages;
};

struct DatasetCloser {
  GDALDatasetH ds;
  ~DatasetCloser() { GDALClose(ds); }
};

struct FeatureCloser {
  OGRFeatureH f;
  ~FeatureCloser() { OGR_F_Destroy(f); }
};

const char* const kS57Only[] = {"S57", nullptr};

std::vector<Vec2> ringPoints(OGRGeometryH ring) {
  const int n = OGR_G_GetPointCount(ring);
  std::vector<Vec2> pts;
  pts.reserve(static_cast<std::size_t>(std::max(n, 0)));
  for (int i = 0; i < n; ++i) pts.push_back({OGR_G_GetX(ring, i), OGR_G_GetY(ring, i)});
  return pts;
}

bool inside(const Ring& r, Vec2 p) {  // even-odd rule
  bool in = false;
  for (std::size_t i = 0, j = r.size() - 1; i < r.size(); j = i++)
    if ((r[i].y > p.y) != (r[j].y > p.y) && p.x < r[j].x + (p.y - r[j].y) * (r[i].x - r[j].x) / (r[i].y - r[j].y))
      in = !in;
  return in;
}

/// One polygon: ring 0 is the outline. GDAL's S57 driver builds an area feature's edges into
/// a single polygon whose largest ring is the exterior and every other ring an interior one,
/// even a ring that lies outside it (an area feature with two separate outer boundaries). So an
/// interior ring counts as a hole only when it lies inside the outline (most of its vertices);
/// otherwise it is land of its own. Returns how many rings were taken as separate outlines.
std::size_t addPolygon(Reading& rd, const std::string& where, OGRGeometryH poly) {
  const int n = OGR_G_GetGeometryCount(poly);
  if (n <= 0) return 0;
  SourcePolygon outline{cleanRing(rd, where + " ring 0", ringPoints(OGR_G_GetGeometryRef(poly, 0))), 0, where};
  std::vector<SourcePolygon> separate;
  for (int i = 1; i < n; ++i) {
    const std::string at = fmt::format("{} ring {}", where, i);
    Ring ring = cleanRing(rd, at, ringPoints(OGR_G_GetGeometryRef(poly, i)));
    const auto in = std::count_if(ring.begin(), ring.end(), [&](Vec2 v) { return inside(outline.outer, v); });
    if (2 * static_cast<std::size_t>(in) >= ring.size()) ++outline.holes;
    else separate.push_back({std::move(ring), 0, at});
  }
  rd.polygons.push_back(std::move(outline));
  for (SourcePolygon& s : separate) rd.polygons.push_back(std::move(s));
  return separate.size();
}

/// The cell's coverage: the M_COVR features with CATCOV = 1 ("coverage available"), else the
/// extent of the land layer.
std::optional<GeoBox> coverage(GDALDatasetH ds, OGRLayerH land) {
  std::optional<GeoBox> box;
  auto grow = [&](const OGREnvelope& e) {
    if (!box) box = GeoBox{e.MinX, e.MinY, e.MaxX, e.MaxY};
    else *box = {std::min(box->lo_lon, e.MinX), std::min(box->lo_lat, e.MinY), std::max(box->hi_lon, e.MaxX),
                 std::max(box->hi_lat, e.MaxY)};
  };
  if (OGRLayerH cov = GDALDatasetGetLayerByName(ds, "M_COVR")) {
    OGR_L_ResetReading(cov);
    while (OGRFeatureH f = OGR_L_GetNextFeature(cov)) {
      FeatureCloser closer{f};
      const int catcov = OGR_F_GetFieldIndex(f, "CATCOV");
      OGRGeometryH g = OGR_F_GetGeometryRef(f);
      if (g == nullptr || OGR_G_IsEmpty(g) || (catcov >= 0 && OGR_F_GetFieldAsInteger(f, catcov) != 1)) continue;
      OGREnvelope e;
      OGR_G_GetEnvelope(g, &e);
      grow(e);
    }
  }
  if (!box) {
    OGREnvelope e;
    if (OGR_L_GetExtent(land, &e, TRUE) == OGRERR_NONE) grow(e);
  }
  return box;
}

std::string plural(std::size_t n, const char* one, const char* many) { return fmt::format("{} {}", n, n == 1 ? one : many); }

}  // namespace

bool isS57(const std::filesystem::path& file) {
  registerDrivers();
  QuietGdal quiet;
  return GDALIdentifyDriverEx(file.c_str(), GDAL_OF_VECTOR, kS57Only, nullptr) != nullptr;
}

void readS57(Reading& rd, const std::filesystem::path& file, const std::string& layer_asked) {
  if (rd.units == CoordinateUnits::Metres)
    rd.fail("units", "an S-57 chart is always WGS84 longitude/latitude: leave units out (or say degrees)");
  rd.units = CoordinateUnits::Degrees;
  const std::string layer_name = layer_asked.empty() ? "LNDARE" : layer_asked;
  registerDrivers();
  QuietGdal quiet;
  GdalMessages& said = quiet.messages;

  // Open options (GDAL's S57 driver):
  //  - LNAM_REFS=OFF: feature-to-feature relations (FFPT) are not needed for land outlines
  //    (the driver's default is ON, which builds LNAM strings for every feature);
  //  - UPDATES=APPLY: update cells beside the base (.001, .002, ...) are applied, so the land
  //    is the chart as corrected (the default, said explicitly). GDAL refuses to apply them to
  //    a base cell not named .000, so a cell under another name is read as it is (IGNORE);
  //  - RETURN_PRIMITIVES is left unset: the driver adds its IsolatedNode/ConnectedNode/Edge/
  //    Face layers as soon as the option is present, even as OFF (GDAL 3.6); unset means off;
  //  - SPLIT_MULTIPOINT, ADD_SOUNDG_DEPTH: soundings only, not read here.
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  const bool base_cell = ext == ".000";
  const char* const open_options[] = {"LNAM_REFS=OFF", base_cell ? "UPDATES=APPLY" : "UPDATES=IGNORE", nullptr};
  GDALDatasetH ds = GDALOpenEx(file.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY | GDAL_OF_VERBOSE_ERROR, kS57Only,
                               open_options, nullptr);
  if (ds == nullptr)
    rd.fail("", said.failure.empty() ? "cannot be read as an S-57 chart: GDAL's S57 driver does not recognise it"
                                     : "cannot be read as an S-57 chart: GDAL: " + said.failure);
  DatasetCloser closer{ds};
  said.failure.clear();  // from here on, a failure is the reading's

  OGRLayerH layer = GDALDatasetGetLayerByName(ds, layer_name.c_str());
  if (layer == nullptr) {
    std::vector<std::string> names;
    for (int i = 0; i < GDALDatasetGetLayerCount(ds); ++i) {
      const std::string name = OGR_L_GetName(GDALDatasetGetLayer(ds, i));
      if (name != "DSID") names.push_back(name);  // the cell's header record, not features
    }
    const std::string present = names.empty() ? "it has none" : fmt::format("its layers are {}", fmt::join(names, ", "));
    if (layer_asked.empty())
      rd.fail("", fmt::format("has no layer LNDARE (land areas): {}. A cell without land has no LNDARE (leave it "
                              "out), or name the layer to read with layer: NAME",
                              present));
    rd.fail("layer", fmt::format("no layer '{}' in the chart: {}", layer_name, present));
  }

  std::size_t features = 0, areas = 0, points = 0, lines = 0, empty = 0, other = 0, separate = 0;
  OGR_L_ResetReading(layer);
  while (OGRFeatureH f = OGR_L_GetNextFeature(layer)) {
    FeatureCloser fc{f};
    ++features;
    const std::string where = fmt::format("{} feature {}", layer_name, OGR_F_GetFID(f));
    OGRGeometryH g = OGR_F_GetGeometryRef(f);
    if (g == nullptr || OGR_G_IsEmpty(g)) {
      ++empty;
      continue;
    }
    switch (wkbFlatten(OGR_G_GetGeometryType(g))) {
      case wkbPolygon:
        separate += addPolygon(rd, where, g);
        ++areas;
        break;
      case wkbMultiPolygon:
        for (int i = 0; i < OGR_G_GetGeometryCount(g); ++i)
          separate += addPolygon(rd, fmt::format("{} polygon {}", where, i), OGR_G_GetGeometryRef(g, i));
        ++areas;
        break;
      case wkbPoint:
      case wkbMultiPoint:
        ++points;
        break;
      case wkbLineString:
      case wkbMultiLineString:
        ++lines;
        break;
      default:
        ++other;
    }
  }
  if (!said.failure.empty()) rd.fail(layer_name, "cannot be read: GDAL: " + said.failure);
  if (areas == 0)
    rd.fail(layer_asked.empty() ? "" : "layer",
            fmt::format("layer {} has no polygon features ({}: {}, {}, {} without geometry): no land to read{}",
                        layer_name, plural(features, "feature", "features"), plural(points, "point", "points"),
                        plural(lines, "line", "lines"), empty, layer_name == "LNDARE" ? "" : " (S-57 land areas are LNDARE)"));

  rd.coverage = coverage(ds, layer);
  rd.notes.push_back(fmt::format("coastline {}: S-57 layer {} read with {}: {} of {} features are areas", rd.file,
                                 layer_name, s57Support(), areas, features));
  if (!base_cell)
    rd.notes.push_back(fmt::format("coastline {}: not named .000: read without its update cells (GDAL applies "
                                   "updates to a base cell named .000 only)",
                                   rd.file));
  std::vector<std::string> skipped;
  if (points > 0) skipped.push_back(plural(points, "point", "points"));
  if (lines > 0) skipped.push_back(plural(lines, "line", "lines"));
  if (other > 0) skipped.push_back(fmt::format("{} of another geometry type", other));
  if (empty > 0) skipped.push_back(fmt::format("{} without geometry", empty));
  if (!skipped.empty())
    rd.notes.push_back(fmt::format("coastline {}: {} skipped: {} (land charted as a point or a line has no area: not an "
                                   "obstacle here)",
                                   rd.file, layer_name, fmt::join(skipped, ", ")));
  if (separate > 0)
    rd.notes.push_back(fmt::format("coastline {}: {} outside the outline of its feature read as land of its own",
                                   rd.file, plural(separate, "ring", "rings")));
  constexpr std::size_t kMaxWarnings = 5;
  for (std::size_t i = 0; i < std::min(said.warnings.size(), kMaxWarnings); ++i)
    rd.notes.push_back(fmt::format("coastline {}: GDAL: {}", rd.file, said.warnings[i]));
  if (said.warnings.size() > kMaxWarnings)
    rd.notes.push_back(fmt::format("coastline {}: GDAL: {} more warnings", rd.file, said.warnings.size() - kMaxWarnings));
}

}  // namespace coastline_detail
}  // namespace usvplan
