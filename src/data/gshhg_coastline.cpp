// GSHHG coastlines through GMT (built with libgmt only: USVPLAN_HAVE_GMT). GMT's own `coast`
// module, called through its C API, dumps the shorelines of a region from Debian's
// gmt-gshhg-* data; shore_rings.cpp joins and closes them into polygons by level; the common
// pipeline of coastline_reader.cpp then clips, projects and simplifies them like any file.
#include <gmt/gmt.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "coastline_internal.hpp"
#include "usvplan/data/shore_rings.hpp"

namespace usvplan {

namespace coastline_detail {

namespace {

// GMT reports through a callback without a user pointer: the session's messages go here.
thread_local std::string* gmt_messages = nullptr;
int collectMessage(FILE*, const char* message) {
  if (gmt_messages != nullptr) *gmt_messages += message;
  return 0;
}

/// One GMT session; destroyed on every path out (GMT_SESSION_NOEXIT: errors return, never exit).
class GmtSession {
 public:
  GmtSession() {
    gmt_messages = &messages_;
    api_ = GMT_Create_Session("usvplan", GMT_PAD_DEFAULT,
                              GMT_SESSION_NOEXIT | GMT_SESSION_EXTERNAL | GMT_SESSION_NOHISTORY, collectMessage);
  }
  ~GmtSession() {
    for (const std::string& f : open_) GMT_Close_VirtualFile(api_, f.c_str());
    if (api_ != nullptr) GMT_Destroy_Session(api_);
    gmt_messages = nullptr;
  }
  GmtSession(const GmtSession&) = delete;
  GmtSession& operator=(const GmtSession&) = delete;

  void* api() const { return api_; }
  std::string messages() const {
    std::string m = messages_;
    while (!m.empty() && (m.back() == '\n' || m.back() == ' ')) m.pop_back();
    return m;
  }
  /// A virtual file GMT writes a dataset into (empty on failure).
  std::string outputFile(unsigned geometry) { return open(geometry, GMT_OUT, nullptr); }
  std::string inputFile(unsigned geometry, void* data) { return open(geometry, GMT_IN, data); }

