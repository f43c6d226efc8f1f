// The tracker's two-mode IMM (src/local/ship_tracker.cpp; docs/simulation.md, "The tracker"):
// against the single constant-velocity filter it replaces, on the two kinds of ship a track
// must follow: one holding its course (most of the traffic) and one turning.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <string>
#include <vector>

#include "usvplan/env/traffic.hpp"
#include "usvplan/local/ship_tracker.hpp"
#include "usvplan/sim/sensing.hpp"

using namespace usvplan;

namespace {

/// The single filter as it was before the IMM: no steady mode.
TrackerParams singleFilter(double accel_psd) {
  TrackerParams p;
  p.track_accel_psd = accel_psd;
  p.track_steady_accel_psd = accel_psd;
  return p;
}

/// The IMM as by default (steady q 0.001, mode sojourn 240 s).
TrackerParams imm() { return TrackerParams{}; }

/// The IMM as it came in: steady q 0.002, mode sojourn 60 s.
TrackerParams firstImm() {
  TrackerParams p;
  p.track_steady_accel_psd = 0.002;
  p.track_mode_sojourn = 60.0;
  return p;
}

struct Errors {
  double late_position{0};  ///< m, rms after the settling time
  double late_velocity{0};  ///< m/s, likewise
  double late_sigma_v{0};   ///< m/s, the mean velocity sigma the track states, likewise
  double worst{0};          ///< m, the largest position error after the settling time
};

/// One ship sensed by the AIS (every `interval` s, no loss) or by radar alone (15 m every
/// 2.5 s), tracked with `p`, predicted at every 0.1 s cycle and compared with the truth from t_from.
Errors track(const Ship& ship, bool ais, double interval, const TrackerParams& p, double t_end, double t_from,
             std::uint64_t seed = 1) {
  ShipTraffic ships{ship};
  ships[0].ais = ais;
  SensingSpec spec;
  spec.ais.interval = interval;
  spec.ais.dropout = 0.0;
  spec.seed = seed;
  if (!ais) spec.radar = RadarSensingSpec{};
  SensorModel sensors(spec, ships);
  ShipTracker tracker(p);
  std::vector<ShipReport> inbox;
  double p_sq = 0, v_sq = 0, sigma_v = 0;
  long n = 0;
  Errors e;
  for (long k = 0; 0.1 * static_cast<double>(k) <= t_end; ++k) {
    const double t = 0.1 * static_cast<double>(k);
    inbox.clear();
    sensors.receive(t, ship.at(t).position, inbox);
    for (const ShipReport& r : inbox) tracker.add(r);
    const auto est = tracker.predict(0, t);
    if (!est || t < t_from) continue;
    const ShipState truth = ship.at(t);
    const double ep = distance(est->position, truth.position);
    p_sq += ep * ep;
    v_sq += (est->velocity - truth.velocity).squaredNorm();
    sigma_v += est->velocity_sigma;
    e.worst = std::max(e.worst, ep);
    ++n;
  }
  EXPECT_GT(n, 0);
  const double dn = static_cast<double>(n);
  e.late_position = std::sqrt(p_sq / dn);
  e.late_velocity = std::sqrt(v_sq / dn);
  e.late_sigma_v = sigma_v / dn;
  return e;
}

Ship steadyShip() {
  Ship s;
  s.name = "steady";
  s.track = ShipTrack::constantVelocity({0, 0}, {4, -3});
  return s;
}

/// 5 m/s, 90 degrees to port at t = 100 s.
Ship turningShip() {
  Ship s;
  s.name = "turns";
  s.track = ShipTrack::waypoints({{0, 0}, {500, 0}, {500, 1000}}, 5.0);
  return s;
}

}  // namespace

