#pragma once
// Vessel models behind one interface. State: position, heading, surge u, sway v, yaw rate r.
// A model takes a command (surge speed u_cmd, yaw rate r_cmd) and the water velocity, and
// advances by dt. Velocity over ground = body velocity rotated by the heading + current.
// See docs/simulation.md for both models and their parameters.
#include <memory>
#include <string>
#include <vector>

#include "usvplan/core/vec2.hpp"
#include "usvplan/vessel/spec.hpp"

namespace usvplan {

struct VesselState {
  Vec2 position;
  double heading{0};  ///< rad, counter-clockwise from east
  double u{0};        ///< surge speed through the water, m/s
  double v{0};        ///< sway speed through the water, m/s (0 in the kinematic model)
  double r{0};        ///< yaw rate, rad/s (counter-clockwise positive: r < 0 turns to starboard)
  // Memory of the 3-DOF model's low-level PI controllers (0 and unused in the kinematic model).
  // It lives in the state, not in the model, so that a model stays const and a local planner
  // can roll copies of the state forward without disturbing the real vessel.
  double surge_integral{0};  ///< integral of the surge-speed error, m
  double yaw_integral{0};    ///< integral of the yaw-rate error, rad
};

struct VesselCommand {
  double u{0};  ///< wanted surge speed, m/s
  double r{0};  ///< wanted yaw rate, rad/s
};

/// One manoeuvring figure (turning circle, stopping distance, ...) measured by simulating a
/// model, beside the model's own closed form for it: what `usvplan vessel` prints and the
/// tests compare.
struct ManoeuvreTrial {
  std::string name;       ///< e.g. "turning diameter"
  double simulated{0};    ///< measured on the simulated track
  double closed_form{0};  ///< the model's closed form for the same figure
  std::string unit;       ///< "m", "s", "m/s", "rad/s"
  std::string how;        ///< one line: how it was measured
};

class VesselModel {
 public:
  virtual ~VesselModel() = default;
  virtual std::string name() const = 0;
  /// Advances `s` by dt seconds under command `cmd` in water moving at `current`.
  virtual VesselState step(const VesselState& s, const VesselCommand& cmd, Vec2 current, double dt) const = 0;
  /// The manoeuvres this model can state in closed form, each also simulated, from straight
  /// running at `speed`. Default: none.
  virtual std::vector<ManoeuvreTrial> manoeuvreTrials(double /*speed*/) const { return {}; }
  /// The same model integrating with steps of at most `max_step` s, for predictions that need
  /// less accuracy than the truth (the local planner's rollouts); nullptr when this model has no
  /// step to coarsen or already steps as coarsely.
  virtual std::unique_ptr<VesselModel> withIntegrationStep(double /*max_step*/) const { return nullptr; }
  /// Velocity over ground of state s in current c.
  static Vec2 groundVelocity(const VesselState& s, Vec2 current) { return Vec2{s.u, s.v}.rotated(s.heading) + current; }
};

/// The kinematic model: u and r follow the command within the vessel's acceleration and
/// rate limits (first-order, rate-limited), no sway.
std::unique_ptr<VesselModel> makeKinematicModel(const VesselSpec& spec);
/// The model the scenario asks for (vessel.model), kinematic by default. Throws InputError
/// for an unknown 3-DOF preset.
std::unique_ptr<VesselModel> makeVesselModel(const VesselSpec& spec);
/// The model by name: "kinematic" or "3dof" (the CLI's `usvplan vessel --model`).
std::unique_ptr<VesselModel> makeVesselModel(const std::string& name, const VesselSpec& spec);

/// Simulates a turn in still water: straight running at `speed` (settled), then the command
/// (speed, yaw_rate) held until the motion is steady; returns the diameter of the settled track.
double simulatedTurningDiameter(const VesselModel& model, double speed, double yaw_rate, double dt = 0.01);
/// Simulates a stop in still water: straight running at `speed`, then the command u = 0;
/// returns the distance sailed until u <= 0 (or until `t_max` s).
double simulatedStoppingDistance(const VesselModel& model, double speed, double dt = 0.01, double t_max = 600.0);

}  // namespace usvplan
