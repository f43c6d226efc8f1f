// Sensing as at sea (sim/sensing.hpp, local/ship_tracker.hpp; docs/simulation.md, "Sensing"):
// the AIS schedule, latency, dropout and noise; ITU-R M.1371-5's intervals; radar range; the
// reports' determinism; the Kalman tracks (convergence, a turn, a dropped track, late reports);
// the planner seeing tracks, never the truth; the loader's refusals; scene 2 end to end.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "sim_support.hpp"
#include "test_support.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/data/scenario_loader.hpp"
#include "usvplan/global/planner.hpp"
#include "usvplan/local/ship_tracker.hpp"
#include "usvplan/report/sim_json.hpp"
#include "usvplan/sim/sensing.hpp"
#include "usvplan/sim/simulator.hpp"

using namespace usvplan;

namespace {

constexpr double kKnot = kMetresPerSecondPerKnot;

Ship cvShip(const std::string& name, Vec2 start, Vec2 velocity) {
  Ship s;
  s.name = name;
  s.radius = 5.0;
  s.track = ShipTrack::constantVelocity(start, velocity);
  return s;
}

/// Exact sensors: no noise, no loss; a fixed interval and latency.
SensingSpec exactAis(double interval, double latency) {
  SensingSpec s;
  s.ais.interval = interval;
  s.ais.latency = latency;
  s.ais.position_sigma = 0.0;
  s.ais.velocity_sigma = 0.0;
  s.ais.dropout = 0.0;
  return s;
}

/// Every report of `ships` received over [0, t_end], cycle by cycle at `dt`, own ship at `own`.
std::vector<ShipReport> collect(SensorModel& m, double t_end, double dt = 0.1, Vec2 own = {}) {
  std::vector<ShipReport> out;
  for (long k = 0; static_cast<double>(k) * dt <= t_end + 1e-9; ++k) m.receive(static_cast<double>(k) * dt, own, out);
  return out;
}

std::vector<ShipReport> ofShip(const std::vector<ShipReport>& all, std::size_t ship, SensorKind kind) {
  std::vector<ShipReport> out;
  for (const ShipReport& r : all)
    if (r.ship == ship && r.sensor == kind) out.push_back(r);
  return out;
}

double sampleSigma(const std::vector<double>& x) {
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  double ss = 0.0;
  for (double v : x) ss += (v - mean) * (v - mean);
  return std::sqrt(ss / static_cast<double>(x.size() - 1));
}

const char* kScene2 = USVPLAN_SOURCE_DIR "/scenarios/scene2-ships.yaml";

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A scenario from YAML text (the loader's every rule applies).
Scenario fromYaml(const std::string& yaml) { return loadScenarioFromString(yaml, USVPLAN_SOURCE_DIR, "test.yaml"); }

const char* kIssueSensing = R"(
sensing:
  ais:   {interval: 10, latency: 1.0, position_sigma: 10, velocity_sigma: 0.3, dropout: 0.05}
  radar: {range: 3000, sweep: 2.5, position_sigma: 15}
  seed: 1
)";

}  // namespace

// --- the sensor model ---

TEST(Sensing, AutoIntervalsAreItuTableOne) {
  // ITU-R M.1371-5, Annex 1, Table 1 (autonomous mode, not changing course).
  EXPECT_EQ(aisReportInterval(AisClass::A, 0.0), 180.0);           // at anchor / moored
  EXPECT_EQ(aisReportInterval(AisClass::A, 2.9 * kKnot), 180.0);
  EXPECT_EQ(aisReportInterval(AisClass::A, 3.0 * kKnot), 180.0);   // "not moving faster than 3 knots"
  EXPECT_EQ(aisReportInterval(AisClass::A, 3.1 * kKnot), 10.0);
  EXPECT_EQ(aisReportInterval(AisClass::A, 13.9 * kKnot), 10.0);
  EXPECT_EQ(aisReportInterval(AisClass::A, 14.1 * kKnot), 6.0);
  EXPECT_EQ(aisReportInterval(AisClass::A, 22.9 * kKnot), 6.0);
  EXPECT_EQ(aisReportInterval(AisClass::A, 23.1 * kKnot), 2.0);
  EXPECT_EQ(aisReportInterval(AisClass::A, 40.0 * kKnot), 2.0);
  EXPECT_EQ(aisReportInterval(AisClass::B, 0.0), 180.0);
  EXPECT_EQ(aisReportInterval(AisClass::B, 2.0 * kKnot), 180.0);
  EXPECT_EQ(aisReportInterval(AisClass::B, 2.1 * kKnot), 30.0);
  EXPECT_EQ(aisReportInterval(AisClass::B, 30.0 * kKnot), 30.0);
}