TEST(TrackerImm, AveragesARadarOnlyShipHoldingCourseBetterThanOneFilter) {
  // The case that decides Rule 17(b) on a track: a ship without AIS, radar only. The single
  // filter's velocity stays about 0.8 m/s uncertain; the steady mode averages it down.
  const Errors one = track(steadyShip(), false, 10.0, singleFilter(0.05), 400.0, 120.0);
  const Errors two = track(steadyShip(), false, 10.0, imm(), 400.0, 120.0);
  std::cout << "radar only, one filter: " << one.late_position << " m, " << one.late_velocity << " m/s (sigma "
            << one.late_sigma_v << "); IMM: " << two.late_position << " m, " << two.late_velocity << " m/s (sigma "
            << two.late_sigma_v << ")\n";
  EXPECT_LT(two.late_velocity, 0.7 * one.late_velocity);
  EXPECT_LT(two.late_sigma_v, 0.7 * one.late_sigma_v) << "the track does not say it is surer";
  EXPECT_LT(two.late_position, one.late_position);
  // And what it says is honest: the velocity error is within its stated sigma's reach (the sigma
  // is per axis, the error two-dimensional: its rms is sqrt(2) sigma for a consistent filter).
  EXPECT_LT(two.late_velocity, 2.0 * std::sqrt(2.0) * two.late_sigma_v);
}

TEST(TrackerImm, AveragesAnAisShipHoldingCourseAtLeastAsWell) {
  const Errors one = track(steadyShip(), true, 10.0, singleFilter(0.05), 400.0, 120.0);
  const Errors two = track(steadyShip(), true, 10.0, imm(), 400.0, 120.0);
  std::cout << "AIS, one filter: " << one.late_position << " m, " << one.late_velocity << " m/s; IMM: "
            << two.late_position << " m, " << two.late_velocity << " m/s\n";
  EXPECT_LT(two.late_velocity, one.late_velocity);
  EXPECT_LT(two.late_position, one.late_position);
}

TEST(TrackerImm, FollowsAnAisTurnAsTheManoeuvringFilterDoes) {
  // AIS every 2 s measures the velocity, so the turn is seen at once whatever the mode.
  const Errors manoeuvring = track(turningShip(), true, 2.0, singleFilter(0.05), 250.0, 90.0);
  const Errors two = track(turningShip(), true, 2.0, imm(), 250.0, 90.0);
  std::cout << "AIS turn, worst error: q = 0.05 " << manoeuvring.worst << " m, IMM " << two.worst << " m\n";
  EXPECT_LT(two.worst, 1.15 * manoeuvring.worst);
  EXPECT_LT(two.worst, 30.0) << "lost the ship in the turn";
}

TEST(TrackerImm, FollowsARadarOnlyTurnAsTheManoeuvringFilterDoes) {
  // Radar measures no velocity: this is where a small q costs. A single filter of the steady
  // mode's q lags the turn badly; the IMM switches to its manoeuvring mode and stays near the
  // single filter of that q.
  const Errors manoeuvring = track(turningShip(), false, 10.0, singleFilter(0.05), 250.0, 90.0);
  const Errors steady_only = track(turningShip(), false, 10.0, singleFilter(0.002), 250.0, 90.0);
  const Errors two = track(turningShip(), false, 10.0, imm(), 250.0, 90.0);
  std::cout << "radar-only turn, worst error: q = 0.05 " << manoeuvring.worst << " m, q = 0.002 " << steady_only.worst
            << " m, IMM " << two.worst << " m\n";
  EXPECT_GT(steady_only.worst, 1.5 * manoeuvring.worst) << "the turn does not test the manoeuvring mode";
  EXPECT_LT(two.worst, 1.25 * manoeuvring.worst);
}

TEST(TrackerImm, ALongModeSojournAveragesASteadyShipBetterAndFollowsATurnAsWell) {
  // The default mode sojourn (240 s) and steady q (0.001) against the IMM as it came in (60 s,
  // 0.002), over 20 sensor seeds, radar only. A sojourn of 60 s kept the manoeuvring mode about
  // a third likely for a ship that never turns, and its q in the mixture: the stated velocity
  // sigma stayed near 0.57 m/s, and the tracks' doubt made the vessel act under Rule 17(b), or
  // give way, where the truth said hold on. A ship at sea holds course for minutes.
  double steady_now = 0, steady_then = 0, turn_now = 0, turn_then = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    steady_now += track(steadyShip(), false, 10.0, imm(), 400.0, 120.0, seed).late_velocity;
    steady_then += track(steadyShip(), false, 10.0, firstImm(), 400.0, 120.0, seed).late_velocity;
    turn_now += track(turningShip(), false, 10.0, imm(), 250.0, 90.0, seed).worst;
    turn_then += track(turningShip(), false, 10.0, firstImm(), 250.0, 90.0, seed).worst;
  }
  std::cout << "radar only, 20 seeds: steady velocity rms " << steady_then / 20 << " -> " << steady_now / 20
            << " m/s; turn, mean worst error " << turn_then / 20 << " -> " << turn_now / 20 << " m\n";
  EXPECT_LT(steady_now, 0.75 * steady_then);
  EXPECT_LT(turn_now, 1.05 * turn_then) << "the turn is followed worse";
}

