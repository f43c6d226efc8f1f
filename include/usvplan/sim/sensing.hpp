#pragma once
// Sensing as at sea (docs/simulation.md, "Sensing"; the scenario's `sensing:` block):
//   - SensorModel: from the ships' true tracks, the AIS reports and radar detections the own
//     ship receives, each with its time of validity, noise and (AIS) latency and dropout;
//   - SensedTraffic: the simulator's sense stage with sensing on: reports -> ShipTracker ->
//     the tracks' predictions for the local planner, and each track's error against the truth.
// The reports are a pure function of (sensing.seed, the ships' tracks): one random stream per
// ship and sensor, the same draws per scheduled report whether it is lost, out of radar range
// or not, so neither the simulation's seed nor the planners change them (radar range alone
// depends on where the own ship is).
#include <cstdint>
#include <string>
#include <vector>

#include "usvplan/core/rng.hpp"
#include "usvplan/local/planner.hpp"
#include "usvplan/local/ship_tracker.hpp"
#include "usvplan/scenario/scenario.hpp"
#include "usvplan/sim/sim_result.hpp"

namespace usvplan {

inline constexpr double kMetresPerSecondPerKnot = 1852.0 / 3600.0;

/// The nominal interval, s, between a ship's position reports by its class and speed over
/// ground (m/s): ITU-R M.1371-5 (02/2014), Annex 1, Table 1 (autonomous mode, not changing
/// course). Class A: 3 min at anchor or moored not moving faster than 3 kn (a ship that slow is
/// taken as at anchor: the scenario has no navigational status), 10 s to 14 kn, 6 s to 23 kn,
/// 2 s above. Class B "CS": 3 min not moving faster than 2 kn, 30 s above.
double aisReportInterval(AisClass ais_class, double speed);

/// What the sensors did for one ship.
struct ShipSensorCounts {
  long ais_scheduled{0};     ///< reports the ship's transponder sent (received or lost)
  long ais_lost{0};          ///< lost to `dropout`
  long ais_received{0};
  long radar_detections{0};  ///< detections within range
};

class SensorModel {
 public:
  /// The schedules start at t = 0 (the sensors switch on with the voyage).
  SensorModel(const SensingSpec& spec, const ShipTraffic& ships);

  /// Appends the reports received in (t of the previous call, t], sorted by (t_received,
  /// t_valid, ship, AIS first). `own` is the own ship's position at t: radar detections of this
  /// call are in range when within radar.range of it. Times are non-decreasing across calls.
  void receive(double t, Vec2 own, std::vector<ShipReport>& out);
  const std::vector<ShipSensorCounts>& counts() const { return counts_; }

 private:
  struct Ais {
    Rng rng;
    double phase{0};      ///< first report's time of validity
    double next{0};       ///< next report's time of validity
    long k{0};            ///< reports so far (a fixed interval's times are phase + k interval, exactly)
  };
  struct Radar {
    Rng rng;
    double phase{0};
    long k{0};
  };
  double nextAis(std::size_t i, const Ais& a) const;

  SensingSpec spec_;
  const ShipTraffic* ships_;
  std::vector<Ais> ais_;      ///< per ship (unused for ships with ais: false)
  std::vector<Radar> radar_;  ///< per ship, when there is a radar
  std::vector<ShipSensorCounts> counts_;
};

/// The sense stage with sensing on (Simulation::sense).
class SensedTraffic {
 public:
  SensedTraffic(const Scenario& scenario, const TrackerParams& tracker);

  /// One control cycle at t: the reports received by t into the tracker, stale tracks
  /// dropped, and `out` set to the tracks predicted to t (scenario order; ships without a
  /// track are absent). `truth` (the ships' true states at t, scenario order) only scores the
  /// tracks; `events` gets a line when a track starts or is dropped.
  void sense(double t, Vec2 own, const std::vector<ShipState>& truth, std::vector<ObservedShip>& out,
             std::vector<SimEvent>& events);
  /// The settings, the counts and the tracking errors so far.
  SensingSummary summary() const;
  const ShipTracker& tracker() const { return tracker_; }

 private:
  struct Score {
    long steps{0}, late{0}, discarded{0}, drops{0};
    double sum_sq_position{0}, sum_sq_velocity{0}, max_position{0};
  };
  const Scenario& sc_;
  SensorModel sensors_;
  ShipTracker tracker_;
  std::vector<ShipReport> inbox_;
  std::vector<Score> score_;
  long cycles_{0};
};

}  // namespace usvplan
