// The 3-DOF model (eq. 3): parameters, low-level controllers, RK4 and closed forms.
// Equations and sources: include/usvplan/vessel/three_dof.hpp and docs/simulation.md.
#include "usvplan/vessel/three_dof.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "usvplan/core/error.hpp"

namespace usvplan {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

ThreeDofParams viknes830() { return ThreeDofParams{}; }  // the struct's defaults are Loe (2008)

/// Same hull, both thrust limits scaled so the straight-line top speed is 11 m/s
/// (1.1 x the paper's 10 m/s): X_u·11 + X_|u|u·11^2 = 16885 N.
ThreeDofParams viknes830Fast() {
  ThreeDofParams p = viknes830();
  p.preset = "viknes830-fast";
  const double top = 11.0;
  const double fx = p.damp_u * top + p.damp_uu * top * top;
  p.fx_min *= fx / p.fx_max;  // keep the published astern/ahead ratio (1/2)
  p.fx_max = fx;
  return p;
}

/// Solves d1·x + d2·|x|·x = b for x (monotone, odd).
double invertDamping(double d1, double d2, double b) {
  if (b == 0.0) return 0.0;
  if (d2 <= 0.0) return d1 > 0.0 ? b / d1 : kInf;
  const double x = (-d1 + std::sqrt(d1 * d1 + 4.0 * d2 * std::abs(b))) / (2.0 * d2);
  return std::copysign(x, b);
}

/// The real root of c3·x^3 + c1·x = q with c1, c3 >= 0 (Cardano; monotone cubic).
double solveMonotoneCubic(double c3, double c1, double q) {
  if (c3 <= 0.0) return c1 > 0.0 ? q / c1 : kInf;
  const double p = c1 / c3, qq = -q / c3;  // x^3 + p x + qq = 0
  const double disc = std::sqrt(qq * qq / 4.0 + p * p * p / 27.0);
  return std::cbrt(-qq / 2.0 + disc) + std::cbrt(-qq / 2.0 - disc);
}

/// Integrals over [0, u0] of 1/q(u) and u/q(u), q(u) = a·u^2 + b·u + c, a, b >= 0, c > 0.
struct QuadIntegrals {
  double inv, lin;
};
QuadIntegrals quadraticIntegrals(double a, double b, double c, double u0) {
  const auto q = [&](double u) { return (a * u + b) * u + c; };
  QuadIntegrals out{};
  if (a == 0.0) {
    if (b == 0.0) return {u0 / c, u0 * u0 / (2.0 * c)};
    out.inv = std::log(q(u0) / c) / b;
    out.lin = u0 / b - c / (b * b) * std::log(q(u0) / c);
    return out;
  }
  const double delta = b * b - 4.0 * a * c;
  if (delta < 0.0) {
    const double s = std::sqrt(-delta);
    out.inv = 2.0 / s * (std::atan((2.0 * a * u0 + b) / s) - std::atan(b / s));
  } else if (delta > 0.0) {
    const double s = std::sqrt(delta);
    out.inv = std::log(((2.0 * a * u0 + b - s) * (b + s)) / ((2.0 * a * u0 + b + s) * (b - s))) / s;
  } else {
    out.inv = 2.0 / b - 2.0 / (2.0 * a * u0 + b);
  }
  out.lin = std::log(q(u0) / c) / (2.0 * a) - b / (2.0 * a) * out.inv;
  return out;
}

struct Vec6 {
  double x, y, psi, u, v, r;
  Vec6 operator+(const Vec6& o) const { return {x + o.x, y + o.y, psi + o.psi, u + o.u, v + o.v, r + o.r}; }
  Vec6 operator*(double k) const { return {x * k, y * k, psi * k, u * k, v * k, r * k}; }
};

}  // namespace

std::vector<std::string> threeDofPresetNames() { return {"viknes830", "viknes830-fast", "telemetron"}; }

