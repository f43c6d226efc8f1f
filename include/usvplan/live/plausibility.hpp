#pragma once
// Plausibility of what gpsd reports: a fix or an AIS target that cannot be right (a NaN, a
// position off the globe, a jump of kilometres, a speed beyond the vessel's) is discarded with
// a one-line reason, before it reaches the planner. docs/live.md gives the limits.
//
// Positions are compared by great-circle distance (haversine, mean Earth radius 6 371 008.8 m);
// no projection is needed, so the filter works before the scenario's origin is known.
#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "usvplan/live/reports.hpp"

namespace usvplan::live {

struct PlausibilityLimits {
  double vessel_speed{0};     ///< the vessel's top speed through the water, m/s (the scenario's vessel max speed)
  double speed_factor{1.5};   ///< allowance for current, wind and the receiver's noise on top of it
  double speed_margin{2.0};   ///< m/s, added after the factor (a slow vessel in a strong tide)
  double max_jump{1000.0};    ///< m: no fix may lie further than this from the previous accepted one
  double position_noise{30.0};  ///< m allowed besides max_speed() × elapsed time (GNSS noise, multipath)
  /// s: with no fix accepted for this long, the next well-formed one is taken as a new
  /// reference whatever its distance (recovery from a bad reference, or after a long outage).
  double reanchor_after{30.0};

  /// The fastest the vessel can plausibly move over ground, m/s: vessel_speed × speed_factor + speed_margin.
  double maxSpeed() const { return vessel_speed * speed_factor + speed_margin; }
};

/// The AIS targets' limits: other ships, so not the own vessel's speed.
struct AisPlausibilityLimits {
  double max_speed{35.0};        ///< m/s over ground (68 knots: beyond any ship but a racing craft)
  double max_jump{5000.0};       ///< m between two position reports of one MMSI
  double position_noise{100.0};  ///< m
  double reanchor_after{180.0};  ///< s (class B reports as seldom as every 3 minutes)
};

struct Verdict {
  bool accepted{false};
  std::string reason;  ///< one line; for an acceptance, "" or a note such as "re-anchored after 45 s"
};

/// Great-circle distance between two positions, m.
double greatCircleDistance(LatLon a, LatLon b);

/// The own ship's fixes, one after the other.
class FixFilter {
 public:
  explicit FixFilter(PlausibilityLimits limits);

  /// Accepts the fix (it becomes the reference) or discards it with the reason. The time of a
  /// fix is its `utc` when both it and the reference have one, else its `utc_received`.
  Verdict check(const OwnFix& fix);
  /// The last accepted fix.
  const std::optional<OwnFix>& reference() const { return reference_; }
  void reset() { reference_.reset(); }
  const PlausibilityLimits& limits() const { return limits_; }

 private:
  PlausibilityLimits limits_;
  std::optional<OwnFix> reference_;
};

/// Every AIS target, by MMSI. Static reports (5, 24) are checked for a valid MMSI only.
class AisFilter {
 public:
  explicit AisFilter(AisPlausibilityLimits limits = {});

  Verdict check(const AisReport& report);
  /// Forgets the targets whose last accepted position arrived before `before` (UtcSeconds).
  void forgetOlderThan(UtcSeconds before);
  std::size_t targets() const { return last_.size(); }

 private:
  struct Last {
    LatLon position;
    UtcSeconds utc_received;
  };
  AisPlausibilityLimits limits_;
  std::map<std::uint32_t, Last> last_;
};

}  // namespace usvplan::live