TEST(Sensing, AisScheduleAndLatencyAreExact) {
  const ShipTraffic ships{cvShip("TS1", {100, 0}, {-3, 4})};
  SensorModel m(exactAis(10.0, 1.5), ships);
  std::vector<ShipReport> got;
  const double dt = 0.1;
  for (long k = 0; k <= 2000; ++k) {
    const double t = static_cast<double>(k) * dt;
    const std::size_t before = got.size();
    m.receive(t, {}, got);
    for (std::size_t j = before; j < got.size(); ++j) {
      // Received in the first cycle at or after its reception time, never before.
      EXPECT_LE(got[j].t_received, t + 1e-9);
      EXPECT_GT(got[j].t_received, t - dt - 1e-9);
    }
  }
  ASSERT_FALSE(got.empty());
  const double phase = got[0].t_valid;
  EXPECT_GE(phase, 0.0);
  EXPECT_LT(phase, 10.0);
  // Every report with t_valid = phase + 10 k <= 200 - 1.5, no more, no fewer.
  ASSERT_EQ(got.size(), static_cast<std::size_t>(std::floor((198.5 - phase) / 10.0)) + 1);
  for (std::size_t k = 0; k < got.size(); ++k) {
    EXPECT_EQ(got[k].t_valid, phase + 10.0 * static_cast<double>(k));
    EXPECT_EQ(got[k].t_received, got[k].t_valid + 1.5);
    EXPECT_EQ(got[k].sensor, SensorKind::Ais);
    // No noise: the true state at the time of validity, not at reception.
    const ShipState truth = ships[0].at(got[k].t_valid);
    EXPECT_EQ(got[k].position, truth.position);
    ASSERT_TRUE(got[k].velocity.has_value());
    EXPECT_EQ(*got[k].velocity, truth.velocity);
  }
  EXPECT_EQ(m.counts()[0].ais_received, static_cast<long>(got.size()));
  EXPECT_EQ(m.counts()[0].ais_lost, 0);
}

TEST(Sensing, ShipsDoNotReportInLockstep) {
  ShipTraffic ships;
  for (int i = 0; i < 10; ++i) ships.push_back(cvShip("TS" + std::to_string(i), {0.0, 20.0 * i}, {5, 0}));
  SensorModel m(exactAis(10.0, 0.0), ships);
  const std::vector<ShipReport> got = collect(m, 10.0);
  std::vector<double> phases;
  for (std::size_t i = 0; i < ships.size(); ++i) {
    const auto r = ofShip(got, i, SensorKind::Ais);
    ASSERT_FALSE(r.empty());
    phases.push_back(r.front().t_valid);
  }
  std::sort(phases.begin(), phases.end());
  EXPECT_EQ(std::unique(phases.begin(), phases.end()), phases.end()) << "two ships share a phase";
  EXPECT_GT(phases.back() - phases.front(), 3.0) << "phases bunched within 3 s of a 10 s interval";
}

TEST(Sensing, DropoutRateIsTheSetting) {
  ShipTraffic ships;
  for (int i = 0; i < 20; ++i) ships.push_back(cvShip("TS" + std::to_string(i), {0.0, 10.0 * i}, {2, 1}));
  SensingSpec spec = exactAis(1.0, 0.0);
  spec.ais.dropout = 0.2;
  SensorModel m(spec, ships);
  collect(m, 2000.0, 1.0);
  long sent = 0, lost = 0, received = 0;
  for (const ShipSensorCounts& c : m.counts()) {
    sent += c.ais_scheduled;
    lost += c.ais_lost;
    received += c.ais_received;
  }
  ASSERT_GT(sent, 39000);
  EXPECT_EQ(lost + received, sent);
  // Binomial: sd of the share is sqrt(0.2 * 0.8 / 40000) = 0.002; 0.01 is five of them, and a
  // share of 0.19 or 0.21 (a different setting) would already fail.
  EXPECT_NEAR(static_cast<double>(lost) / static_cast<double>(sent), 0.2, 0.008);

  for (const double p : {0.0, 1.0}) {
    spec.ais.dropout = p;
    SensorModel all(spec, ships);
    const auto got = collect(all, 100.0, 1.0);
    EXPECT_EQ(got.empty(), p == 1.0) << p;
    EXPECT_EQ(all.counts()[3].ais_lost, p == 1.0 ? all.counts()[3].ais_scheduled : 0) << p;
  }
}

TEST(Sensing, NoiseSigmasAreTheSettings) {
  ShipTraffic ships;
  for (int i = 0; i < 20; ++i) ships.push_back(cvShip("TS" + std::to_string(i), {0.0, 10.0 * i}, {2, 1}));
  SensingSpec spec = exactAis(1.0, 0.0);
  spec.ais.position_sigma = 10.0;
  spec.ais.velocity_sigma = 0.3;
  spec.radar = RadarSensingSpec{1e5, 1.0, 15.0};
  SensorModel m(spec, ships);
  const std::vector<ShipReport> got = collect(m, 1000.0, 1.0);
  std::vector<double> ex, ey, evx, evy, rx, ry;
  for (const ShipReport& r : got) {
    const ShipState truth = ships[r.ship].at(r.t_valid);
    if (r.sensor == SensorKind::Ais) {
      ex.push_back(r.position.x - truth.position.x);
      ey.push_back(r.position.y - truth.position.y);
      evx.push_back(r.velocity->x - truth.velocity.x);
      evy.push_back(r.velocity->y - truth.velocity.y);
      EXPECT_EQ(r.position_sigma, 10.0);
    } else {
      EXPECT_FALSE(r.velocity.has_value());
      rx.push_back(r.position.x - truth.position.x);
      ry.push_back(r.position.y - truth.position.y);
    }
  }
  ASSERT_GT(ex.size(), 19000u);
  ASSERT_GT(rx.size(), 19000u);
  // ~20000 samples: the sample sigma is within 0.5 % (1/sqrt(2n)) of the truth; 3 % fails a
  // wrong scale (sigma * sqrt(2), variance for sigma) by far.
  EXPECT_NEAR(sampleSigma(ex), 10.0, 0.3);
  EXPECT_NEAR(sampleSigma(ey), 10.0, 0.3);
  EXPECT_NEAR(sampleSigma(evx), 0.3, 0.009);
  EXPECT_NEAR(sampleSigma(evy), 0.3, 0.009);
  EXPECT_NEAR(sampleSigma(rx), 15.0, 0.45);
  EXPECT_NEAR(sampleSigma(ry), 15.0, 0.45);
  // Unbiased, and the axes independent of each other.
  double mean = 0.0, cross = 0.0;
  for (std::size_t k = 0; k < ex.size(); ++k) mean += ex[k], cross += ex[k] * ey[k];
  EXPECT_NEAR(mean / static_cast<double>(ex.size()), 0.0, 0.25);
  EXPECT_NEAR(cross / static_cast<double>(ex.size()) / 100.0, 0.0, 0.03);
}

