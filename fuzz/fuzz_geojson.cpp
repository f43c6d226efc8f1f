// libFuzzer target: the GeoJSON coastline reader (io/coastline_reader) must refuse any file
// with InputError, never crash, hang or leak; accepted land must be finite polygons inside the
// bounds. The input is the file's text, read as degrees (RFC 7946) and as scenario metres.
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "fuzz_util.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/io/coastline_reader.hpp"

namespace {

void checkLand(const usvplan::Coastline& c, const usvplan::Bounds& b) {
  const double eps = 1e-6 * (b.width() + b.height());
  for (const usvplan::Polygon& poly : c.land) {
    if (poly.size() < 3) std::abort();
    for (const usvplan::Vec2& v : poly)
      if (!v.finite() || v.x < b.min.x - eps || v.x > b.max.x + eps || v.y < b.min.y - eps || v.y > b.max.y + eps)
        std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const usvplan::fuzz::TempFile file(usvplan::fuzz::uniqueStem("coast"), ".geojson", data, size);
  const usvplan::Bounds area{{-4000, -4000}, {4000, 4000}};
  const usvplan::LocalProjection proj(usvplan::GeoOrigin{59.9, 10.6});
  for (const auto units : {usvplan::CoordinateUnits::Auto, usvplan::CoordinateUnits::Metres}) {
    usvplan::CoastlineOptions o;
    o.units = units;
    try {
      checkLand(usvplan::readCoastline(file.path(), area, proj, o), area);
    } catch (const usvplan::InputError&) {
    }
  }
  return 0;
}
