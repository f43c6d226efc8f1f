#pragma once
// A 300 m x 300 m test scene as YAML: one eddy (eq. 1), one island, scene 1's hull at 10 m/s,
// and whatever else a test adds (ships, a variation, planner settings). Small enough that the
// grid planners and the reference take milliseconds.
#include <string>

#include <fmt/format.h>

namespace usvplan::test_support {

struct SmallScene {
  std::string name;
  std::string start;   ///< YAML flow map, e.g. "{position: [-120, -120], heading: 0.78}"
  std::string goal;    ///< likewise, with its tolerance
  std::string eddy;    ///< one `eddies:` entry, e.g. "{center: [60, -70], a: [200, 200], core_radius: 40}"
  std::string island;  ///< the polygon's vertices, e.g. "[[-20, -20], [20, -20], [20, 20], [-20, 20]]"
  std::string current_extra{};  ///< more lines of the `current:` block (2-space indented), or ""
  std::string extra{};          ///< more top-level lines, or ""
};

inline std::string smallSceneYaml(const SmallScene& s) {
  return fmt::format(
      "format: 1\nname: {}\nbounds: [[-150, -150], [150, 150]]\nstart: {}\ngoal: {}\n"
      "vessel: {{speed: 10, max_yaw_rate: 0.8, max_accel: 2, max_yaw_accel: 1.6, radius: 3}}\n"
      "current:\n  eddies:\n    - {}\n{}obstacles:\n  inflation: 1.3\n  static:\n    - polygon: {}\n{}",
      s.name, s.start, s.goal, s.eddy, s.current_extra, s.island, s.extra);
}

}  // namespace usvplan::test_support