ThreeDofParams threeDofPreset(const std::string& name) {
  if (name == "viknes830") return viknes830();
  // "telemetron" is scenario.hpp's default spelling; we have no M/C/D parameter set for
  // Telemetron itself, so it names the Viknes hull with Telemetron-class speed.
  if (name == "viknes830-fast" || name == "telemetron") return viknes830Fast();
  std::string known;
  for (const auto& n : threeDofPresetNames()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("", "vessel.model.preset", "unknown 3-DOF preset '" + name + "' (known: " + known + ")");
}

ThreeDofModel::ThreeDofModel(ThreeDofParams params, const VesselSpec& spec)
    : p_(std::move(params)),
      spec_(spec),
      m11_(p_.mass + p_.added_surge),
      m22_(p_.mass + p_.added_sway),
      m33_(p_.inertia + p_.added_yaw) {
  if (!(m11_ > 0 && m22_ > 0 && m33_ > 0 && p_.internal_dt > 0 && p_.rudder_arm > 0 && p_.fx_max > 0))
    throw InputError("", "vessel.model", "3-DOF parameters must give positive inertia, step, rudder arm and thrust");
}

double ThreeDofModel::kineticEnergy(const VesselState& s) const {
  return 0.5 * (m11_ * s.u * s.u + m22_ * s.v * s.v + m33_ * s.r * s.r);
}

namespace {
struct ControlOutput {
  BodyForces tau;
  bool surge_saturated_high, surge_saturated_low, yaw_saturated_high, yaw_saturated_low;
};
}  // namespace

struct ThreeDofModel::Deriv {
  const ThreeDofModel& m;
  BodyForces tau;
  Vec2 c;
  Vec6 operator()(const Vec6& s) const {
    const ThreeDofParams& p = m.p_;
    const double cs = std::cos(s.psi), sn = std::sin(s.psi);
    Vec6 d{};
    d.x = cs * s.u - sn * s.v + c.x;
    d.y = sn * s.u + cs * s.v + c.y;
    d.psi = s.r;
    d.u = (tau.x + m.m22_ * s.v * s.r - p.damp_u * s.u - p.damp_uu * std::abs(s.u) * s.u) / m.m11_;
    d.v = (tau.y - m.m11_ * s.u * s.r - p.damp_v * s.v - p.damp_vv * std::abs(s.v) * s.v) / m.m22_;
    d.r = (tau.n - (m.m22_ - m.m11_) * s.u * s.v - p.damp_r * s.r - p.damp_rrr * s.r * s.r * s.r) / m.m33_;
    return d;
  }
};

namespace {
Vec6 toVec(const VesselState& s) { return {s.position.x, s.position.y, s.heading, s.u, s.v, s.r}; }
void fromVec(const Vec6& v, VesselState& s) {
  s.position = {v.x, v.y};
  s.heading = v.psi;
  s.u = v.u;
  s.v = v.v;
  s.r = v.r;
}
}  // namespace

VesselState ThreeDofModel::stepForces(const VesselState& s, const BodyForces& tau, Vec2 current, double dt) const {
  VesselState out = s;
  const Deriv f{*this, tau, current};
  Vec6 y = toVec(s);
  for (double left = dt; left > 1e-12;) {
    const double h = std::min(p_.internal_dt, left);
    const Vec6 k1 = f(y), k2 = f(y + k1 * (h / 2)), k3 = f(y + k2 * (h / 2)), k4 = f(y + k3 * h);
    y = y + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
    left -= h;
  }
  fromVec(y, out);
  out.heading = wrapAngle(out.heading);
  return out;
}

namespace {
ControlOutput controlDetailed(const ThreeDofParams& p, double m11, double m22, double m33, const VesselState& s,
                              double u_cmd, double r_cmd) {
  ControlOutput out{};
  // Surge: feed-forward of damping at the commanded speed and of the Coriolis term, plus PI.
  const double eu = u_cmd - s.u;
  const double fx_raw = p.damp_u * u_cmd + p.damp_uu * std::abs(u_cmd) * u_cmd - m22 * s.v * s.r +
                        m11 * (p.surge_kp * eu + p.surge_ki * s.surge_integral);
  out.tau.x = std::clamp(fx_raw, p.fx_min, p.fx_max);
  out.surge_saturated_high = fx_raw > p.fx_max;
  out.surge_saturated_low = fx_raw < p.fx_min;
  // Yaw: the wanted moment, then the rudder force that gives it (N = -arm·Fy).
  const double er = r_cmd - s.r;
  const double n_raw = p.damp_r * r_cmd + p.damp_rrr * r_cmd * r_cmd * r_cmd + (m22 - m11) * s.u * s.v +
                       m33 * (p.yaw_kp * er + p.yaw_ki * s.yaw_integral);
  const double n_max = p.rudder_arm * p.fy_max;
  const double n = std::clamp(n_raw, -n_max, n_max);
  out.yaw_saturated_high = n_raw > n_max;
  out.yaw_saturated_low = n_raw < -n_max;
  out.tau.y = -n / p.rudder_arm;
  out.tau.n = n;
  return out;
}
}  // namespace

BodyForces ThreeDofModel::control(const VesselState& s, const VesselCommand& cmd) const {
  const double u_cmd = std::clamp(cmd.u, 0.0, spec_.speed);
  const double r_cmd = std::clamp(cmd.r, -spec_.max_yaw_rate, spec_.max_yaw_rate);
  return controlDetailed(p_, m11_, m22_, m33_, s, u_cmd, r_cmd).tau;
}

VesselState ThreeDofModel::step(const VesselState& s, const VesselCommand& cmd, Vec2 current, double dt) const {
  const double u_cmd = std::clamp(cmd.u, 0.0, spec_.speed);
  const double r_cmd = std::clamp(cmd.r, -spec_.max_yaw_rate, spec_.max_yaw_rate);
  VesselState x = s;
  for (double left = dt; left > 1e-12;) {
    const double h = std::min(p_.internal_dt, left);
    // The controllers run at the internal rate: forces held over one RK4 step (zero-order hold).
    const ControlOutput c = controlDetailed(p_, m11_, m22_, m33_, x, u_cmd, r_cmd);
    const double eu = u_cmd - x.u, er = r_cmd - x.r;
    const double si = x.surge_integral, yi = x.yaw_integral;
    x = stepForces(x, c.tau, current, h);
    // Conditional integration: do not wind up further into a saturated actuator.
    x.surge_integral = si + ((c.surge_saturated_high && eu > 0) || (c.surge_saturated_low && eu < 0) ? 0.0 : eu * h);
    x.yaw_integral = yi + ((c.yaw_saturated_high && er > 0) || (c.yaw_saturated_low && er < 0) ? 0.0 : er * h);
    left -= h;
  }
  return x;
}

std::unique_ptr<VesselModel> ThreeDofModel::withIntegrationStep(double max_step) const {
  if (!(max_step > p_.internal_dt)) return nullptr;
  ThreeDofParams p = p_;
  p.internal_dt = max_step;
  return std::make_unique<ThreeDofModel>(p, spec_);
}

double ThreeDofModel::topSpeed() const { return invertDamping(p_.damp_u, p_.damp_uu, p_.fx_max); }

double ThreeDofModel::maxYawRate() const {
  return solveMonotoneCubic(p_.damp_rrr, p_.damp_r, p_.rudder_arm * p_.fy_max);
}

SteadyTurn ThreeDofModel::steadyTurn(double u_cmd, double r_cmd) const {
  const double rmax = maxYawRate();
  SteadyTurn st;
  st.r = std::clamp(r_cmd, -rmax, rmax);
  // For a given surge u: yaw balance gives the rudder force, sway balance the drift v
  // (fixed point through the Munk term (m22 - m11)·u·v, which is 0 without added mass).
  const auto solve = [&](double u, double& v, double& fy) {
    v = 0.0;
    for (int i = 0; i < 60; ++i) {
      const double n = p_.damp_r * st.r + p_.damp_rrr * st.r * st.r * st.r + (m22_ - m11_) * u * v;
      fy = std::clamp(-n / p_.rudder_arm, -p_.fy_max, p_.fy_max);
      const double vn = invertDamping(p_.damp_v, p_.damp_vv, fy - m11_ * u * st.r);
      if (std::abs(vn - v) < 1e-13) {
        v = vn;
        break;
      }
      v = vn;
    }
    return p_.damp_u * u + p_.damp_uu * std::abs(u) * u - m22_ * v * st.r;  // thrust needed
  };
  double v = 0, fy = 0;
  double u = std::max(0.0, u_cmd);
  double fx = solve(u, v, fy);
  if (fx > p_.fx_max) {  // the turn costs more thrust than there is: u settles lower (bisection)
    double lo = 0.0, hi = u;
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      (solve(mid, v, fy) > p_.fx_max ? hi : lo) = mid;
    }
    u = lo;
    fx = solve(u, v, fy);
    st.thrust_limited = true;
  }
  st.u = u;
  st.v = v;
  st.fx = fx;
  st.fy = fy;
  st.radius = st.r != 0.0 ? std::hypot(u, v) / std::abs(st.r) : kInf;
  return st;
}

