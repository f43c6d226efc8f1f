#pragma once
// A global plan as JSON (the `usvplan plan --json` contract of DESIGN.md): planner, feasible,
// path, path_length, sailing_time, compute_time, iterations, tree_size, message, the planner's
// extra figures and, when it was recorded, the tree. JSON has no infinity: a non-finite number
// (an infeasible plan's +inf sailing time) is written as null.
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "usvplan/global/planner.hpp"

namespace usvplan {

struct PlanJsonOptions {
  /// Write compute_time (and a planner's own CPU figures in extra, compute_time_*). Off, two
  /// runs with the same seed give identical text.
  bool timings{true};
  /// The scenario's origin: then "path_geo" gives the path in WGS84 degrees, [lat, lon] pairs.
  std::optional<GeoOrigin> origin;
};

nlohmann::json planResultToJson(const PlanResult& result, const PlanJsonOptions& options = {});

/// [x, y].
nlohmann::json pointToJson(Vec2 p);
class LocalProjection;
/// The path in WGS84 degrees through `projection`: [[lat, lon], ...] (non-finite as null).
nlohmann::json geoPathToJson(const LocalProjection& projection, const std::vector<Vec2>& path);
/// A finite number, or null.
nlohmann::json numberOrNull(double x);

}  // namespace usvplan