TEST(Sensing, AutoIntervalFollowsClassAndSpeed) {
  ShipTraffic ships{cvShip("slow", {0, 0}, {0.5, 0}),     // 1 kn: "at anchor", 3 min
                    cvShip("A10", {0, 50}, {5, 0}),       // 9.7 kn: 10 s
                    cvShip("A19", {0, 100}, {10, 0}),     // 19.4 kn: 6 s
                    cvShip("A29", {0, 150}, {15, 0}),     // 29 kn: 2 s
                    cvShip("B10", {0, 200}, {5, 0})};     // class B, 9.7 kn: 30 s
  ships[4].ais_class = AisClass::B;
  Ship stops;  // a route that ends: 10 s while sailing, 3 min once stopped at the last waypoint
  stops.name = "stops";
  stops.radius = 5;
  stops.track = ShipTrack::waypoints({{0, 300}, {300, 300}}, 5.0);  // arrives at t = 60 s
  ships.push_back(stops);
  SensingSpec spec = exactAis(1.0, 0.0);
  spec.ais.interval.reset();  // auto
  SensorModel m(spec, ships);
  const std::vector<ShipReport> got = collect(m, 900.0, 0.5);
  const std::map<std::size_t, double> expected{{0, 180.0}, {1, 10.0}, {2, 6.0}, {3, 2.0}, {4, 30.0}};
  for (const auto& [ship, interval] : expected) {
    const auto r = ofShip(got, ship, SensorKind::Ais);
    ASSERT_GE(r.size(), 3u) << ships[ship].name;
    EXPECT_LT(r.front().t_valid, interval) << ships[ship].name << ": the phase lies within the first interval";
    for (std::size_t k = 1; k < r.size(); ++k)
      EXPECT_NEAR(r[k].t_valid - r[k - 1].t_valid, interval, 1e-9) << ships[ship].name << " report " << k;
  }
  const auto r = ofShip(got, 5, SensorKind::Ais);
  ASSERT_GE(r.size(), 8u);
  for (std::size_t k = 1; k < r.size(); ++k) {
    const double gap = r[k].t_valid - r[k - 1].t_valid;
    EXPECT_NEAR(gap, r[k - 1].t_valid < 60.0 ? 10.0 : 180.0, 1e-9) << "stops: report " << k;
  }
}

TEST(Sensing, RadarOnlyShipsAreSeenOnlyByRadarAndOnlyInRange) {
  ShipTraffic ships{cvShip("near", {500, 0}, {0, 0}), cvShip("far", {5000, 0}, {0, 0}),
                    cvShip("leaves", {0, 1000}, {0, 10})};  // beyond 3000 m after t = 200 s
  for (Ship& s : ships) s.ais = false;
  SensingSpec spec = exactAis(10.0, 1.0);
  spec.radar = RadarSensingSpec{3000.0, 2.5, 0.0};
  SensorModel m(spec, ships);
  const std::vector<ShipReport> got = collect(m, 400.0);
  for (const ShipReport& r : got) EXPECT_EQ(r.sensor, SensorKind::Radar) << "an AIS report of a ship without AIS";
  const auto near = ofShip(got, 0, SensorKind::Radar);
  EXPECT_EQ(near.size(), 160u);  // one per 2.5 s sweep over 400 s
  for (std::size_t k = 1; k < near.size(); ++k) EXPECT_NEAR(near[k].t_valid - near[k - 1].t_valid, 2.5, 1e-9);
  for (const ShipReport& r : near) {
    EXPECT_EQ(r.t_received, r.t_valid);  // radar: no latency
    EXPECT_EQ(r.position, (Vec2{500, 0}));
  }
  EXPECT_TRUE(ofShip(got, 1, SensorKind::Radar).empty()) << "a ship 5 km off detected by a 3 km radar";
  const auto leaves = ofShip(got, 2, SensorKind::Radar);
  ASSERT_FALSE(leaves.empty());
  EXPECT_LE(leaves.back().t_valid, 200.0 + 1e-9);
  EXPECT_GT(leaves.back().t_valid, 197.5 - 1e-9);
  EXPECT_EQ(m.counts()[2].radar_detections, static_cast<long>(leaves.size()));
  EXPECT_EQ(m.counts()[0].ais_scheduled, 0);

  // A ship with AIS is seen by both: the radar does not know who transmits.
  ships[0].ais = true;
  SensorModel both(spec, ships);
  const auto all = collect(both, 100.0);
  EXPECT_FALSE(ofShip(all, 0, SensorKind::Ais).empty());
  EXPECT_FALSE(ofShip(all, 0, SensorKind::Radar).empty());
}

