// usvplan vessel [--model kinematic|3dof] [--preset NAME] [--speed U]: the vessel model's
// manoeuvring figures (turning circle, stopping distance, ...), each measured by simulating
// the model and printed beside the model's own closed form, so a reader can judge both.
// The vessel is the paper's Table 3 vessel (10 m/s, 0.8 rad/s, 2 m/s^2, 1.6 rad/s^2).
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/vessel/model.hpp"
#include "usvplan/vessel/three_dof.hpp"

namespace usvplan::cli {
namespace {

struct VesselOptions {
  std::string model{"kinematic"};
  std::string preset{"viknes830-fast"};
  double speed{10.0};
};

void printParameters(const VesselModel& model, const VesselSpec& spec) {
  fmt::print("vessel model: {}\n", model.name());
  fmt::print("  speed {} m/s, max yaw rate {} rad/s, max accel {} m/s^2, max yaw accel {} rad/s^2, radius {} m\n",
             spec.speed, spec.max_yaw_rate, spec.max_accel, spec.max_yaw_accel, spec.radius);
  if (const auto* m = dynamic_cast<const ThreeDofModel*>(&model)) {
    const ThreeDofParams& p = m->params();
    fmt::print("  3-DOF preset {} (Viknes 830 after Loe 2008; see docs/simulation.md)\n", p.preset);
    fmt::print("  m {} kg, Iz {} kg m^2, X_u {}, X_|u|u {}, Y_v {}, Y_|v|v {}, N_r {}, N_rrr {}\n", p.mass, p.inertia,
               p.damp_u, p.damp_uu, p.damp_v, p.damp_vv, p.damp_r, p.damp_rrr);
    fmt::print("  Fx in [{}, {}] N, |Fy| <= {} N at {} m; RK4 step {} s\n", p.fx_min, p.fx_max, p.fy_max, p.rudder_arm,
               p.internal_dt);
  }
}

int run(const VesselOptions& o) {
  VesselSpec spec;  // Table 3
  spec.model.preset = o.preset;
  if (!(std::isfinite(o.speed) && o.speed > 0.0))
    throw InputError("", "--speed", fmt::format("must be a positive speed in m/s, got {}", o.speed));
  if (o.speed > spec.speed)
    throw InputError("", "--speed", fmt::format("{} m/s is above the vessel's speed {} m/s", o.speed, spec.speed));
  const auto model = makeVesselModel(o.model, spec);
  printParameters(*model, spec);
  fmt::print("manoeuvres from straight running at {} m/s (simulated | closed form):\n", o.speed);
  for (const ManoeuvreTrial& t : model->manoeuvreTrials(o.speed)) {
    const double rel = t.closed_form != 0.0 ? 100.0 * (t.simulated - t.closed_form) / std::abs(t.closed_form) : 0.0;
    fmt::print("  {:<20} {:>11.4f} {:<5} | {:>11.4f} {:<5} ({:+.3f}%)\n", t.name, t.simulated, t.unit, t.closed_form,
               t.unit, rel);
    fmt::print("  {:<20} {}\n", "", t.how);
  }
  return 0;
}

}  // namespace

Runner registerVessel(CLI::App& app) {
  auto opts = std::make_shared<VesselOptions>();
  CLI::App* sub = app.add_subcommand("vessel", "Turning circle and stopping distance of a vessel model");
  sub->add_option("--model", opts->model, "kinematic or 3dof")->capture_default_str();
  sub->add_option("--preset", opts->preset, "3-DOF parameter set: viknes830, viknes830-fast")->capture_default_str();
  sub->add_option("--speed", opts->speed, "m/s, the approach speed of the manoeuvres")->capture_default_str();
  return [opts] { return run(*opts); };
}

}  // namespace usvplan::cli
