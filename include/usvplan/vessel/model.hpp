#pragma once
// Vessel models behind one interface. State: position, heading, surge u, sway v, yaw rate r.
// A model takes a command (surge speed u_cmd, yaw rate r_cmd) and the water velocity, and
// advances by dt. Velocity over ground = body velocity rotated by the heading + current.
#include <memory>

#include "usvplan/core/vec2.hpp"
#include "usvplan/scenario/scenario.hpp"

namespace usvplan {

struct VesselState {
  Vec2 position;
  double heading{0};  ///< rad, counter-clockwise from east
  double u{0};        ///< surge speed through the water, m/s
  double v{0};        ///< sway speed through the water, m/s (0 in the kinematic model)
  double r{0};        ///< yaw rate, rad/s (counter-clockwise positive: r < 0 turns to starboard)
};

struct VesselCommand {
  double u{0};  ///< wanted surge speed, m/s
  double r{0};  ///< wanted yaw rate, rad/s
};

class VesselModel {
 public:
  virtual ~VesselModel() = default;
  virtual std::string name() const = 0;
  /// Advances `s` by dt seconds under command `cmd` in water moving at `current`.
  virtual VesselState step(const VesselState& s, const VesselCommand& cmd, Vec2 current, double dt) const = 0;
  /// Velocity over ground of state s in current c.
  static Vec2 groundVelocity(const VesselState& s, Vec2 current) {
    return Vec2{s.u, s.v}.rotated(s.heading) + current;
  }
};

/// The kinematic model: u and r follow the command within the vessel's acceleration and
/// rate limits (first-order, rate-limited), no sway.
std::unique_ptr<VesselModel> makeKinematicModel(const VesselSpec& spec);
/// The model the scenario asks for (vessel.model), kinematic by default.
std::unique_ptr<VesselModel> makeVesselModel(const VesselSpec& spec);

}  // namespace usvplan
