// Vessel models: the kinematic model's exact, rate-limited integration and the 3-DOF model
// (eq. 3) against its own closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "usvplan/core/error.hpp"
#include "usvplan/vessel/model.hpp"
#include "usvplan/vessel/three_dof.hpp"

using namespace usvplan;

namespace {
VesselSpec paperSpec() { return VesselSpec{}; }  // Table 3: 10 m/s, 0.8 rad/s, 2 m/s^2, 1.6 rad/s^2
}  // namespace

TEST(VesselKinematic, SteadyTurnIsAnExactCircle) {
  const auto m = makeKinematicModel(paperSpec());
  VesselState s;
  s.u = 8.0;
  s.r = 0.4;
  s.heading = 0.3;
  // Centre of the circle: radius u/r = 20 m to port of the bow.
  const Vec2 centre = s.position + Vec2::polar(20.0, s.heading + kPi / 2);
  for (int i = 0; i < 1000; ++i) s = m->step(s, {8.0, 0.4}, {}, 0.1);  // 100 s, several laps
  EXPECT_NEAR(distance(s.position, centre), 20.0, 1e-9);
  EXPECT_NEAR(angleDiff(s.heading, wrapAngle(0.3 + 0.4 * 100.0)), 0.0, 1e-9);
}

TEST(VesselKinematic, OneLongStepEqualsManyShortOnes) {
  // The integration is exact per step, so the step size does not matter (no Euler drift).
  const auto m = makeKinematicModel(paperSpec());
  VesselState a, b;
  a.u = b.u = 2.0;
  const VesselCommand cmd{9.0, -0.7};     // ramps in u and r, then a steady arc
  a = m->step(a, cmd, {0.3, -0.2}, 4.0);  // u ramps for 3.5 s, r for 0.44 s
  for (int i = 0; i < 400; ++i) b = m->step(b, cmd, {0.3, -0.2}, 0.01);
  EXPECT_NEAR(a.position.x, b.position.x, 1e-9);
  EXPECT_NEAR(a.position.y, b.position.y, 1e-9);
  EXPECT_NEAR(angleDiff(a.heading, b.heading), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(a.u, 9.0);
  EXPECT_DOUBLE_EQ(a.r, -0.7);
}

TEST(VesselKinematic, RateLimitsAndCommandClamps) {
  const VesselSpec spec = paperSpec();
  const auto m = makeKinematicModel(spec);
  VesselState s;
  s = m->step(s, {50.0, 5.0}, {}, 0.1);
  EXPECT_NEAR(s.u, spec.max_accel * 0.1, 1e-15);
  EXPECT_NEAR(s.r, spec.max_yaw_accel * 0.1, 1e-15);
  for (int i = 0; i < 100; ++i) s = m->step(s, {50.0, 5.0}, {}, 0.1);
  EXPECT_DOUBLE_EQ(s.u, spec.speed);         // clamped to vessel.speed
  EXPECT_DOUBLE_EQ(s.r, spec.max_yaw_rate);  // clamped to max_yaw_rate
  for (int i = 0; i < 100; ++i) s = m->step(s, {-3.0, 0.0}, {}, 0.1);
  EXPECT_DOUBLE_EQ(s.u, 0.0);  // never astern
  EXPECT_DOUBLE_EQ(s.v, 0.0);
}

TEST(VesselKinematic, GroundVelocityIsBodyVelocityRotatedPlusCurrent) {
  const auto m = makeKinematicModel(paperSpec());
  VesselState s;
  s.u = 5.0;
  s.heading = kPi / 2;  // north
  const VesselState n = m->step(s, {5.0, 0.0}, {2.0, -1.0}, 0.5);
  EXPECT_NEAR(n.position.x, 1.0, 1e-12);        // current only
  EXPECT_NEAR(n.position.y, 2.5 - 0.5, 1e-12);  // 5 m/s north minus 1 m/s south
}

TEST(VesselKinematic, ManoeuvresMatchClosedForms) {
  const auto m = makeKinematicModel(paperSpec());
  const auto trials = m->manoeuvreTrials(10.0);
  ASSERT_EQ(trials.size(), 2u);
  EXPECT_EQ(trials[0].name, "turning diameter");
  EXPECT_NEAR(trials[0].closed_form, 25.0, 1e-12);  // 2 u / r = 2 * 10 / 0.8
  EXPECT_NEAR(trials[0].simulated, trials[0].closed_form, 1e-4);
  EXPECT_EQ(trials[1].name, "stopping distance");
  EXPECT_NEAR(trials[1].closed_form, 25.0, 1e-12);  // u^2 / (2 a) = 100 / 4
  EXPECT_NEAR(trials[1].simulated, trials[1].closed_form, 1e-9);
}

TEST(VesselThreeDof, NoThrustKineticEnergyDecaysMonotonically) {
  const ThreeDofModel m(threeDofPreset("viknes830"), paperSpec());
  VesselState s;
  s.u = 9.0;
  s.v = -1.5;
  s.r = 0.5;
  double e = m.kineticEnergy(s);
  const double e0 = e;
  for (int i = 0; i < 600; ++i) {  // 60 s in 0.1 s steps
    s = m.stepForces(s, {}, {}, 0.1);
    const double en = m.kineticEnergy(s);
    ASSERT_LT(en, e) << "step " << i;
    e = en;
  }
  EXPECT_LT(e, 0.01 * e0);
}

TEST(VesselThreeDof, CurrentEntersThroughTheRelativeVelocity) {
  // At rest in the water and no forces: the vessel drifts with the current, exactly.
  const ThreeDofModel m(threeDofPreset("viknes830"), paperSpec());
  VesselState s;
  s.heading = 1.0;
  const VesselState n = m.stepForces(s, {}, {1.5, -0.5}, 10.0);
  EXPECT_NEAR(n.position.x, 15.0, 1e-9);
  EXPECT_NEAR(n.position.y, -5.0, 1e-9);
  EXPECT_EQ(n.u, 0.0);
  EXPECT_EQ(n.r, 0.0);
}

TEST(VesselThreeDof, SteadyTurnRadiusIsSpeedOverYawRate) {
  const ThreeDofModel m(threeDofPreset("viknes830-fast"), paperSpec());
  const double u = 8.0, r = 0.2;
  const double diameter = simulatedTurningDiameter(m, u, r);
  const SteadyTurn st = m.steadyTurn(u, r);
  EXPECT_FALSE(st.thrust_limited);
  EXPECT_NEAR(diameter / 2.0, u / r, 0.05 * u / r);           // within 5% of u/r
  EXPECT_NEAR(diameter / 2.0, st.radius, 0.005 * st.radius);  // and the drift-exact form
  EXPECT_GT(st.radius, u / r);                                // sway drift widens the circle
}

TEST(VesselThreeDof, ManoeuvresMatchClosedForms) {
  const ThreeDofModel m(threeDofPreset("viknes830-fast"), paperSpec());
  const auto trials = m.manoeuvreTrials(10.0);
  ASSERT_EQ(trials.size(), 6u);
  for (const ManoeuvreTrial& t : trials) {
    SCOPED_TRACE(t.name);
    EXPECT_TRUE(std::isfinite(t.closed_form));
    EXPECT_NEAR(t.simulated, t.closed_form, 0.01 * std::abs(t.closed_form));
  }
  EXPECT_NEAR(m.topSpeed(), 11.0, 1e-9);
  // Crash stop from 10 m/s by hand: the closed form must be between the bounds given by
  // replacing the damping with its extremes over [0, 10] m/s.
  const double F = -m.params().fx_min, mass = m.params().mass;
  EXPECT_LT(m.crashStopDistance(10.0), mass * 100.0 / (2.0 * F));         // thrust alone (no damping)
  EXPECT_GT(m.crashStopTime(10.0), mass * 10.0 / (F + 500.0 + 13500.0));  // all damping at its largest
}

TEST(VesselThreeDof, PublishedThrustTopsOutBelowTenMetresPerSecond) {
  const ThreeDofModel published(threeDofPreset("viknes830"), paperSpec());
  EXPECT_NEAR(published.topSpeed(), 9.6673, 1e-4);  // 50 u + 135 u^2 = 13100
  VesselState s;
  for (int i = 0; i < 600; ++i) s = published.step(s, {10.0, 0.0}, {}, 0.1);
  EXPECT_NEAR(s.u, published.topSpeed(), 1e-3);
  const ThreeDofModel fast(threeDofPreset("viknes830-fast"), paperSpec());
  VesselState f;
  for (int i = 0; i < 600; ++i) f = fast.step(f, {10.0, 0.0}, {}, 0.1);
  EXPECT_NEAR(f.u, 10.0, 1e-3);  // the PI surge loop holds the command
}

TEST(VesselThreeDof, YawRateLoopFollowsAnAchievableCommand) {
  const ThreeDofModel m(threeDofPreset("viknes830-fast"), paperSpec());
  VesselState s;
  s.u = 6.0;
  for (int i = 0; i < 600; ++i) s = m.step(s, {6.0, -0.3}, {}, 0.1);
  EXPECT_NEAR(s.r, -0.3, 1e-4);
  EXPECT_NEAR(s.u, 6.0, 1e-3);
  EXPECT_GT(s.v, 0.0);  // turning to starboard, the hull drifts out to port
}

TEST(VesselFactory, ScenarioSelectsTheModel) {
  VesselSpec spec = paperSpec();
  EXPECT_EQ(makeVesselModel(spec)->name(), "kinematic");
  spec.model.enabled = true;
  EXPECT_EQ(makeVesselModel(spec)->name(), "3dof");
  spec.model.preset = "no-such-boat";
  EXPECT_THROW(makeVesselModel(spec), InputError);
  EXPECT_THROW(makeVesselModel("rowing-boat", paperSpec()), InputError);
}
