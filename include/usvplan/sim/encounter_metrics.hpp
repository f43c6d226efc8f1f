#pragma once
// Encounter metrics over a run, per ship: the closest point of approach (CPA, centre to
// centre), when it happened (t_cpa), the hull gap then, and the side of the own ship the other
// was on at that moment. Judged continuously: within each step both move linearly, so the
// CPA between samples is found exactly (collision.hpp's closestApproach).
//
// Side at CPA, from the relative bearing b of the other ship off the own heading
// (counter-clockwise positive): "ahead" for |b| < 22.5 deg, "astern" for |b| > 157.5 deg,
// otherwise "port" (b > 0) or "starboard" (b < 0). A head-on pass port to port (Rule 14) ends
// "port"; a ship that the own vessel passes astern of ends on the side it crossed to.
#include <string>
#include <vector>

#include "usvplan/env/traffic.hpp"
#include "usvplan/sim/sim_result.hpp"
#include "usvplan/vessel/model.hpp"

namespace usvplan {

/// "ahead", "astern", "port" or "starboard" for a relative bearing (rad, CCW from the bow).
std::string sideOfBearing(double bearing);

class EncounterTracker {
 public:
  EncounterTracker(const ShipTraffic& ships, double own_radius);
  /// One step: the own ship goes from own0 to own1 while the ships go from ships0 to ships1
  /// (same order as the traffic) between t and t + dt.
  void update(double t, double dt, const VesselState& own0, const VesselState& own1,
              const std::vector<ShipState>& ships0, const std::vector<ShipState>& ships1);
  /// CPA, time and side per ship; type "unclassified" and compliant = true until the simulator
  /// runs the COLREGs judge over the whole run (local/colregs.hpp judgeEncounters).
  std::vector<EncounterRecord> records() const;
  /// Per ship: the smallest hull-to-hull gap (centre distance minus both radii; < 0 = overlap).
  std::vector<std::pair<std::string, double>> closestGaps() const;

 private:
  struct Best {
    std::string name;
    double radius{0};
    double cpa{-1};
    double t_cpa{0};
    double bearing{0};
  };
  std::vector<Best> best_;
  double own_radius_;
};

}  // namespace usvplan
