#pragma once
// Geographic referencing in space and time. Space: a local projection (PROJ) about the
// scenario's `origin: {lat, lon}` maps WGS84 latitude/longitude to the scenario frame — x east,
// y north, metres, origin at (0, 0) — and back. Time: UTC instants as seconds since
// 1970-01-01T00:00:00Z, parsed from ISO 8601 text and from CF time units
// ("hours since 1950-01-01").
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "usvplan/core/vec2.hpp"
#include "usvplan/scenario/scenario.hpp"

namespace usvplan {

struct LatLon {
  double lat{0}, lon{0};  ///< degrees, WGS84
};

enum class ProjectionKind {
  /// Transverse Mercator with its central meridian through the origin: conformal, scale error
  /// below 0.1% within about 45 km east or west of the origin (k = 1 + x²/(2R²)).
  TransverseMercator,
  /// Azimuthal equidistant about the origin: distances and bearings from the origin are exact.
  AzimuthalEquidistant,
};

/// A local map projection about `origin`. Thread-safe: every call takes an internal lock
/// (PROJ objects are not re-entrant), so bulk work should use the vector overloads.
class LocalProjection {
 public:
  explicit LocalProjection(GeoOrigin origin, ProjectionKind kind = ProjectionKind::TransverseMercator);
  ~LocalProjection();
  LocalProjection(const LocalProjection& other);
  LocalProjection& operator=(const LocalProjection& other);
  LocalProjection(LocalProjection&&) noexcept;
  LocalProjection& operator=(LocalProjection&&) noexcept;

  /// Latitude/longitude (degrees) → scenario metres. Longitudes are taken modulo 360.
  Vec2 toLocal(LatLon g) const;
  std::vector<Vec2> toLocal(const std::vector<LatLon>& g) const;
  /// Scenario metres → latitude/longitude (longitude in (-180, 180]).
  LatLon toLatLon(Vec2 p) const;
  std::vector<LatLon> toLatLon(const std::vector<Vec2>& p) const;
  /// Angle (rad, counter-clockwise) from the scenario's x axis to true east at `p`: the
  /// meridian convergence, 0 on the origin's meridian. Turns an (east, north) vector such as a
  /// current given on a latitude/longitude grid into the scenario frame.
  double eastAngle(Vec2 p) const;

  GeoOrigin origin() const { return origin_; }
  ProjectionKind kind() const { return kind_; }
  /// The PROJ definition used, e.g. "+proj=tmerc +lat_0=59.9 +lon_0=10.6 +ellps=WGS84 +units=m".
  const std::string& definition() const { return definition_; }

 private:
  struct Impl;
  GeoOrigin origin_;
  ProjectionKind kind_;
  std::string definition_;
  std::unique_ptr<Impl> impl_;
};

/// Convenience for outputs (CLI, JSON): scenario metres → latitude/longitude about `origin`
/// with the default projection. Builds a projection per call: for many points use
/// LocalProjection.
LatLon toLatLon(const GeoOrigin& origin, Vec2 p);

/// Seconds since 1970-01-01T00:00:00Z.
using UtcSeconds = double;

/// Parses "YYYY-MM-DD", "YYYY-MM-DDThh:mm[:ss[.fff]]" with 'T' or ' ' between date and time,
/// '-' or '/' between date fields, and an optional "Z" or "+hh:mm"/"-hh:mm" offset (none =
/// UTC). Proleptic Gregorian calendar. Returns nullopt when the text is not such a time.
std::optional<UtcSeconds> parseUtcTime(const std::string& text);
/// "2024-01-01T06:00:00Z" (fractions of a second kept to milliseconds when present).
std::string formatUtcTime(UtcSeconds t);

/// CF time units "UNIT since REFERENCE": a value v means reference + v·seconds_per_unit.
struct CfTimeUnits {
  double seconds_per_unit{1};
  UtcSeconds reference{0};
};
/// Parses CF units such as "hours since 1950-01-01", "seconds since 2024-01-01 00:00:00",
/// "days since 1970-01-01T00:00:00Z" (units: seconds/s/sec, minutes/min, hours/h/hr,
/// days/d, each singular or plural). nullopt when not recognisable.
std::optional<CfTimeUnits> parseCfTimeUnits(const std::string& units);

}  // namespace usvplan
