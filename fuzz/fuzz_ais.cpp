// libFuzzer target: the AIS CSV reader (io/ais_reader) must refuse any file with InputError,
// never crash, hang or leak; every ship it returns must have a finite track. The first byte
// picks options (max_ships, a start time), the rest is the file's text.
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "fuzz_util.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/data/ais_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  usvplan::AisOptions o;
  o.max_ships = data[0] & 3u;
  if (data[0] & 4u) o.start_time = 1.7e9;
  if (data[0] & 8u) o.max_speed = 0;
  const usvplan::fuzz::TempFile file(usvplan::fuzz::uniqueStem("ais"), ".csv", data + 1, size - 1);
  const usvplan::Bounds area{{-4000, -4000}, {4000, 4000}};
  try {
    const usvplan::LocalProjection proj(usvplan::GeoOrigin{59.9, 10.6});
    const usvplan::AisTraffic t = usvplan::readAis(file.path(), proj, area, o);
    if (!std::isfinite(t.start_time)) std::abort();
    if (o.max_ships > 0 && t.ships.size() > o.max_ships) std::abort();
    for (const usvplan::Ship& s : t.ships) {
      if (!(s.radius >= 0.0) || !std::isfinite(s.radius) || s.name.empty()) std::abort();
      for (double at : {-100.0, 0.0, 600.0}) {
        const usvplan::ShipState st = s.at(at);
        if (!st.position.finite() || !st.velocity.finite()) std::abort();
      }
    }
  } catch (const usvplan::InputError&) {
  }
  return 0;
}
