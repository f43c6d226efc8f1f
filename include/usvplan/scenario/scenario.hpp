#pragma once
// A validated, immutable scenario (format 1, DESIGN.md and docs/scenario-format.md). Built by
// io/scenario_loader from YAML; everything downstream (planners, simulator, pictures) reads it.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "usvplan/core/params.hpp"
#include "usvplan/core/vec2.hpp"
#include "usvplan/env/current.hpp"
#include "usvplan/env/obstacles.hpp"
#include "usvplan/env/traffic.hpp"

namespace usvplan {

/// Parameters of the 3-DOF model (eq. 3); see vessel/three_dof.hpp for their source.
struct ThreeDofSpec {
  bool enabled{false};
  std::string preset{"telemetron"};
};

struct VesselSpec {
  double speed{10};          ///< still-water forward speed u, m/s
  double max_yaw_rate{0.8};  ///< rad/s
  double max_accel{2.0};     ///< m/s^2
  double max_yaw_accel{1.6}; ///< rad/s^2
  double radius{3.0};        ///< hull collision radius, m
  ThreeDofSpec model;
};

struct Pose {
  Vec2 position;
  double heading{0};  ///< rad, counter-clockwise from east
};

struct GoalSpec {
  Vec2 position;
  double tolerance{10};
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
  ObstacleMap islands;           ///< real outlines: collisions
  ObstacleMap inflated_islands;  ///< eq. 2 outlines: planning
  ShipTraffic ships;
  std::optional<GeoOrigin> origin;
  /// The UTC instant of t = 0 (seconds since 1970-01-01T00:00:00Z) when real data (a NetCDF
  /// time axis, AIS reports, a start_time key) fixed it; see docs/real-data.md.
  std::optional<double> start_utc;
  /// One line each: what the loader decided about real data (variables chosen, polygons
  /// clipped, holes dropped, reports skipped), for `usvplan check` to show.
  std::vector<std::string> notes;
  PlannerParams params;

  /// Copy with another start/goal (CLI --start/--goal); validated by the loader's rules.
  Scenario withStartGoal(std::optional<Vec2> start, std::optional<Vec2> goal) const;
  /// Why `p` cannot be a start or goal (outside `bounds`, inside an inflated island), or ""
  /// when it can. The loader and withStartGoal share this rule.
  std::string placementProblem(Vec2 p) const;
};

}  // namespace usvplan