 private:
  std::string open(unsigned geometry, unsigned direction, void* data) {
    char name[GMT_VF_LEN] = {};
    if (GMT_Open_VirtualFile(api_, GMT_IS_DATASET, geometry, direction | GMT_IS_REFERENCE, data, name) != GMT_NOERROR)
      return {};
    open_.emplace_back(name);
    return name;
  }
  void* api_{nullptr};
  std::string messages_;
  std::vector<std::string> open_;
};

std::string region(const GeoBox& w) {
  return fmt::format("-R{:.10f}/{:.10f}/{:.10f}/{:.10f}", w.lo_lon, w.hi_lon, w.lo_lat, w.hi_lat);
}

/// GSHHG has no shoreline inside a window that is all land or all sea: ask GMT which one the
/// window's centre is (gmtselect keeps a point on land).
bool centreIsLand(Reading& rd, GmtSession& gmt, char resolution, const GeoBox& w, const std::string& dir) {
  uint64_t dim[4] = {1, 1, 1, 2};  // tables, segments, rows, columns
  auto* point = static_cast<GMT_DATASET*>(
      GMT_Create_Data(gmt.api(), GMT_IS_DATASET, GMT_IS_POINT, GMT_CONTAINER_AND_DATA, dim, nullptr, nullptr, 0, 0, nullptr));
  if (point == nullptr) rd.fail("gshhg", fmt::format("GMT cannot make a dataset: {}", gmt.messages()));
  point->table[0]->segment[0]->data[0][0] = 0.5 * (w.lo_lon + w.hi_lon);
  point->table[0]->segment[0]->data[1][0] = 0.5 * (w.lo_lat + w.hi_lat);
  point->table[0]->segment[0]->n_rows = 1;
  const std::string in = gmt.inputFile(GMT_IS_POINT, point), out = gmt.outputFile(GMT_IS_POINT);
  if (in.empty() || out.empty()) rd.fail("gshhg", fmt::format("GMT cannot open a virtual file: {}", gmt.messages()));
  std::string args = fmt::format("{} -D{} -Ns/k {} ->{} --DIR_GSHHG={}", in, resolution, region(w), out, dir);
  if (GMT_Call_Module(gmt.api(), "select", GMT_MODULE_CMD, args.data()) != GMT_NOERROR)
    rd.fail("gshhg", fmt::format("GMT's select failed: {}", gmt.messages()));
  const auto* kept = static_cast<GMT_DATASET*>(GMT_Read_VirtualFile(gmt.api(), out.c_str()));
  return kept != nullptr && kept->n_records > 0;
}

}  // namespace

std::string gshhgVersion() {
  unsigned major = 0, minor = 0, patch = 0;
  GMT_Get_Version(nullptr, &major, &minor, &patch);
  return fmt::format("GMT {}.{}.{}", major, minor, patch);
}

void readGshhg(Reading& rd, const GshhgRequest& request, const GeoBox& window) {
  GmtSession gmt;
  if (gmt.api() == nullptr) rd.fail("gshhg", fmt::format("GMT would not start a session: {}", gmt.messages()));

  // The data: GMT's DIR_GSHHG (Debian: /usr/share/gmt-gshhg), one file per resolution, unless
  // USVPLAN_GSHHG_DIR says otherwise (tests, odd installs). Every module call is told the folder.
  std::string dir;
  if (const char* env = std::getenv("USVPLAN_GSHHG_DIR"); env != nullptr && *env != '\0') {
    dir = env;
  } else {
    char value[4096] = {};
    if (GMT_Get_Default(gmt.api(), "DIR_GSHHG", value) == GMT_NOERROR) dir = value;
  }
  const std::filesystem::path data = std::filesystem::path(dir) / fmt::format("binned_GSHHS_{}.nc", request.letter);
  if (dir.empty() || !std::filesystem::exists(data))
    rd.fail("gshhg", fmt::format("GSHHG at {} resolution is not installed (no {}). On Debian: apt-get install {}",
                                 request.name, data.string(), gshhgPackage(request.letter)));

  const std::string out = gmt.outputFile(GMT_IS_LINE);
  if (out.empty()) rd.fail("gshhg", fmt::format("GMT cannot open a virtual file: {}", gmt.messages()));
  std::string args = fmt::format("{} -D{} -M -W -A0/1/{} ->{} --DIR_GSHHG={}", region(window), request.letter,
                                 request.max_level, out, dir);
  if (GMT_Call_Module(gmt.api(), "coast", GMT_MODULE_CMD, args.data()) != GMT_NOERROR)
    rd.fail("gshhg", fmt::format("GMT's coast failed: {}", gmt.messages()));
  const auto* shores = static_cast<GMT_DATASET*>(GMT_Read_VirtualFile(gmt.api(), out.c_str()));

  // Pieces by level: GMT names the level in each segment's header ("Shore Bin # 12250, Level 1").
  std::vector<std::vector<ShorePiece>> by_level(static_cast<std::size_t>(request.max_level));
  std::size_t pieces = 0;
  for (uint64_t t = 0; shores != nullptr && t < shores->n_tables; ++t)
    for (uint64_t s = 0; s < shores->table[t]->n_segments; ++s) {
      const GMT_DATASEGMENT* seg = shores->table[t]->segment[s];
      int level = 1;
      if (seg->header != nullptr)
        if (const char* at = std::strstr(seg->header, "Level "); at != nullptr) level = std::atoi(at + 6);
      // GMT also writes a bare header for every bin the window touches without a shoreline.
      if (level < 1 || level > request.max_level || seg->n_columns < 2 || seg->n_rows < 2) continue;
      ShorePiece piece;
      piece.points.reserve(seg->n_rows);
      for (uint64_t k = 0; k < seg->n_rows; ++k) piece.points.push_back({seg->data[0][k], seg->data[1][k]});
      by_level[static_cast<std::size_t>(level - 1)].push_back(std::move(piece));
      ++pieces;
    }

  const ShoreBox box{{window.lo_lon, window.lo_lat}, {window.hi_lon, window.hi_lat}};
  std::size_t rings = 0, joined = 0, closed = 0, dropped = 0;
  for (std::size_t k = 0; k < by_level.size(); ++k) {
    const int level = static_cast<int>(k) + 1;
    const AssembledShore a = assembleShoreRings(by_level[k], box, level % 2 == 1, 1e-7);
    joined += a.joined, closed += a.closed_on_edge, dropped += a.dropped;
    for (std::size_t i = 0; i < a.rings.size(); ++i)
      rd.polygons.push_back({a.rings[i], 0, fmt::format("GSHHG level {} ring {}", level, i), level});
    rings += a.rings.size();
  }
  if (pieces == 0 && centreIsLand(rd, gmt, request.letter, window, dir)) {
    rd.polygons.push_back({{{window.lo_lon, window.lo_lat}, {window.hi_lon, window.lo_lat}, {window.hi_lon, window.hi_lat},
                            {window.lo_lon, window.hi_lat}},
                           0,
                           "GSHHG: the whole window is land",
                           1});
    rd.notes.push_back(fmt::format("coastline {}: no shoreline near the bounds, and their centre is on land: all land", rd.file));
  }
  rd.coverage = window;
  rd.notes.push_back(fmt::format("coastline {}: {} ({}), levels 1–{}: {} shoreline pieces → {} rings ({} joined at GSHHG "
                                 "bin edges, {} closed along the window's edge)",
                                 rd.file, data.filename().string(), gshhgVersion(), request.max_level, pieces, rings, joined,
                                 closed));
  if (dropped > 0)
    rd.notes.push_back(fmt::format("coastline {}: {} open shoreline piece{} neither joined nor ending on the window's edge: "
                                   "dropped",
                                   rd.file, dropped, dropped == 1 ? "" : "s"));
}

}  // namespace coastline_detail

std::string gshhgSupport() { return coastline_detail::gshhgVersion(); }

}  // namespace usvplan
