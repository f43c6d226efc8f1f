#include "usvplan/sim/encounter_metrics.hpp"

#include <cmath>

#include "usvplan/sim/collision.hpp"

namespace usvplan {

std::string sideOfBearing(double bearing) {
  const double b = wrapAngle(bearing);
  if (std::abs(b) < kPi / 8.0) return "ahead";
  if (std::abs(b) > 7.0 * kPi / 8.0) return "astern";
  return b > 0.0 ? "port" : "starboard";
}

EncounterTracker::EncounterTracker(const ShipTraffic& ships, double own_radius) : own_radius_(own_radius) {
  for (const Ship& s : ships) best_.push_back({s.name, s.radius, -1.0, 0.0, 0.0});
}

void EncounterTracker::update(double t, double dt, const VesselState& own0, const VesselState& own1,
                              const std::vector<ShipState>& ships0, const std::vector<ShipState>& ships1) {
  for (std::size_t i = 0; i < best_.size() && i < ships0.size() && i < ships1.size(); ++i) {
    const Approach a = closestApproach(own0.position, own1.position, ships0[i].position, ships1[i].position);
    Best& b = best_[i];
    if (b.cpa >= 0.0 && a.distance >= b.cpa) continue;  // keep the first time of the smallest distance
    const double f = a.fraction;
    const Vec2 own = own0.position + (own1.position - own0.position) * f;
    const Vec2 other = ships0[i].position + (ships1[i].position - ships0[i].position) * f;
    const double heading = own0.heading + angleDiff(own1.heading, own0.heading) * f;
    b.cpa = a.distance;
    b.t_cpa = t + f * dt;
    b.bearing = (other - own).squaredNorm() > 0.0 ? angleDiff((other - own).angle(), heading) : 0.0;
  }
}

std::vector<EncounterRecord> EncounterTracker::records() const {
  std::vector<EncounterRecord> out;
  for (const Best& b : best_) {
    if (b.cpa < 0.0) continue;  // never observed (no step ran)
    EncounterRecord r;
    r.ship = b.name;
    r.type = "unclassified";
    r.cpa = b.cpa;
    r.t_cpa = b.t_cpa;
    r.bearing = b.bearing;
    r.side = sideOfBearing(b.bearing);
    r.compliant = true;
    out.push_back(r);
  }
  return out;
}

std::vector<std::pair<std::string, double>> EncounterTracker::closestGaps() const {
  std::vector<std::pair<std::string, double>> out;
  for (const Best& b : best_)
    if (b.cpa >= 0.0) out.emplace_back(b.name, b.cpa - b.radius - own_radius_);
  return out;
}

}  // namespace usvplan
