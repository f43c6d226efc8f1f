// libFuzzer target: the NetCDF current reader (io/netcdf_reader) must refuse any file with
// InputError, never crash, hang, leak or exhaust memory; an accepted field must be finite.
// The input is the file's bytes, read twice: as a longitude/latitude grid placed by a
// projection, and with no projection (a grid in metres).
//
// Classic files (CDF-1/2/5) only. An input carrying the HDF5 signature where netCDF-C looks for
// it (offset 0, 512, 1024, 2048, ...) is skipped: netCDF-4 metadata is parsed by libhdf5 1.10
// and netCDF-C 4.9, which have memory errors of their own on hostile HDF5 (found here in CI:
// memcpy-param-overlap under nc4_get_var_meta) that usvplan cannot check for or fix. Their
// fuzzing is upstream's (OSS-Fuzz); docs/reliability.md says to read netCDF-4 files from trusted
// sources only.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "fuzz_util.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/data/netcdf_reader.hpp"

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

bool hasHdf5Signature(const std::uint8_t* data, std::size_t size) {
  static const unsigned char kSignature[8] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};
  for (std::size_t at = 0; at + sizeof kSignature <= size; at = at == 0 ? 512 : at * 2)
    if (std::memcmp(data + at, kSignature, sizeof kSignature) == 0) return true;
  return false;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (hasHdf5Signature(data, size)) return 0;  // not fuzzed: see the top of this file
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
