#pragma once
// Threat ships. Every ship's motion is a timed polyline (t_i, p_i): a constant-velocity ship
// has two samples and extrapolates; a waypoint route leaves the first waypoint at t = 0, sails
// its legs at `speed` and stops at the last; an AIS track is its reports interpolated in time.
#include <string>
#include <vector>

#include "usvplan/core/vec2.hpp"

namespace usvplan {

struct ShipState {
  Vec2 position;
  Vec2 velocity;
};

class ShipTrack {
 public:
  /// Constant velocity from `start` at t = 0, for all t (also t < 0).
  static ShipTrack constantVelocity(Vec2 start, Vec2 velocity);
  /// Leaves waypoints[0] at t = 0, sails each leg at `speed`, then stays at the last waypoint.
  static ShipTrack waypoints(const std::vector<Vec2>& points, double speed);
  /// Timed samples (strictly increasing times), linear between them, held before and after.
  static ShipTrack timed(std::vector<double> times, std::vector<Vec2> points);

  ShipState at(double t) const;
  const std::vector<double>& times() const { return t_; }
  const std::vector<Vec2>& points() const { return p_; }
  bool extrapolates() const { return extrapolate_; }

 private:
  std::vector<double> t_;
  std::vector<Vec2> p_;
  bool extrapolate_{false};
};

/// The AIS transponder class (ITU-R M.1371-5): A (SOLAS ships) or B "CS" (smaller craft).
enum class AisClass { A, B };

struct Ship {
  std::string name;
  double radius{0};
  ShipTrack track;
  /// Transmits AIS (read only when the scenario has `sensing:`); false: seen only by radar.
  bool ais{true};
  AisClass ais_class{AisClass::A};
  ShipState at(double t) const { return track.at(t); }
};

using ShipTraffic = std::vector<Ship>;

}  // namespace usvplan