TEST(Sensing, SameSeedSameReportsOtherSeedOthers) {
  ShipTraffic ships;
  for (int i = 0; i < 5; ++i) ships.push_back(cvShip("TS" + std::to_string(i), {0.0, 30.0 * i}, {3, -1}));
  SensingSpec spec;  // the defaults: noise, dropout, auto intervals
  spec.radar = RadarSensingSpec{};
  auto run = [&](std::uint64_t seed, Vec2 own) {
    spec.seed = seed;
    SensorModel m(spec, ships);
    return collect(m, 300.0, 0.1, own);
  };
  const auto a = run(7, {0, 0});
  const auto b = run(7, {0, 0});
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(a.size(), 100u);
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].ship, b[k].ship);
    EXPECT_EQ(a[k].t_valid, b[k].t_valid);
    EXPECT_EQ(a[k].position, b[k].position);
    EXPECT_EQ(a[k].velocity, b[k].velocity);
  }
  const auto c = run(8, {0, 0});
  int same = 0;
  for (std::size_t k = 0; k < std::min(a.size(), c.size()); ++k) same += a[k].position == c[k].position ? 1 : 0;
  EXPECT_EQ(same, 0) << "seed 8 repeated reports of seed 7";
  // Where the own ship is (what the planners decide) changes no report while every ship stays
  // in radar range.
  const auto d = run(7, {200, -100});
  ASSERT_EQ(a.size(), d.size());
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k].position, d[k].position);
}

// --- the tracker ---

namespace {

ShipReport aisReport(std::size_t ship, double t, Vec2 p, Vec2 v, double sp = 10.0, double sv = 0.3) {
  return {.ship = ship, .sensor = SensorKind::Ais, .t_valid = t, .t_received = t, .position = p, .velocity = v,
          .position_sigma = sp, .velocity_sigma = sv};
}

ShipReport radarReport(std::size_t ship, double t, Vec2 p, double sp = 15.0) {
  return {.ship = ship, .sensor = SensorKind::Radar, .t_valid = t, .t_received = t, .position = p,
          .velocity = std::nullopt, .position_sigma = sp, .velocity_sigma = 0.0};
}

}  // namespace

TEST(ShipTracker, PredictsAtConstantVelocity) {
  ShipTracker tracker;
  EXPECT_FALSE(tracker.predict(0, 0.0));
  EXPECT_EQ(tracker.add(aisReport(3, 10.0, {100, 50}, {2, -1})), ReportUse::Started);
  const auto e = tracker.predict(3, 15.0);
  ASSERT_TRUE(e);
  EXPECT_NEAR(e->position.x, 110.0, 1e-9);
  EXPECT_NEAR(e->position.y, 45.0, 1e-9);
  EXPECT_EQ(e->velocity, (Vec2{2, -1}));
  EXPECT_EQ(e->last_report, 10.0);
  EXPECT_GT(e->position_sigma, 10.0) << "the prediction is less certain than the report";
  EXPECT_EQ(tracker.ships(), std::vector<std::size_t>{3});
}

namespace {

struct Convergence {
  double early{0}, late{0}, late_v{0};  ///< rms errors: first 15 s; after 100 s (position, velocity)
};

/// 40 constant-velocity ships, AIS every 10 s with the issue's noise, no loss: the tracks' rms
/// errors, predicted to every 0.1 s cycle, early and after 100 s.
Convergence convergence(double accel_psd) {
  ShipTraffic ships;
  for (int i = 0; i < 40; ++i) ships.push_back(cvShip("TS" + std::to_string(i), {0.0, 100.0 * i}, {4, 3}));
  SensingSpec spec;
  spec.ais.interval = 10.0;
  spec.ais.dropout = 0.0;
  SensorModel sensors(spec, ships);
  TrackerParams p;
  p.track_accel_psd = accel_psd;
  p.track_steady_accel_psd = accel_psd;  // the single filter (the IMM: tests/test_tracker_imm.cpp)
  ShipTracker tracker(p);
  std::vector<ShipReport> inbox;
  double early_sq = 0, late_sq = 0, late_v_sq = 0;
  long early_n = 0, late_n = 0;
  for (long k = 0; k <= 3000; ++k) {
    const double t = 0.1 * static_cast<double>(k);
    inbox.clear();
    sensors.receive(t, {}, inbox);
    for (const ShipReport& r : inbox) tracker.add(r);
    for (std::size_t i = 0; i < ships.size(); ++i) {
      const auto e = tracker.predict(i, t);
      if (!e) continue;
      const ShipState truth = ships[i].at(t);
      const double ep = distance(e->position, truth.position);
      if (t < 15.0) early_sq += ep * ep, ++early_n;
      if (t > 100.0) late_sq += ep * ep, late_v_sq += (e->velocity - truth.velocity).squaredNorm(), ++late_n;
    }
  }
  EXPECT_GT(early_n, 0);
  EXPECT_GT(late_n, 0);
  return {std::sqrt(early_sq / static_cast<double>(early_n)), std::sqrt(late_sq / static_cast<double>(late_n)),
          std::sqrt(late_v_sq / static_cast<double>(late_n))};
}

}  // namespace

