#pragma once
// What the own ship keeps of the traffic when it senses as at sea (docs/simulation.md,
// "Sensing"): one track per ship, a constant-velocity Kalman filter (state x, y, v_x, v_y), or
// a two-mode IMM of them (steady and manoeuvring; tracker_params.def), updated with each AIS
// report (position and velocity) or radar detection (position only) at the report's time of
// validity, and predicted to the present for the local planner. Reports
// may arrive late and out of order (AIS is delayed, radar is not): a late report is put in its
// place among the track's recent reports and those after it are filtered again, so the track
// is what filtering in time order would have given. A track silent for track_drop_time is
// dropped. The tracker never sees the ships' true states, only reports.
#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "usvplan/core/vec2.hpp"
#include "usvplan/local/tracker_params.hpp"

namespace usvplan {

enum class SensorKind { Ais, Radar };

/// One measurement of one ship, as the own ship receives it.
struct ShipReport {
  /// Which ship: an AIS report carries its MMSI; a radar detection is taken as associated with
  /// the right ship (perfect association, a simplification docs/simulation.md states).
  std::size_t ship{0};
  SensorKind sensor{SensorKind::Ais};
  double t_valid{0};     ///< s, when it was measured: the time the filter uses
  double t_received{0};  ///< s, when it reached the own ship (>= t_valid)
  Vec2 position;
  std::optional<Vec2> velocity;  ///< AIS (SOG/COG as a vector); radar: none
  double position_sigma{0};      ///< m per axis: the sensor's stated accuracy (the filter's R)
  double velocity_sigma{0};      ///< m/s per axis
};

/// A track predicted to some time.
struct TrackEstimate {
  std::size_t ship{0};
  double t{0};               ///< the time predicted to
  Vec2 position, velocity;
  double position_sigma{0};  ///< m, root of the mean of the two position variances
  double velocity_sigma{0};  ///< m/s, likewise
  double last_report{0};     ///< s, time of validity of the newest report filtered
};

/// What add() did with a report.
enum class ReportUse {
  Started,    ///< began a new track
  Filtered,   ///< in time order: one update
  Reordered,  ///< late: put in its place, the reports after it filtered again
  Discarded,  ///< older than the reorder window allows: not used
};

class ShipTracker {
 public:
  explicit ShipTracker(const TrackerParams& params = {});
  ~ShipTracker();
  ShipTracker(ShipTracker&&) noexcept;
  ShipTracker& operator=(ShipTracker&&) noexcept;

  /// Filters one report at its time of validity, in whatever order the reports come.
  ReportUse add(const ShipReport& report);
  /// Drops the tracks whose newest report was measured more than track_drop_time before t;
  /// returns their ships, ascending.
  std::vector<std::size_t> dropStale(double t);
  /// The track of `ship` predicted to t (from its newest report on), or nullopt without one.
  std::optional<TrackEstimate> predict(std::size_t ship, double t) const;
  bool hasTrack(std::size_t ship) const;
  /// The ships with a track, ascending.
  std::vector<std::size_t> ships() const;
  const TrackerParams& params() const { return params_; }

 private:
  struct Impl;
  TrackerParams params_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace usvplan
