#pragma once
// Parameter sweeps (`usvplan sweep`): one or more scenario keys, each over a list of values,
// as a grid; every grid point is run over seeds 1..runs and summarised as mean ± sd of every
// metric. Keys: `planner.<name>` (any entry of parameterTable()) and `vessel.<field>` (speed,
// max_yaw_rate, max_accel, max_yaw_accel, radius), plus `inflation`.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "usvplan/scenario/scenario.hpp"

namespace usvplan::study {

struct SweepAxis {
  std::string key;              ///< e.g. planner.current_gain
  std::vector<double> values;
};
/// Parses "planner.current_gain=0.6,0.9,1.2"; throws InputError naming --param.
SweepAxis parseSweepAxis(const std::string& text);
/// The scenario with `key` set to `value`; throws InputError for an unknown key or a value out of range.
Scenario withParameter(const Scenario& s, const std::string& key, double value);

struct SweepOptions {
  std::vector<SweepAxis> axes;
  std::string planner{"coc-rrtstar"};   ///< global planner
  std::string local;                    ///< empty: plan only; else simulate with this local planner
  int runs{5};
  std::optional<std::uint64_t> iterations;
  std::function<void(std::size_t done, std::size_t total)> progress;
};

struct SweepRun {
  std::vector<double> point;  ///< one value per axis
  std::uint64_t seed{0};
  bool ok{false};             ///< feasible plan / goal reached
  double path_length{0}, sailing_time{0}, compute_time{0};
  int collisions{0};
  std::vector<Vec2> path;     ///< the route (global path, or the sailed track when simulating)
};

struct SweepSummary {
  std::vector<double> point;
  int runs{0}, ok{0};
  double length_mean{0}, length_sd{0}, time_mean{0}, time_sd{0}, compute_mean{0}, collisions_mean{0};
};

std::vector<SweepRun> runSweep(const Scenario& base, const SweepOptions& options);
/// Mean ± sd per grid point, over the runs that succeeded (times of failed runs are not averaged).
std::vector<SweepSummary> summarise(const std::vector<SweepRun>& runs, std::size_t axes);

}  // namespace usvplan::study
