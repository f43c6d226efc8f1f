#pragma once
// The 3-DOF surge–sway–yaw model of the paper's eq. 3 (Fossen 2011, "Handbook of Marine Craft
// Hydrodynamics and Motion Control", ch. 6–7 and 10.3):
//
//   eta_dot = J(psi)·nu_r + [V_c; 0]
//   M·nu_r_dot + C(nu_r)·nu_r + D(nu_r)·nu_r = tau
//
// with nu_r = nu - nu_c the velocity relative to the water (the state's u, v, r), V_c the
// current over ground held constant over a step (Fossen's Property 10.1: for an irrotational,
// constant current the rigid-body Coriolis term may be written in nu_r, so the current enters
// only through the relative velocity and the kinematics). M = diag(m - X_udot, m - Y_vdot,
// I_z - N_rdot), C(nu_r)·nu_r = [-m22·v·r, m11·u·r, (m22 - m11)·u·v] and
// D(nu_r)·nu_r = [X_u·u + X_|u|u·|u|u, Y_v·v + Y_|v|v·|v|v, N_r·r + N_rrr·r^3] (magnitudes).
// Actuators: a thrust Fx in [fx_min, fx_max] and a rudder side force |Fy| <= fy_max acting
// rudder_arm behind the centre of gravity, so tau = [Fx, Fy, -rudder_arm·Fy]: to turn to port
// the rudder pushes the stern to starboard (the sway it causes is part of the model).
//
// Parameters (preset "viknes830"): the Viknes 830, an 8.3 m NTNU research USV, after
// Ø. A. G. Loe, "Collision Avoidance for Unmanned Surface Vehicles", MSc thesis, NTNU 2008,
// as carried in NTNU's collision-avoidance simulators:
//   m = 3980 kg, I_z = 19703 kg m^2, added mass 0,
//   X_u = 50, X_|u|u = 135 (N per m/s, N per (m/s)^2), Y_v = 200, Y_|v|v = 2000,
//   N_r = 3224 (N m s), N_rrr = 3224 (N m s^3), Y_r = N_v = 0,
//   Fx in [-6550, 13100] N, |Fy| <= 645 N, rudder arm 4 m.
// With these the straight-line top speed is 9.67 m/s, just short of the paper's 10 m/s, so the
// preset "viknes830-fast" (the default; "telemetron", the default spelling in scenario.hpp, is an
// alias for it) scales both thrust limits by the same factor so that the top speed is 11 m/s:
// Fx in [-8442.5, 16885] N, everything else as published. That is our change, not the source's.
// Low-level controllers (ours, not the source's): PI on surge speed and PI on yaw rate, each
// with model feed-forward of damping and Coriolis terms and conditional-integration
// anti-windup; they turn a (u, r) command into (Fx, Fy). RK4 with a fixed internal step.
#include <string>
#include <vector>

#include "usvplan/vessel/model.hpp"

namespace usvplan {

struct ThreeDofParams {
  std::string preset{"viknes830"};
  double mass{3980};       ///< m, kg
  double inertia{19703};   ///< I_z, kg m^2
  double added_surge{0};   ///< -X_udot, kg
  double added_sway{0};    ///< -Y_vdot, kg
  double added_yaw{0};     ///< -N_rdot, kg m^2
  double damp_u{50};       ///< X_u, N s/m (magnitude)
  double damp_uu{135};     ///< X_|u|u, N s^2/m^2
  double damp_v{200};      ///< Y_v, N s/m
  double damp_vv{2000};    ///< Y_|v|v, N s^2/m^2
  double damp_r{3224};     ///< N_r, N m s
  double damp_rrr{3224};   ///< N_rrr, N m s^3
  double fx_max{13100};    ///< N, full ahead
  double fx_min{-6550};    ///< N, full astern
  double fy_max{645};      ///< N, rudder side force limit
  double rudder_arm{4.0};  ///< m, rudder behind the centre of gravity
  // Low-level controllers (per-unit-inertia gains: tau = M·(kp·e + ki·∫e) + feed-forward).
  double surge_kp{1.0};      ///< 1/s
  double surge_ki{0.2};      ///< 1/s^2
  double yaw_kp{2.0};        ///< 1/s
  double yaw_ki{1.0};        ///< 1/s^2
  double internal_dt{0.01};  ///< s, fixed RK4 step
};

/// Preset names: viknes830, viknes830-fast, telemetron (alias of viknes830-fast).
std::vector<std::string> threeDofPresetNames();
/// Throws InputError naming the unknown preset and the known ones.
ThreeDofParams threeDofPreset(const std::string& name);

/// Body-frame forces: surge force X, sway force Y (N) and yaw moment N (N m).
struct BodyForces {
  double x{0}, y{0}, n{0};
};

/// The steady turn the model settles into for a command (u, r): what the controllers hold,
/// solved algebraically from the model's equations (no simulation).
struct SteadyTurn {
  double u{0}, v{0}, r{0};     ///< settled relative velocities
  double fx{0}, fy{0};         ///< actuator forces that hold them
  double radius{0};            ///< m, sqrt(u^2 + v^2)/|r| (infinite for r = 0)
  bool thrust_limited{false};  ///< fx_max reached: u settles below the command
};

class ThreeDofModel final : public VesselModel {
 public:
  ThreeDofModel(ThreeDofParams params, const VesselSpec& spec);
  std::string name() const override { return "3dof"; }
  VesselState step(const VesselState& s, const VesselCommand& cmd, Vec2 current, double dt) const override;
  std::vector<ManoeuvreTrial> manoeuvreTrials(double speed) const override;
  /// A copy whose RK4 step (and controller rate) is max_step instead of params().internal_dt.
  std::unique_ptr<VesselModel> withIntegrationStep(double max_step) const override;

  /// Open loop: advances under fixed body forces for dt (the controllers' memory is untouched).
  VesselState stepForces(const VesselState& s, const BodyForces& tau, Vec2 current, double dt) const;
  /// The actuator forces the low-level controllers apply now (limits included).
  BodyForces control(const VesselState& s, const VesselCommand& cmd) const;
  /// (1/2)·nu_r^T·M·nu_r, J.
  double kineticEnergy(const VesselState& s) const;

  // --- closed forms (the figures `usvplan vessel` prints and the tests compare against) ---
  /// Straight-line top speed: X_u·u + X_|u|u·u^2 = fx_max.
  double topSpeed() const;
  /// Largest steady yaw rate the rudder can hold: N_r·r + N_rrr·r^3 = rudder_arm·fy_max.
  double maxYawRate() const;
  /// Steady state for the command (u, r), |r| <= maxYawRate().
  SteadyTurn steadyTurn(double u, double r) const;
  /// Zero thrust, straight: distance while u falls from u0 to u_end (> 0 unless X_u = 0).
  double coastingDistance(double u0, double u_end) const;
  /// Full astern (fx_min), straight: distance and time from u0 to rest.
  double crashStopDistance(double u0) const;
  double crashStopTime(double u0) const;

  const ThreeDofParams& params() const { return p_; }
  const VesselSpec& spec() const { return spec_; }

 private:
  struct Deriv;
  ThreeDofParams p_;
  VesselSpec spec_;
  double m11_, m22_, m33_;
};

}  // namespace usvplan