double ThreeDofModel::coastingDistance(double u0, double u_end) const {
  if (u_end >= u0) return 0.0;
  if (p_.damp_uu > 0.0)
    return m11_ / p_.damp_uu * std::log((p_.damp_u + p_.damp_uu * u0) / (p_.damp_u + p_.damp_uu * u_end));
  return p_.damp_u > 0.0 ? m11_ * (u0 - u_end) / p_.damp_u : kInf;
}

double ThreeDofModel::crashStopDistance(double u0) const {
  if (!(p_.fx_min < 0.0)) return kInf;
  return m11_ * quadraticIntegrals(p_.damp_uu, p_.damp_u, -p_.fx_min, u0).lin;
}

double ThreeDofModel::crashStopTime(double u0) const {
  if (!(p_.fx_min < 0.0)) return kInf;
  return m11_ * quadraticIntegrals(p_.damp_uu, p_.damp_u, -p_.fx_min, u0).inv;
}

namespace {

/// Open-loop run under `tau` until `done(state)` or t_max; returns the state and the time,
/// interpolating distance and time linearly within the last internal step.
struct OpenLoopEnd {
  VesselState state;
  double t{0}, distance{0};
};
template <class Done, class Level>
OpenLoopEnd runOpenLoop(const ThreeDofModel& m, VesselState s, const BodyForces& tau, double t_max, Done done,
                        Level level) {
  const double h = m.params().internal_dt;
  double t = 0.0, dist = 0.0;
  while (t < t_max) {
    const VesselState n = m.stepForces(s, tau, {}, h);
    const double step = distance(s.position, n.position);
    if (done(n)) {  // the crossing lies inside this step: interpolate on the monitored level
      const double a = level(s), b = level(n);
      const double f = a != b ? std::clamp(a / (a - b), 0.0, 1.0) : 1.0;
      return {n, t + f * h, dist + f * step};
    }
    s = n;
    t += h;
    dist += step;
  }
  return {s, t, dist};
}

}  // namespace

