// libFuzzer target: the NetCDF current reader (io/netcdf_reader) must refuse any file with
// InputError, never crash, hang, leak or exhaust memory; an accepted field must be finite.
// The input is the file's bytes (classic or netCDF-4/HDF5), read twice: as a longitude/latitude
// grid placed by a projection, and with no projection (a grid in metres).
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "fuzz_util.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/io/netcdf_reader.hpp"

namespace {

void checkField(const usvplan::NetcdfCurrent& c, const usvplan::Bounds& area) {
  if (!c.field) std::abort();
  for (double fx : {0.0, 0.3, 0.5, 1.0})
    for (double fy : {0.0, 0.5, 0.9}) {
      const usvplan::Vec2 p{area.min.x + fx * area.width(), area.min.y + fy * area.height()};
      const usvplan::Vec2 v = c.field->at(p, 0.0);
      if (!std::isfinite(v.x) || !std::isfinite(v.y)) std::abort();
      (void)c.field->hasData(p, 3600.0);
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const usvplan::fuzz::TempFile file(usvplan::fuzz::uniqueStem("nc"), ".nc", data, size);
  const usvplan::Bounds area{{-4000, -4000}, {4000, 4000}};
  try {
    const usvplan::LocalProjection proj(usvplan::GeoOrigin{59.9, 10.6});
    checkField(usvplan::readNetcdfCurrent(file.path(), {}, proj, area), area);
  } catch (const usvplan::InputError&) {
  }
  try {
    checkField(usvplan::readNetcdfCurrent(file.path(), {}, std::nullopt, area), area);
  } catch (const usvplan::InputError&) {
  }
  return 0;
}