TEST(ShipTracker, ConvergesOnAConstantVelocityShipBelowTheNoise) {
  const double raw = 10.0 * std::sqrt(2.0);   // rms 2-D position error of one report
  const double raw_v = 0.3 * std::sqrt(2.0);  // and velocity error
  // The last report extrapolated (no filter) would be at about raw (14.1 m) and raw_v.
  const Convergence d = convergence(TrackerParams{}.track_accel_psd);
  EXPECT_GT(d.early, 0.8 * raw) << "one report in, the track is that report";
  EXPECT_LT(d.late, 0.7 * raw) << "the filter does not average the reports down";
  EXPECT_LT(d.late_v, 0.9 * raw_v);
  // Less process noise, more averaging: a filter that trusts its model more must do better.
  // (The steady-state Kalman covariance, worked out separately, gives 8.8 m rms between reports
  // at the default q and 7.3 m at q = 0.001: position is bounded by the velocity noise times
  // the report's age, so 0.55 raw is near what any filter of these reports can do.)
  const Convergence q = convergence(0.001);
  EXPECT_LT(q.late, 0.55 * raw);
  EXPECT_LT(q.late_v, 0.5 * raw_v);
  EXPECT_LT(q.late, d.late);
  std::cout << "default q: late " << d.late << " m, " << d.late_v << " m/s; q = 0.001: " << q.late << " m, "
            << q.late_v << " m/s\n";
}

TEST(ShipTracker, RadarOnlyTrackLearnsTheVelocity) {
  const Ship ship = cvShip("dark", {0, 0}, {-4, 3});
  ShipTracker tracker;
  Rng rng(3);
  double err_at_1 = 0, err_at_60 = 0;
  for (int k = 0; k <= 48; ++k) {
    const double t = 2.5 * k;
    const Vec2 p = ship.at(t).position + Vec2{rng.normal(), rng.normal()} * 15.0;
    tracker.add(radarReport(0, t, p));
    const double ev = distance(tracker.predict(0, t)->velocity, ship.at(t).velocity);
    if (k == 0) err_at_1 = ev;
    if (k == 48) err_at_60 = ev;
  }
  EXPECT_NEAR(err_at_1, 5.0, 1e-9) << "a radar track starts at rest";
  EXPECT_LT(err_at_60, 1.0) << "two minutes of sweeps, yet no velocity";
}

TEST(ShipTracker, FollowsATurningShip) {
  // A 5 m/s ship turns 90 degrees to port at t = 100 s; AIS every 2 s (class A above 23 kn
  // would be, say a fast ferry's) with the issue's noise.
  Ship ship;
  ship.name = "turns";
  ship.track = ShipTrack::waypoints({{0, 0}, {500, 0}, {500, 1000}}, 5.0);
  ShipTraffic ships{ship};
  SensingSpec spec;
  spec.ais.interval = 2.0;
  spec.ais.dropout = 0.0;
  SensorModel sensors(spec, ships);
  ShipTracker tracker;
  std::vector<ShipReport> inbox;
  double worst = 0, settled = 0, heading_err = 0;
  for (long k = 0; k <= 2500; ++k) {
    const double t = 0.1 * static_cast<double>(k);
    inbox.clear();
    sensors.receive(t, {}, inbox);
    for (const ShipReport& r : inbox) tracker.add(r);
    const auto e = tracker.predict(0, t);
    if (!e) continue;
    const ShipState truth = ship.at(t);
    const double ep = distance(e->position, truth.position);
    worst = std::max(worst, ep);
    if (t > 140.0) {
      settled = std::max(settled, ep);
      heading_err = std::max(heading_err, std::abs(angleDiff(e->velocity.angle(), truth.velocity.angle())));
    }
  }
  EXPECT_LT(worst, 30.0) << "lost the ship in the turn";
  EXPECT_LT(settled, 15.0) << "did not settle on the new leg";
  EXPECT_LT(heading_err, 0.25) << "course on the new leg off by " << heading_err << " rad";
}

TEST(ShipTracker, DropsASilentTrack) {
  TrackerParams p;
  p.track_drop_time = 30.0;
  ShipTracker tracker(p);
  for (int k = 0; k <= 5; ++k) tracker.add(aisReport(0, 10.0 * k, {5.0 * k * 10, 0}, {5, 0}));
  tracker.add(aisReport(1, 75.0, {0, 0}, {0, 0}));
  EXPECT_TRUE(tracker.dropStale(80.0).empty());  // 30 s after the newest report of ship 0
  EXPECT_TRUE(tracker.hasTrack(0));
  EXPECT_EQ(tracker.dropStale(80.01), std::vector<std::size_t>{0});
  EXPECT_FALSE(tracker.hasTrack(0));
  EXPECT_FALSE(tracker.predict(0, 80.01));
  EXPECT_TRUE(tracker.hasTrack(1));
  // A report after the drop starts a new track.
  EXPECT_EQ(tracker.add(aisReport(0, 90.0, {500, 0}, {5, 0})), ReportUse::Started);
}

