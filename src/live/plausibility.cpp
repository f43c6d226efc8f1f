#include "usvplan/live/plausibility.hpp"

#include <cmath>

#include <fmt/format.h>

#include "usvplan/core/vec2.hpp"

namespace usvplan::live {

namespace {

constexpr double kEarthRadius = 6371008.8;  // m, IUGG mean radius

std::string distanceText(double m) {
  return m >= 1000.0 ? fmt::format("{:.1f} km", m / 1000.0) : fmt::format("{:.0f} m", m);
}

// Why a position cannot be a position, or "".
std::string badPosition(double lat, double lon) {
  if (std::isnan(lat) || std::isnan(lon)) return fmt::format("{} is NaN", std::isnan(lat) ? "latitude" : "longitude");
  if (!std::isfinite(lat) || !std::isfinite(lon)) return "a position at infinity";
  if (std::abs(lat) > 90.0) return fmt::format("latitude {} is beyond ±90°", lat);
  if (std::abs(lon) > 180.0) return fmt::format("longitude {} is beyond ±180°", lon);
  return {};
}

// Why moving `d` metres in `dt` seconds is impossible at `speed`, or "".
std::string badJump(double d, double dt, double speed, double noise, double max_jump) {
  if (d > max_jump) return fmt::format("a jump of {} (more than the {} allowed)", distanceText(d), distanceText(max_jump));
  const double allowed = speed * std::max(dt, 0.0) + noise;
  if (d > allowed)
    return fmt::format("a jump of {} in {:.1f} s (at most {}: {:.1f} m/s for {:.1f} s + {:.0f} m)", distanceText(d), dt,
                       distanceText(allowed), speed, std::max(dt, 0.0), noise);
  return {};
}

}  // namespace

double greatCircleDistance(LatLon a, LatLon b) {
  const double rad = kPi / 180.0;
  const double dlat = (b.lat - a.lat) * rad, dlon = (b.lon - a.lon) * rad;
  const double s1 = std::sin(dlat / 2.0), s2 = std::sin(dlon / 2.0);
  const double h = s1 * s1 + std::cos(a.lat * rad) * std::cos(b.lat * rad) * s2 * s2;
  return 2.0 * kEarthRadius * std::asin(std::min(1.0, std::sqrt(h)));
}

FixFilter::FixFilter(PlausibilityLimits limits) : limits_(limits) {}

Verdict FixFilter::check(const OwnFix& fix) {
  if (fix.mode < 2) return {false, fmt::format("no fix (mode {})", fix.mode)};
  if (const std::string why = badPosition(fix.lat, fix.lon); !why.empty()) return {false, why};
  if (!std::isfinite(fix.utc_received)) return {false, "no arrival time"};
  const double max_speed = limits_.maxSpeed();
  if (fix.sog) {
    if (!std::isfinite(*fix.sog) || *fix.sog < 0.0) return {false, fmt::format("speed over ground {} m/s", *fix.sog)};
    if (*fix.sog > max_speed)
      return {false, fmt::format("speed over ground {:.1f} m/s, beyond the vessel's {:.1f} m/s", *fix.sog, max_speed)};
  }
  if (fix.cog && !std::isfinite(*fix.cog)) return {false, "course over ground is not finite"};
  if (!reference_) {
    reference_ = fix;
    return {true, {}};
  }
  const OwnFix& ref = *reference_;
  const bool fix_times = std::isfinite(fix.utc) && std::isfinite(ref.utc);
  const double dt = fix_times ? fix.utc - ref.utc : fix.utc_received - ref.utc_received;
  if (fix_times && dt < 0.0) {
    if (fix.utc_received - ref.utc_received > limits_.reanchor_after) {
      reference_ = fix;
      return {true, fmt::format("re-anchored: the clock went back {:.1f} s", -dt)};
    }
    return {false, fmt::format("{:.2f} s older than the previous fix", -dt)};
  }
  const double d = greatCircleDistance({ref.lat, ref.lon}, {fix.lat, fix.lon});
  if (const std::string why = badJump(d, dt, max_speed, limits_.position_noise, limits_.max_jump); !why.empty()) {
    const double since = fix.utc_received - ref.utc_received;
    if (since > limits_.reanchor_after) {
      reference_ = fix;
      return {true, fmt::format("re-anchored after {:.0f} s without an accepted fix ({})", since, why)};
    }
    return {false, why};
  }
  reference_ = fix;
  return {true, {}};
}

AisFilter::AisFilter(AisPlausibilityLimits limits) : limits_(limits) {}

Verdict AisFilter::check(const AisReport& r) {
  if (r.mmsi == 0 || r.mmsi > 999999999) return {false, fmt::format("MMSI {} is not nine digits", r.mmsi)};
  if (!std::isfinite(r.utc_received)) return {false, fmt::format("MMSI {}: no arrival time", r.mmsi)};
  if (!r.position) {
    if (r.type == 1 || r.type == 2 || r.type == 3 || r.type == 18 || r.type == 19)
      return {false, fmt::format("MMSI {}: position not available", r.mmsi)};
    return {true, {}};  // static and voyage data
  }
  const LatLon p = *r.position;
  if (const std::string why = badPosition(p.lat, p.lon); !why.empty()) return {false, fmt::format("MMSI {}: {}", r.mmsi, why)};
  if (r.sog && (!std::isfinite(*r.sog) || *r.sog > limits_.max_speed))
    return {false, fmt::format("MMSI {}: speed over ground {:.1f} m/s, beyond {:.1f} m/s", r.mmsi, *r.sog, limits_.max_speed)};
  const auto it = last_.find(r.mmsi);
  if (it != last_.end()) {
    const double dt = r.utc_received - it->second.utc_received;
    const double d = greatCircleDistance(it->second.position, p);
    if (const std::string why = badJump(d, dt, limits_.max_speed, limits_.position_noise, limits_.max_jump); !why.empty()) {
      if (dt > limits_.reanchor_after) {
        it->second = {p, r.utc_received};
        return {true, fmt::format("MMSI {}: re-anchored after {:.0f} s ({})", r.mmsi, dt, why)};
      }
      return {false, fmt::format("MMSI {}: {}", r.mmsi, why)};
    }
  }
  last_[r.mmsi] = {p, r.utc_received};
  return {true, {}};
}

void AisFilter::forgetOlderThan(UtcSeconds before) {
  for (auto it = last_.begin(); it != last_.end();) {
    if (it->second.utc_received < before) it = last_.erase(it);
    else ++it;
  }
}

}  // namespace usvplan::live
