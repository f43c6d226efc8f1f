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

/// What a fleet's allocation minimises (`mission.objective`; docs/fleet.md).
enum class MissionObjective {
  Makespan,  ///< the latest vessel's time (ties: the least total); the default
  Total,     ///< the sum of the vessels' times
};

struct MissionSpec {
  std::vector<MissionTarget> targets;
  /// false: visit in the listed order (`order: given`, the default); true: `order: optimise`,
  /// the order of least total sailing time, dwells included (docs/missions.md).
  bool optimise{false};
  /// The voyage ends back at the start (the scenario's goal is then the start).
  bool return_to_start{false};
  /// With a fleet only (`mission.objective`): what the allocation minimises.
  MissionObjective objective{MissionObjective::Makespan};
  /// The voyage ends on reaching its last target (EndMode::FreeEnd): set for a fleet vessel
  /// without a goal when its share becomes a single-vessel mission (mission/fleet.hpp); not a
  /// scenario key.
  bool end_at_last_target{false};
};

}  // namespace usvplan