TEST(ShipTracker, LateReportsAreFilteredInTheirPlace) {
  const Ship ship = cvShip("TS", {0, 0}, {5, 1});
  Rng rng(11);
  std::vector<ShipReport> reports;  // in time-of-validity order: AIS every 10 s, radar every 2.5 s
  for (int k = 0; k < 40; ++k) {
    const double t = 2.5 * k;
    const ShipState s = ship.at(t);
    const Vec2 n{rng.normal(), rng.normal()};
    if (k % 4 == 1)
      reports.push_back(aisReport(0, t, s.position + n * 10.0, s.velocity + Vec2{rng.normal(), rng.normal()} * 0.3));
    else
      reports.push_back(radarReport(0, t, s.position + n * 15.0));
  }
  // Both trackers: the single filter and the IMM (which re-runs from the belief before the late
  // report, both modes and their probabilities).
  TrackerParams single;
  single.track_steady_accel_psd = single.track_accel_psd;
  for (const TrackerParams& params : {single, TrackerParams{}}) {
    SCOPED_TRACE(params.track_steady_accel_psd < params.track_accel_psd ? "IMM" : "single filter");
    ShipTracker in_order(params);
    for (const ShipReport& r : reports) in_order.add(r);
    // The same reports, each AIS one received 6 s late (after two radar detections).
    std::vector<ShipReport> arrival = reports;
    for (ShipReport& r : arrival) r.t_received = r.t_valid + (r.sensor == SensorKind::Ais ? 6.0 : 0.0);
    std::stable_sort(arrival.begin(), arrival.end(),
                     [](const ShipReport& a, const ShipReport& b) { return a.t_received < b.t_received; });
    ShipTracker late(params);
    int reordered = 0;
    for (const ShipReport& r : arrival) reordered += late.add(r) == ReportUse::Reordered ? 1 : 0;
    EXPECT_GE(reordered, 9);
    const auto a = in_order.predict(0, 100.0), b = late.predict(0, 100.0);
    ASSERT_TRUE(a && b);
    EXPECT_NEAR(a->position.x, b->position.x, 1e-9);
    EXPECT_NEAR(a->position.y, b->position.y, 1e-9);
    EXPECT_NEAR(a->velocity.x, b->velocity.x, 1e-12);
    EXPECT_NEAR(a->velocity.y, b->velocity.y, 1e-12);
    EXPECT_NEAR(a->position_sigma, b->position_sigma, 1e-12);
    EXPECT_NEAR(a->velocity_sigma, b->velocity_sigma, 1e-12);
  }

  // Older than the reorder window before the newest report: not used.
  TrackerParams p;
  p.track_reorder_window = 5.0;
  ShipTracker strict(p);
  strict.add(radarReport(0, 10.0, {50, 10}));
  strict.add(radarReport(0, 20.0, {100, 20}));
  EXPECT_EQ(strict.add(aisReport(0, 14.0, {70, 14}, {5, 1})), ReportUse::Discarded);
  EXPECT_EQ(strict.add(aisReport(0, 16.0, {80, 16}, {5, 1})), ReportUse::Reordered);
}

// --- the sense stage: the planner sees tracks, never the truth ---

namespace {

/// Scene 2 with a dark ship (no AIS) that sails south away from the own ship, out of a 500 m
/// radar's range after about 20 s, then turns east at t = 45 s unseen; plus the issue's AIS.
/// A still "ghost" without AIS lies 680 m off the straight route, out of the radar's 500 m however
/// the own ship gives way (at (400, -400) it was 502 m from the track at its nearest, then 461 m
/// once the give-way duties were held on tracks: the fixture, not the sensing, had changed).
std::string scene2WithDarkShip() {
  std::string yaml = slurp(kScene2);
  const std::string ships = "ships:\n";
  yaml.replace(yaml.find(ships), ships.size(),
               ships + "  - {name: dark, radius: 5.0, waypoints: [[-300, -450], [-300, -900], [300, -900]], speed: 10, ais: false}\n"
                       "  - {name: ghost, radius: 5.0, start: [480, -480], velocity: [0, 0], ais: false}\n");
  // the issue's sensing with a 500 m radar, so that the dark ships leave its range
  std::string sensing = kIssueSensing;
  sensing.replace(sensing.find("range: 3000"), 11, "range: 500");
  return yaml + sensing;
}

}  // namespace

