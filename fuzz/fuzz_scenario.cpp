// libFuzzer target: the scenario loader must refuse any input with InputError, never crash,
// hang or leak. Every accepted scenario must be internally consistent.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "usvplan/core/error.hpp"
#include "usvplan/data/scenario_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const usvplan::Scenario s = usvplan::loadScenarioFromString(text, "/nonexistent-fuzz-dir", "fuzz.yaml");
    // Accepted: the invariants the loader promises.
    if (!(s.vessel.speed > 0.0) || !s.bounds.contains(s.start.position) || !s.bounds.contains(s.goal.position) ||
        s.inflated_islands.inside(s.start.position) || s.inflated_islands.inside(s.goal.position) || !s.current)
      std::abort();
    const usvplan::Vec2 c = s.current->at(s.start.position, 0.0);
    if (!std::isfinite(c.x) || !std::isfinite(c.y)) std::abort();
  } catch (const usvplan::InputError&) {
    // the one acceptable refusal
  }
  return 0;
}
