// The sensors and the sense stage with sensing on (sensing.hpp; docs/simulation.md, "Sensing").
#include "usvplan/sim/sensing.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <tuple>

namespace usvplan {
namespace {

/// Reports due "by t" include those due within this of t: times are sums of periods, and a
/// report due at 10 s must not wait a cycle for rounding.
constexpr double kDueSlack = 1e-9;

/// Random streams of sensing.seed: one per ship and sensor, independent of each other.
constexpr std::uint64_t aisStream(std::size_t ship) { return 2 * static_cast<std::uint64_t>(ship); }
constexpr std::uint64_t radarStream(std::size_t ship) { return 2 * static_cast<std::uint64_t>(ship) + 1; }

}  // namespace

double aisReportInterval(AisClass ais_class, double speed) {
  const double knots = speed / kMetresPerSecondPerKnot;
  if (ais_class == AisClass::B) return knots <= 2.0 ? 180.0 : 30.0;
  if (knots <= 3.0) return 180.0;
  if (knots <= 14.0) return 10.0;
  if (knots <= 23.0) return 6.0;
  return 2.0;
}

SensorModel::SensorModel(const SensingSpec& spec, const ShipTraffic& ships)
    : spec_(spec), ships_(&ships), counts_(ships.size()) {
  ais_.reserve(ships.size());
  for (std::size_t i = 0; i < ships.size(); ++i) {
    Ais a{Rng::stream(spec.seed, aisStream(i))};
    // A phase within the first interval, so that ships do not report in lockstep.
    const double first = spec.ais.interval ? *spec.ais.interval
                                           : aisReportInterval(ships[i].ais_class, ships[i].at(0.0).velocity.norm());
    a.phase = a.next = a.rng.uniform() * first;
    ais_.push_back(std::move(a));
  }
  if (spec.radar) {
    radar_.reserve(ships.size());
    for (std::size_t i = 0; i < ships.size(); ++i) {
      Radar r{Rng::stream(spec.seed, radarStream(i))};
      r.phase = r.rng.uniform() * spec.radar->sweep;  // where the ship lies in the antenna's turn
      radar_.push_back(std::move(r));
    }
  }
}

double SensorModel::nextAis(std::size_t i, const Ais& a) const {
  if (spec_.ais.interval) return a.phase + static_cast<double>(a.k) * *spec_.ais.interval;
  const Ship& ship = (*ships_)[i];
  return a.next + aisReportInterval(ship.ais_class, ship.at(a.next).velocity.norm());
}

void SensorModel::receive(double t, Vec2 own, std::vector<ShipReport>& out) {
  const std::size_t first = out.size();
  const AisSensingSpec& A = spec_.ais;
  for (std::size_t i = 0; i < ships_->size(); ++i) {
    const Ship& ship = (*ships_)[i];
    if (!ship.ais) continue;
    Ais& a = ais_[i];
    while (a.next + A.latency <= t + kDueSlack) {
      // Always the same five draws per report, lost or not: the stream stays in step.
      const bool lost = a.rng.uniform() < A.dropout;
      const double nx = a.rng.normal(), ny = a.rng.normal(), nvx = a.rng.normal(), nvy = a.rng.normal();
      ++counts_[i].ais_scheduled;
      if (lost) {
        ++counts_[i].ais_lost;
      } else {
        const ShipState s = ship.at(a.next);
        ShipReport r;
        r.ship = i;
        r.sensor = SensorKind::Ais;
        r.t_valid = a.next;
        r.t_received = a.next + A.latency;
        r.position = s.position + Vec2{nx, ny} * A.position_sigma;
        r.velocity = s.velocity + Vec2{nvx, nvy} * A.velocity_sigma;
        r.position_sigma = A.position_sigma;
        r.velocity_sigma = A.velocity_sigma;
        out.push_back(r);
        ++counts_[i].ais_received;
      }
      ++a.k;
      a.next = nextAis(i, a);
    }
  }
  if (spec_.radar) {
    const RadarSensingSpec& R = *spec_.radar;
    for (std::size_t i = 0; i < ships_->size(); ++i) {
      Radar& r = radar_[i];
      for (double at = r.phase + static_cast<double>(r.k) * R.sweep; at <= t + kDueSlack;
           at = r.phase + static_cast<double>(r.k) * R.sweep) {
        const double nx = r.rng.normal(), ny = r.rng.normal();
        ++r.k;
        const Vec2 p = (*ships_)[i].at(at).position;
        if (distance(p, own) > R.range) continue;
        ShipReport d;
        d.ship = i;
        d.sensor = SensorKind::Radar;
        d.t_valid = d.t_received = at;
        d.position = p + Vec2{nx, ny} * R.position_sigma;
        d.position_sigma = R.position_sigma;
        out.push_back(d);
        ++counts_[i].radar_detections;
      }
    }
  }
  std::sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end(), [](const ShipReport& a, const ShipReport& b) {
    return std::tie(a.t_received, a.t_valid, a.ship, a.sensor) < std::tie(b.t_received, b.t_valid, b.ship, b.sensor);
  });
}

