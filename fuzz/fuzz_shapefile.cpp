// libFuzzer target: the Shapefile coastline reader (io/coastline_reader via shapelib) must
// refuse any input with InputError, never crash, hang or leak; accepted land must be finite
// polygons inside the bounds.
//
// A shapefile is several files; the input encodes them:
//   byte 0   flags: bit 0 set = the .shx is given (else it is derived from the .shp's record
//            headers, so that mutations reach the record parser), bit 1 = write a .prj naming
//            a geographic CRS, bit 2 = read with units: metres
//   bit 0 set: bytes 1-2 = the .shx length n (little-endian), then n bytes of .shx, then .shp
//   bit 0 clear: bytes 1... = the .shp
// No .dbf is needed: readCoastline reads geometry only (SHPOpen opens .shp and .shx).
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <vector>

#include "fuzz_util.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/data/coastline_reader.hpp"

namespace {

std::uint32_t bigEndian(const std::uint8_t* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | p[3];
}
void putBigEndian(std::uint8_t* p, std::uint32_t v) {
  p[0] = static_cast<std::uint8_t>(v >> 24);
  p[1] = static_cast<std::uint8_t>(v >> 16);
  p[2] = static_cast<std::uint8_t>(v >> 8);
  p[3] = static_cast<std::uint8_t>(v);
}

/// The .shx of a .shp: its 100-byte header (file length fixed up), then (offset, length) in
/// 16-bit words per record, walking the record headers until they run off the end.
std::vector<std::uint8_t> deriveShx(const std::uint8_t* shp, std::size_t size) {
  std::vector<std::uint8_t> shx(100, 0);
  if (size >= 100) std::memcpy(shx.data(), shp, 100);
  std::size_t pos = 100;
  while (pos + 8 <= size && shx.size() < 100 + 8 * 100000) {
    const std::uint32_t words = bigEndian(shp + pos + 4);
    std::uint8_t rec[8];
    putBigEndian(rec, static_cast<std::uint32_t>(pos / 2));
    putBigEndian(rec + 4, words);
    shx.insert(shx.end(), rec, rec + 8);
    const std::size_t next = pos + 8 + 2 * static_cast<std::size_t>(words);
    if (next <= pos) break;
    pos = next;
  }
  putBigEndian(shx.data() + 24, static_cast<std::uint32_t>(shx.size() / 2));
  return shx;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::uint8_t flags = data[0];
  const std::uint8_t* shp = data + 1;
  std::size_t shp_size = size - 1;
  std::vector<std::uint8_t> shx;
  if (flags & 1u) {
    if (size < 3) return 0;
    const std::size_t n = std::min<std::size_t>(data[1] | (std::size_t{data[2]} << 8), size - 3);
    shx.assign(data + 3, data + 3 + n);
    shp = data + 3 + n;
    shp_size = size - 3 - n;
  } else {
    shx = deriveShx(shp, shp_size);
  }
  const std::string stem = usvplan::fuzz::uniqueStem("coast");
  const usvplan::fuzz::TempFile shp_file(stem, ".shp", shp, shp_size);
  const usvplan::fuzz::TempFile shx_file(stem, ".shx", shx.data(), shx.size());
  static const char kPrj[] = "GEOGCS[\"WGS 84\",DATUM[\"WGS_1984\",SPHEROID[\"WGS 84\",6378137,298.257223563]],"
                             "PRIMEM[\"Greenwich\",0],UNIT[\"degree\",0.0174532925199433]]";
  std::optional<usvplan::fuzz::TempFile> prj;
  if (flags & 2u) prj.emplace(stem, ".prj", reinterpret_cast<const std::uint8_t*>(kPrj), sizeof kPrj - 1);

  const usvplan::Bounds area{{-4000, -4000}, {4000, 4000}};
  usvplan::CoastlineOptions o;
  if (flags & 4u) o.units = usvplan::CoordinateUnits::Metres;
  try {
    const usvplan::LocalProjection proj(usvplan::GeoOrigin{59.9, 10.6});
    usvplan::fuzz::checkLand(usvplan::readCoastline(shp_file.path(), area, proj, o), area);
  } catch (const usvplan::InputError&) {
  }
  return 0;
}