TEST(Sensing, PlannerSeesTheTracksNeverTheTruth) {
  const Scenario sc = fromYaml(scene2WithDarkShip());
  ASSERT_TRUE(sc.sensing);
  ASSERT_EQ(sc.ships.size(), 5u);
  auto global = makeGlobalPlanner("astar", sc.params);
  auto local = makeLocalPlanner("proposed", sc);
  SimOptions options;
  options.seed = 1;
  Simulation sim(sc, *global, *local, options);
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < sc.ships.size(); ++i) index[sc.ships[i].name] = i;
  long seen = 0, dark_seen = 0;
  bool ais_before_first_report = false;
  std::vector<std::pair<double, ObservedShip>> dark;  // the dark ship as the planner saw it
  while (!sim.done()) {
    sim.step();
    const LocalContext& c = sim.lastContext();
    for (const ObservedShip& o : c.ships) {
      const ShipState truth = sc.ships[index.at(o.name)].at(c.t);
      // Noisy sensors: a track never lands exactly on the truth.
      EXPECT_NE(o.position, truth.position) << o.name << " at t = " << c.t;
      EXPECT_NE(o.velocity, truth.velocity) << o.name << " at t = " << c.t;
      EXPECT_NE(o.name, "ghost") << "a ship without AIS, out of radar range, is in the context";
      if (c.t == 0.0) ais_before_first_report = true;  // nothing measured yet at t = 0
      if (o.name == "dark") dark.emplace_back(c.t, o), ++dark_seen;
      ++seen;
    }
  }
  EXPECT_FALSE(ais_before_first_report);
  EXPECT_GT(seen, 100);
  // Once out of range the dark ship's track runs on at constant velocity, whatever the ship
  // really did: each step's prediction is the last one moved by its velocity. (With the IMM each
  // mode coasts so; the mixture's velocity drifts slowly between the modes' as their predicted
  // probabilities even out, by under 1 mm/s a step.)
  ASSERT_GT(dark.size(), 100u) << "the dark ship was not tracked to the drop time";
  const double t_end = dark.back().first;
  EXPECT_GT(t_end, 90.0);
  long coasting = 0;
  for (std::size_t k = 1; k < dark.size(); ++k) {
    const auto& [t0, a] = dark[k - 1];
    const auto& [t1, b] = dark[k];
    if (t0 < 30.0) continue;  // radar detections may still come in until about 20 s
    EXPECT_LT(distance(a.velocity, b.velocity), 1e-3) << "t = " << t1;
    EXPECT_NEAR(distance(b.position, a.position + a.velocity * (t1 - t0)), 0.0, 1e-3) << "t = " << t1;
    ++coasting;
  }
  EXPECT_GT(coasting, 100);
  const auto& [t_last, last] = dark.back();
  const ShipState truth = sc.ships[index.at("dark")].at(t_last);
  EXPECT_LT(last.velocity.y, -8.0) << "the track learnt the southward course";
  EXPECT_GT(distance(last.position, truth.position), 200.0) << "the track followed the unseen turn";
  const SimResult& r = sim.finish();
  ASSERT_TRUE(r.sensing);
  const ShipSensingRecord& d = r.sensing->ships[index.at("dark")];
  EXPECT_EQ(d.reports, 0);
  EXPECT_GT(d.radar_detections, 3);
  EXPECT_EQ(d.tracked_cycles, dark_seen);
  const ShipSensingRecord& g = r.sensing->ships[index.at("ghost")];
  EXPECT_EQ(g.radar_detections + g.reports + g.tracked_cycles, 0);
  EXPECT_TRUE(std::isnan(g.position_rmse));
}

TEST(Sensing, WithoutTheBlockThePlannerSeesTheTruth) {
  const Scenario sc = loadScenario(kScene2);
  ASSERT_FALSE(sc.sensing);
  auto global = makeGlobalPlanner("astar", sc.params);
  auto local = makeLocalPlanner("proposed", sc);
  Simulation sim(sc, *global, *local);
  for (int k = 0; k < 20 && !sim.done(); ++k) {
    sim.step();
    const LocalContext& c = sim.lastContext();
    ASSERT_EQ(c.ships.size(), sc.ships.size());
    for (std::size_t i = 0; i < sc.ships.size(); ++i) {
      EXPECT_EQ(c.ships[i].position, sc.ships[i].at(c.t).position);
      EXPECT_EQ(c.ships[i].velocity, sc.ships[i].at(c.t).velocity);
    }
  }
  EXPECT_FALSE(sim.partial().sensing);
}

// --- the loader ---

namespace {

InputError refusal(const std::string& yaml) {
  return test_support::thrownInputError([&] { (void)fromYaml(yaml); }, yaml);
}

}  // namespace

TEST(Sensing, LoaderReadsTheBlockAndTheShipKeys) {
  std::string yaml = slurp(kScene2);
  const std::string ts1 = "{name: TS1, radius: 5.0,";
  yaml.replace(yaml.find(ts1), ts1.size(), "{name: TS1, radius: 5.0, ais: false, ais_class: B,");
  const Scenario s = fromYaml(yaml + kIssueSensing);
  ASSERT_TRUE(s.sensing);
  EXPECT_EQ(s.sensing->ais.interval, 10.0);
  EXPECT_EQ(s.sensing->ais.latency, 1.0);
  EXPECT_EQ(s.sensing->ais.position_sigma, 10.0);
  EXPECT_EQ(s.sensing->ais.velocity_sigma, 0.3);
  EXPECT_EQ(s.sensing->ais.dropout, 0.05);
  ASSERT_TRUE(s.sensing->radar);
  EXPECT_EQ(s.sensing->radar->range, 3000.0);
  EXPECT_EQ(s.sensing->radar->sweep, 2.5);
  EXPECT_EQ(s.sensing->radar->position_sigma, 15.0);
  EXPECT_EQ(s.sensing->seed, 1u);
  EXPECT_FALSE(s.ships[0].ais);
  EXPECT_EQ(s.ships[0].ais_class, AisClass::B);
  EXPECT_TRUE(s.ships[1].ais);
  EXPECT_EQ(s.ships[1].ais_class, AisClass::A);

  // Every key optional: `sensing: {}` is AIS at the defaults, interval auto, no radar.
  const Scenario d = fromYaml(slurp(kScene2) + "sensing: {}\n");
  ASSERT_TRUE(d.sensing);
  EXPECT_FALSE(d.sensing->ais.interval);
  EXPECT_FALSE(d.sensing->radar);
  EXPECT_EQ(d.sensing->ais.dropout, 0.05);
  const Scenario a = fromYaml(slurp(kScene2) + "sensing: {ais: {interval: auto}, radar: {}}\n");
  EXPECT_FALSE(a.sensing->ais.interval);
  ASSERT_TRUE(a.sensing->radar);
  EXPECT_EQ(a.sensing->radar->range, 3000.0);
  EXPECT_FALSE(loadScenario(kScene2).sensing);
}

