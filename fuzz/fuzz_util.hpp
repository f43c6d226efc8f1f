#pragma once
// Helpers shared by the file-reader fuzz targets: the readers take a path, so each input is
// written to a fresh file in a per-process temporary folder and removed afterwards.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "usvplan/data/coastline_reader.hpp"

namespace usvplan::fuzz {

/// The per-process scratch folder (created on first use, removed at exit).
inline const std::filesystem::path& scratchDir() {
  static const std::filesystem::path dir = [] {
    std::string tmpl = (std::filesystem::temp_directory_path() / "usvplan-fuzz-XXXXXX").string();
    if (mkdtemp(tmpl.data()) == nullptr) std::abort();
    std::filesystem::path p(tmpl);
    static const std::filesystem::path keep = p;
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(keep, ec);
    });
    return p;
  }();
  return dir;
}

/// A file holding `size` bytes at `data`, removed when this goes out of scope. `stem` + `ext`
/// names it (several files of one input share a stem: a shapefile's .shp and .shx).
class TempFile {
 public:
  TempFile(const std::string& stem, const std::string& ext, const std::uint8_t* data, std::size_t size)
      : path_(scratchDir() / (stem + ext)) {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!out) std::abort();
  }
  ~TempFile() {
    std::error_code ec;
    std::filesystem::remove(path_, ec);
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// A stem unique within this process.
inline std::string uniqueStem(const char* prefix) {
  static std::uint64_t n = 0;
  return std::string(prefix) + "-" + std::to_string(++n);
}

/// The coastline readers' contract on any input they accept: land polygons of >= 3 finite
/// vertices inside the bounds (to rounding). Aborts (a fuzzer finding) otherwise.
inline void checkLand(const Coastline& c, const Bounds& b) {
  const double eps = 1e-6 * (b.width() + b.height());
  for (const Polygon& poly : c.land) {
    if (poly.size() < 3) std::abort();
    for (const Vec2& v : poly)
      if (!v.finite() || v.x < b.min.x - eps || v.x > b.max.x + eps || v.y < b.min.y - eps || v.y > b.max.y + eps)
        std::abort();
  }
}

}  // namespace usvplan::fuzz
