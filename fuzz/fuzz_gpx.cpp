// libFuzzer target: the GPX stations reader (data/gpx_reader) must refuse any file with
// InputError, never crash, hang or leak; accepted stations must be named, finite and within
// [-90, 90] x [-180, 180] degrees.
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "fuzz_util.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/data/gpx_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const usvplan::fuzz::TempFile file(usvplan::fuzz::uniqueStem("stations"), ".gpx", data, size);
  try {
    const auto stations = usvplan::readGpxStations(file.path());
    if (stations.empty()) std::abort();
    for (const usvplan::NamedPosition& s : stations) {
      const double lat = s.position.lat, lon = s.position.lon;
      if (s.name.empty() || !std::isfinite(lat) || !std::isfinite(lon) || std::abs(lat) > 90 || std::abs(lon) > 180)
        std::abort();
    }
  } catch (const usvplan::InputError&) {
  }
  return 0;
}
