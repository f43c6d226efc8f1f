#pragma once
// A simulation result as JSON (the `usvplan simulate --json` contract of DESIGN.md) and the
// trajectory as CSV. Non-finite numbers (an infeasible plan's +inf sailing time) are written
// as null, since JSON has no infinity.
#include <iosfwd>
#include <optional>

#include <nlohmann/json.hpp>

#include "usvplan/scenario/scenario.hpp"
#include "usvplan/sim/simulator.hpp"

namespace usvplan {

struct SimJsonOptions {
  /// Write the CPU-time fields (compute_time, global_compute_time, local_compute_time, the
  /// first plan's compute_time and, with sensing, sensing.compute_time). Off, two runs with the
  /// same seed give identical text.
  bool timings{true};
};

/// `scenario` may be null (then "scenario" is null). A scenario with an `origin` also gets
/// "origin" {lat, lon} and, beside every position array in metres, its WGS84 twin in degrees
/// ([lat, lon] pairs): "trajectory_geo" (one per trajectory sample), "global_path_geo",
/// "global_paths_geo" (docs/real-data.md, "Outputs").
nlohmann::json simResultToJson(const SimResult& result, const Scenario* scenario, const SimJsonOptions& options = {});

/// A finite number, or null.
nlohmann::json finiteOrNull(double x);

/// Header `t,x,y,heading,u,r`, then one line per trajectory sample (17 significant digits).
/// With `origin`, two more columns `lat,lon` (WGS84 degrees of x, y).
void writeTrajectoryCsv(const SimResult& result, std::ostream& out, const std::optional<GeoOrigin>& origin = std::nullopt);

}  // namespace usvplan
