#pragma once
// A validated, immutable scenario (format 1, DESIGN.md and docs/scenario-format.md). Built by
// io/scenario_loader from YAML; everything downstream (planners, simulator, pictures) reads it.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "usvplan/core/parameters.hpp"
#include "usvplan/core/vec2.hpp"
#include "usvplan/env/current.hpp"
#include "usvplan/env/obstacles.hpp"
#include "usvplan/env/traffic.hpp"
#include "usvplan/scenario/mission.hpp"
#include "usvplan/scenario/sensing.hpp"
#include "usvplan/vessel/spec.hpp"

namespace usvplan {

struct Pose {
  Vec2 position;
  double heading{0};  ///< rad, counter-clockwise from east
};

struct GoalSpec {
  Vec2 position;
  double tolerance{10};
};

/// One entry of a critic list: a critic by name and its weight (nullopt: the critic's default,
/// e.g. heading_weight for `heading`).
struct CriticUse {
  std::string critic;
  std::optional<double> weight;
};

/// A local planner the scenario defines as a list of critics (`local_planners:`), as Nav2's
/// DWB controller is configured; `--local NAME` then selects it like a built-in one.
struct LocalPlannerDefinition {
  std::string name;
  std::vector<CriticUse> critics;  ///< in the order they run: vetoes first
};

/// One vessel of a fleet (`fleet:`, docs/scenario-format.md and docs/fleet.md): its own start,
/// its vessel (the scenario's `vessel` with the entry's keys merged over it) and its own goal.
struct FleetVessel {
  std::string name;
  Pose start;                  ///< heading: as given, else see heading_given
  bool heading_given{false};   ///< false: the bearing of its first point to make for (its first target, else its goal)
  VesselSpec vessel;
  std::optional<GoalSpec> goal;  ///< absent: the vessel ends at its last target (or at its start with return_to_start)
};

struct GeoOrigin {
  double lat{0}, lon{0};
};

struct Scenario {
  int format{1};
  std::string name, description;
  std::filesystem::path file;  ///< where it was read from (empty when built in code)
  Bounds bounds;
  Pose start;
  GoalSpec goal;
  VesselSpec vessel;
  std::shared_ptr<const CurrentField> current;  ///< never null (a zero UniformField when absent)
  double inflation{1.0};
  /// m, `obstacles.margin`: the safety margin of every island that does not set its own
  /// (a true offset of its outline, after eq. 2's scale; docs/scenario-format.md).
  double margin{0.0};
  /// m, each island's margin (empty: none has one); a coastline entry's `margin` sets its polygons'.
  std::vector<double> island_margins;
  ObstacleMap islands;           ///< real outlines: collisions
  ObstacleMap inflated_islands;  ///< planning outlines: eq. 2's scale, then the margin's offset
  ShipTraffic ships;
  /// The `sensing:` block; absent: the local planner sees every ship's true state.
  std::optional<SensingSpec> sensing;
  std::optional<GeoOrigin> origin;
  /// The UTC instant of t = 0 (seconds since 1970-01-01T00:00:00Z) when real data (a NetCDF
  /// time axis, AIS reports, a start_time key) fixed it; see docs/real-data.md.
  std::optional<double> start_utc;
  /// One line each: what the loader decided about real data (variables chosen, polygons
  /// clipped, holes dropped, reports skipped), for `usvplan check` to show.
  std::vector<std::string> notes;
  /// The `planner:` block: parameter values by name, each checked against the owning module's
  /// table (the others keep their defaults). Every module reads its own struct from it
  /// (e.g. SamplingParams::from(params)).
  ParamValues params;
  /// The `local_planners:` block.
  std::vector<LocalPlannerDefinition> local_planners;
  /// The `mission:` block: targets between start and goal (absent: start to goal, as always).
  std::optional<MissionSpec> mission;
  /// The `fleet:` block: several vessels sharing the mission's targets (empty: one vessel, the
  /// scenario's start, goal and vessel, as always). With a fleet, `start` and `goal` above are
  /// the first vessel's when the file leaves them out, and no fleet code reads them.
  std::vector<FleetVessel> fleet;

  /// Sets the islands' real outlines, eq. 2's scale and each island's margin (m; empty: none),
  /// and derives the planning outlines from them, so that they never disagree (the loader,
  /// `sweep` and code-built scenes use it). Planning outline = offsetPolygon(inflatePolygon(
  /// outline, scale), margin): the scale about the centroid first, then the offset in metres.
  void setIslands(std::vector<Polygon> outlines, double inflation_scale, std::vector<double> margins = {});
  /// Another eq. 2 scale for the same islands (the inflated outlines follow).
  void setInflation(double inflation_scale);
  /// Copy with another start/goal (CLI --start/--goal); validated by the loader's rules.
  Scenario withStartGoal(std::optional<Vec2> start, std::optional<Vec2> goal) const;
  /// Why `p` cannot be a start or goal (outside `bounds`, inside an inflated island), or ""
  /// when it can. The loader and withStartGoal share this rule.
  std::string placementProblem(Vec2 p) const;
};

}  // namespace usvplan
