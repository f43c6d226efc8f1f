// libFuzzer target: the GeoJSON coastline reader (io/coastline_reader) must refuse any file
// with InputError, never crash, hang or leak; accepted land must be finite polygons inside the
// bounds. The input is the file's text, read as degrees (RFC 7946) and as scenario metres.
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "fuzz_util.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/data/coastline_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const usvplan::fuzz::TempFile file(usvplan::fuzz::uniqueStem("coast"), ".geojson", data, size);
  const usvplan::Bounds area{{-4000, -4000}, {4000, 4000}};
  const usvplan::LocalProjection proj(usvplan::GeoOrigin{59.9, 10.6});
  for (const auto units : {usvplan::CoordinateUnits::Auto, usvplan::CoordinateUnits::Metres}) {
    usvplan::CoastlineOptions o;
    o.units = units;
    try {
      usvplan::fuzz::checkLand(usvplan::readCoastline(file.path(), area, proj, o), area);
    } catch (const usvplan::InputError&) {
    }
  }
  return 0;
}
