#pragma once
// What a scenario's `mission:` block says (docs/scenario-format.md, "mission"): targets to
// visit between the start and the goal, each reached on coming within its tolerance and left
// after its dwell, in the listed order or in the order of least sailing time.
#include <string>
#include <vector>

#include "usvplan/core/vec2.hpp"

namespace usvplan {

struct MissionTarget {
  std::string name;
  Vec2 position;
  double tolerance{10};  ///< m: reached on coming this close (default: the goal's tolerance)
  double dwell{0};       ///< s: time spent there (station held) before leaving
};

struct MissionSpec {
  std::vector<MissionTarget> targets;
  /// false: visit in the listed order (`order: given`, the default); true: `order: optimise`,
  /// the order of least total sailing time, dwells included (docs/missions.md).
  bool optimise{false};
  /// The voyage ends back at the start (the scenario's goal is then the start).
  bool return_to_start{false};
};

}  // namespace usvplan