TEST(TrackerImm, AFarOffReportNeitherUnderflowsNorSticks) {
  // A report 5 km off the track: both modes' likelihoods underflow in linear terms; in logs the
  // modes are still weighed, and the track stays finite and follows the ship again afterwards.
  ShipTracker tracker(imm());
  for (int k = 0; k <= 20; ++k) {
    ShipReport r;
    r.t_valid = r.t_received = 10.0 * k;
    r.position = {40.0 * k, 0.0};
    r.velocity = Vec2{4.0, 0.0};
    r.position_sigma = 10.0;
    r.velocity_sigma = 0.3;
    if (k == 10) r.position = {40.0 * k, 5000.0};
    tracker.add(r);
  }
  const auto e = tracker.predict(0, 200.0);
  ASSERT_TRUE(e);
  EXPECT_TRUE(std::isfinite(e->position.x) && std::isfinite(e->position.y) && std::isfinite(e->velocity_sigma));
  EXPECT_LT(std::abs(e->position.y), 200.0);
}

namespace {

/// Mean normalised estimation error squared of a ship holding course, over `seeds` sensor
/// seeds from t = 60 s to 200 s: position (two axes, so 2 for a consistent track) and velocity.
struct Consistency {
  double position{0};
  double velocity{0};
};

Consistency consistency(bool ais, int seeds) {
  double np = 0, nv = 0, n = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    Ship ship;
    ship.name = "steady";
    ship.track = ShipTrack::constantVelocity({0, 0}, {0.03, -4.4});
    ship.ais = ais;
    ShipTraffic ships{ship};
    SensingSpec spec;
    spec.seed = static_cast<std::uint64_t>(seed);
    spec.ais.interval = 10.0;
    if (!ais) spec.radar = RadarSensingSpec{};
    SensorModel sensors(spec, ships);
    ShipTracker tracker(imm());
    std::vector<ShipReport> inbox;
    for (long k = 0; k <= 2000; ++k) {
      const double t = 0.1 * static_cast<double>(k);
      inbox.clear();
      sensors.receive(t, {0, 0}, inbox);
      for (const ShipReport& r : inbox) tracker.add(r);
      const auto e = tracker.predict(0, t);
      if (!e || t < 60.0) continue;
      const ShipState truth = ship.at(t);
      np += (e->position - truth.position).squaredNorm() / (e->position_sigma * e->position_sigma);
      nv += (e->velocity - truth.velocity).squaredNorm() / (e->velocity_sigma * e->velocity_sigma);
      n += 1;
    }
  }
  EXPECT_GT(n, 0);
  return {np / n, nv / n};
}

}  // namespace

// The planner's margins (dwa_track_sigmas, the Rule 17(b) and release margins) are in the
// track's own sigmas: they are only as safe as those sigmas are honest. A track that claims
// 7 m and is 25 m off (random encounter 123 of seed 1, radar only, once) must be the rare tail,
// not the rule: averaged over seeds the error matches what the track states, or is smaller.
TEST(TrackerImm, StatesAnHonestUncertaintyForAShipHoldingCourse) {
  for (const bool ais : {false, true}) {
    const Consistency c = consistency(ais, 100);
    std::cout << (ais ? "AIS" : "radar only") << ": mean NEES position " << c.position << " (2 = consistent), velocity "
              << c.velocity << "\n";
    EXPECT_LT(c.position, 3.0) << "overconfident position sigma";
    EXPECT_GT(c.position, 0.5) << "position sigma far too cautious";
    EXPECT_LT(c.velocity, 3.0) << "overconfident velocity sigma";
  }
}