TEST(Sensing, LoaderRefusesBadKeysAndRanges) {
  const std::string base = slurp(kScene2);
  const std::vector<std::pair<std::string, std::string>> cases{
      {"sensing: {sonar: {}}\n", "sensing"},
      {"sensing: {ais: {rate: 2}}\n", "sensing.ais"},
      {"sensing: {ais: {interval: fast}}\n", "sensing.ais.interval"},
      {"sensing: {ais: {interval: 0}}\n", "sensing.ais.interval"},
      {"sensing: {ais: {latency: -1}}\n", "sensing.ais.latency"},
      {"sensing: {ais: {position_sigma: -0.1}}\n", "sensing.ais.position_sigma"},
      {"sensing: {ais: {velocity_sigma: .nan}}\n", "sensing.ais.velocity_sigma"},
      {"sensing: {ais: {dropout: 1.5}}\n", "sensing.ais.dropout"},
      {"sensing: {radar: {range: 0}}\n", "sensing.radar.range"},
      {"sensing: {radar: {sweep: 0}}\n", "sensing.radar.sweep"},
      {"sensing: {radar: {beam: 1}}\n", "sensing.radar"},
      {"sensing: {seed: -1}\n", "sensing.seed"},
      {"sensing: [1]\n", "sensing"},
  };
  for (const auto& [text, key] : cases) {
    const InputError e = refusal(base + text);
    EXPECT_EQ(e.key().substr(0, key.size()), key) << text << " -> " << e.what();
    EXPECT_EQ(e.file(), "test.yaml");
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
  }
  std::string yaml = base;
  const std::string ts1 = "{name: TS1, radius: 5.0,";
  const auto at = yaml.find(ts1);
  EXPECT_EQ(refusal(std::string(yaml).replace(at, ts1.size(), ts1 + " ais: yes,")).key(), "ships[0].ais");
  EXPECT_EQ(refusal(std::string(yaml).replace(at, ts1.size(), ts1 + " ais_class: C,")).key(), "ships[0].ais_class");
}

// --- end to end ---

TEST(Sensing, Scene2UnderTheIssuesSensingReachesTheGoalWithoutCollision) {
  const Scenario sc = fromYaml(slurp(kScene2) + kIssueSensing);
  test_support::NamedRun run;
  run.scenario = &sc;
  run.options.seed = 1;
  const SimResult r = test_support::simulate(run);
  EXPECT_TRUE(r.reached_goal) << r.message;
  EXPECT_EQ(r.collisions, 0);
  ASSERT_TRUE(r.sensing);
  const nlohmann::json j = simResultToJson(r, &sc, SimJsonOptions{false});
  ASSERT_TRUE(j.contains("sensing"));
  const auto& s = j["sensing"];
  EXPECT_EQ(s["settings"]["ais"]["interval"], 10.0);
  EXPECT_EQ(s["settings"]["radar"]["range"], 3000.0);
  EXPECT_EQ(s["settings"]["seed"], 1);
  EXPECT_FALSE(s.contains("compute_time"));
  ASSERT_EQ(s["ships"].size(), 3u);
  for (const auto& ship : s["ships"]) {
    EXPECT_GT(ship["reports"].get<long>(), 5) << ship.dump();
    EXPECT_GT(ship["radar_detections"].get<long>(), 20) << ship.dump();
    EXPECT_GT(ship["tracked_cycles"].get<long>(), 100) << ship.dump();
    const double rmse = ship["position_rmse"].get<double>();
    // Filtered AIS and radar: well below one report's 14 m rms error, never zero.
    EXPECT_GT(rmse, 0.5) << ship.dump();
    EXPECT_LT(rmse, 14.0) << ship.dump();
    EXPECT_GE(ship["max_position_error"].get<double>(), rmse);
    // A track begun by radar is at rest until the first AIS report (up to 11 s): that start
    // dominates; a tracker that never learnt the velocity would be at the ships' 5 m/s.
    EXPECT_LT(ship["velocity_rmse"].get<double>(), 2.5) << ship.dump();
  }
  // Without the block, no sensing object.
  const Scenario plain = loadScenario(kScene2);
  EXPECT_FALSE(simResultToJson(SimResult{}, &plain, SimJsonOptions{false}).contains("sensing"));
}