std::vector<ManoeuvreTrial> ThreeDofModel::manoeuvreTrials(double speed) const {
  std::vector<ManoeuvreTrial> out;
  const double u0 = std::clamp(speed, 0.0, std::min(spec_.speed, topSpeed()));

  {  // top speed: full ahead from rest for 120 s (surge time constant ~1.3 s)
    VesselState s;
    for (int i = 0; i < 12000; ++i) s = stepForces(s, {p_.fx_max, 0, 0}, {}, p_.internal_dt);
    out.push_back(
        {"top speed", s.u, topSpeed(), "m/s",
         fmt::format("full ahead (Fx = {:.0f} N) for 120 s; closed form X_u u + X_|u|u u^2 = Fx", p_.fx_max)});
  }
  {  // largest steady yaw rate: full rudder from rest for 120 s
    VesselState s;
    const BodyForces tau{0.0, -p_.fy_max, p_.rudder_arm * p_.fy_max};
    for (int i = 0; i < 12000; ++i) s = stepForces(s, tau, {}, p_.internal_dt);
    out.push_back({"max yaw rate", s.r, maxYawRate(), "rad/s",
                   fmt::format("full rudder (Fy = {:.0f} N at {:.1f} m) for 120 s; closed form N_r r + N_rrr r^3 = "
                               "arm Fy (Cardano)",
                               p_.fy_max, p_.rudder_arm)});
  }
  if (u0 > 0.0) {
    const double r = std::min(spec_.max_yaw_rate, 0.9 * maxYawRate());
    const SteadyTurn st = steadyTurn(u0, r);
    out.push_back({"turning diameter", simulatedTurningDiameter(*this, u0, r), 2.0 * st.radius, "m",
                   fmt::format("controllers hold u = {:.3g} m/s, r = {:.3g} rad/s; settles at u = {:.3g}, v = {:.3g} "
                               "m/s{}; closed form 2 sqrt(u^2 + v^2)/|r| from the steady balance",
                               u0, r, st.u, st.v, st.thrust_limited ? " (thrust-limited)" : "")});

    VesselState s;
    s.u = u0;
    const auto u_level = [](const VesselState& x) { return x.u; };
    const OpenLoopEnd stop = runOpenLoop(
        *this, s, {p_.fx_min, 0, 0}, 600.0, [](const VesselState& x) { return x.u <= 0.0; }, u_level);
    out.push_back({"crash-stop distance", stop.distance, crashStopDistance(u0), "m",
                   fmt::format("full astern (Fx = {:.0f} N) from {:.3g} m/s to rest; closed form m11 * integral of "
                               "u du / (X_|u|u u^2 + X_u u + |Fx|)",
                               p_.fx_min, u0)});
    out.push_back(
        {"crash-stop time", stop.t, crashStopTime(u0), "s", "the same run; closed form m11 * integral of du / (...)"});

    const double u_end = 0.1;
    if (u0 > u_end) {
      const OpenLoopEnd coast = runOpenLoop(
          *this, s, {0, 0, 0}, 3600.0, [u_end](const VesselState& x) { return x.u <= u_end; },
          [u_end](const VesselState& x) { return x.u - u_end; });
      out.push_back({"coasting distance", coast.distance, coastingDistance(u0, u_end), "m",
                     fmt::format("no thrust from {:.3g} m/s to {:.3g} m/s; closed form (m11/X_|u|u) ln((X_u + "
                                 "X_|u|u u0)/(X_u + X_|u|u u1))",
                                 u0, u_end)});
    }
  }
  return out;
}

}  // namespace usvplan
