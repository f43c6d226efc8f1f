// The kinematic model: surge speed u and yaw rate r follow the command, rate-limited by the
// vessel's max_accel and max_yaw_accel; the command is clamped to u in [0, speed] and
// |r| <= max_yaw_rate; no sway. Within a step u(t) and r(t) are piecewise linear (they ramp
// until they meet the command, then hold), so the heading is an exact piecewise quadratic and
// the position integral of u(t)·(cos psi(t), sin psi(t)) is taken per piece: in closed form
// (a circular arc) where u and r are constant, by 8-point Gauss–Legendre elsewhere (error far
// below 1e-9 m for control steps up to 1 s). The current is held over the step.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "usvplan/vessel/model.hpp"

namespace usvplan {
namespace {

/// sin(x)/x, accurate near 0.
double sinc(double x) { return std::abs(x) < 1e-4 ? 1.0 - x * x / 6.0 : std::sin(x) / x; }

/// Displacement through the water over a piece of duration h that starts with surge u0,
/// heading psi0, yaw rate r0 and has constant accelerations a (surge) and alpha (yaw).
Vec2 pieceDisplacement(double u0, double psi0, double r0, double a, double alpha, double h) {
  if (h <= 0.0) return {};
  if (a == 0.0 && alpha == 0.0) {  // circular arc, exact: chord u·h·sinc(r·h/2) along the mean heading
    const double half = 0.5 * r0 * h;
    return Vec2::polar(u0 * h * sinc(half), psi0 + half);
  }
  static constexpr std::array<double, 8> x = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                                              -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                                              0.7966664774136267,  0.9602898564975363};
  static constexpr std::array<double, 8> w = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                                              0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                                              0.2223810344533745, 0.1012285362903763};
  Vec2 d;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double t = 0.5 * h * (x[i] + 1.0);
    d += Vec2::polar(u0 + a * t, psi0 + r0 * t + 0.5 * alpha * t * t) * w[i];
  }
  return d * (0.5 * h);
}

/// Time for `from` to reach `to` at `rate` (infinite when the rate is 0).
double rampTime(double from, double to, double rate) {
  if (from == to) return 0.0;
  return rate > 0.0 ? std::abs(to - from) / rate : std::numeric_limits<double>::infinity();
}

class KinematicModel final : public VesselModel {
 public:
  explicit KinematicModel(const VesselSpec& spec) : spec_(spec) {}
  std::string name() const override { return "kinematic"; }

  VesselState step(const VesselState& s, const VesselCommand& cmd, Vec2 current, double dt) const override {
    if (!(dt > 0.0)) return s;
    const double u_cmd = std::clamp(cmd.u, 0.0, spec_.speed);
    const double r_cmd = std::clamp(cmd.r, -spec_.max_yaw_rate, spec_.max_yaw_rate);
    const double tu = std::min(rampTime(s.u, u_cmd, spec_.max_accel), dt);
    const double tr = std::min(rampTime(s.r, r_cmd, spec_.max_yaw_accel), dt);
    const double a = s.u == u_cmd ? 0.0 : std::copysign(spec_.max_accel, u_cmd - s.u);
    const double alpha = s.r == r_cmd ? 0.0 : std::copysign(spec_.max_yaw_accel, r_cmd - s.r);

    // Pieces between the breakpoints 0 <= min(tu, tr) <= max(tu, tr) <= dt.
    const std::array<double, 4> cuts = {0.0, std::min(tu, tr), std::max(tu, tr), dt};
    VesselState out = s;
    out.v = 0.0;
    Vec2 water;
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
      const double t0 = cuts[i], h = cuts[i + 1] - cuts[i];
      if (h <= 0.0) continue;
      const double pa = t0 < tu ? a : 0.0, palpha = t0 < tr ? alpha : 0.0;
      water += pieceDisplacement(out.u, out.heading, out.r, pa, palpha, h);
      out.heading += out.r * h + 0.5 * palpha * h * h;
      out.u += pa * h;
      out.r += palpha * h;
    }
    // Land exactly on the command when the ramp ended inside the step (no rounding residue).
    if (tu < dt) out.u = u_cmd;
    if (tr < dt) out.r = r_cmd;
    out.heading = wrapAngle(out.heading);
    out.position = s.position + water + current * dt;
    return out;
  }

  std::vector<ManoeuvreTrial> manoeuvreTrials(double speed) const override {
    const double u = std::clamp(speed, 0.0, spec_.speed), r = spec_.max_yaw_rate;
    std::vector<ManoeuvreTrial> out;
    if (r > 0.0 && u > 0.0)
      out.push_back({"turning diameter", simulatedTurningDiameter(*this, u, r), 2.0 * u / r, "m",
                     fmt::format("steady turn at u = {:.3g} m/s, r = {:.3g} rad/s; closed form 2u/r", u, r)});
    if (spec_.max_accel > 0.0 && u > 0.0) {
      out.push_back({"stopping distance", simulatedStoppingDistance(*this, u), u * u / (2.0 * spec_.max_accel), "m",
                     fmt::format("command u = 0 from {:.3g} m/s, decelerating at max_accel = {:.3g} m/s^2; closed form "
                                 "u^2/(2 a)",
                                 u, spec_.max_accel)});
    }
    return out;
  }

 private:
  VesselSpec spec_;
};

}  // namespace

std::unique_ptr<VesselModel> makeKinematicModel(const VesselSpec& spec) {
  return std::make_unique<KinematicModel>(spec);
}

}  // namespace usvplan