SensedTraffic::SensedTraffic(const Scenario& scenario, const TrackerParams& tracker)
    : sc_(scenario), sensors_(*scenario.sensing, scenario.ships), tracker_(tracker), score_(scenario.ships.size()) {}

void SensedTraffic::sense(double t, Vec2 own, const std::vector<ShipState>& truth, std::vector<ObservedShip>& out,
                          std::vector<SimEvent>& events) {
  ++cycles_;
  inbox_.clear();
  sensors_.receive(t, own, inbox_);
  for (const ShipReport& r : inbox_) {
    const ReportUse use = tracker_.add(r);
    Score& s = score_[r.ship];
    if (use == ReportUse::Reordered) ++s.late;
    if (use == ReportUse::Discarded) ++s.discarded;
    if (use == ReportUse::Started)
      events.push_back({t, fmt::format("sensing: track of {} started ({} at t = {:.2f} s)", sc_.ships[r.ship].name,
                                       r.sensor == SensorKind::Ais ? "AIS" : "radar", r.t_valid)});
  }
  for (const std::size_t i : tracker_.dropStale(t)) {
    ++score_[i].drops;
    events.push_back({t, fmt::format("sensing: track of {} dropped (no report for {:g} s)", sc_.ships[i].name,
                                     tracker_.params().track_drop_time)});
  }
  out.clear();
  out.reserve(sc_.ships.size());
  for (std::size_t i = 0; i < sc_.ships.size(); ++i) {
    const auto e = tracker_.predict(i, t);
    if (!e) continue;
    out.push_back({sc_.ships[i].name, sc_.ships[i].radius, e->position, e->velocity, e->position_sigma, e->velocity_sigma});
    Score& s = score_[i];
    const double ep = distance(e->position, truth[i].position);
    const double ev = distance(e->velocity, truth[i].velocity);
    ++s.steps;
    s.sum_sq_position += ep * ep;
    s.sum_sq_velocity += ev * ev;
    s.max_position = std::max(s.max_position, ep);
  }
}

SensingSummary SensedTraffic::summary() const {
  SensingSummary out;
  out.spec = *sc_.sensing;
  out.tracker = tracker_.params();
  out.cycles = cycles_;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < sc_.ships.size(); ++i) {
    const ShipSensorCounts& c = sensors_.counts()[i];
    const Score& s = score_[i];
    ShipSensingRecord r;
    r.ship = sc_.ships[i].name;
    r.ais = sc_.ships[i].ais;
    r.reports = c.ais_received;
    r.lost = c.ais_lost;
    r.radar_detections = c.radar_detections;
    r.late_reports = s.late;
    r.discarded_reports = s.discarded;
    r.tracked_cycles = s.steps;
    r.track_drops = s.drops;
    const double n = static_cast<double>(s.steps);
    r.position_rmse = s.steps > 0 ? std::sqrt(s.sum_sq_position / n) : nan;
    r.velocity_rmse = s.steps > 0 ? std::sqrt(s.sum_sq_velocity / n) : nan;
    r.max_position_error = s.steps > 0 ? s.max_position : nan;
    out.ships.push_back(std::move(r));
  }
  return out;
}

}  // namespace usvplan
