#include "usvplan/live/units.hpp"

#include <algorithm>
#include <limits>

namespace usvplan::live {

namespace {
constexpr double kDegPerRad = 180.0 / kPi;
constexpr double kRadPerDeg = kPi / 180.0;
}  // namespace

double wrapDegrees(double deg) {
  double w = std::fmod(deg, 360.0);
  if (w < 0.0) w += 360.0;
  if (w >= 360.0) w = 0.0;  // -1e-17 + 360 rounds to 360
  return w;
}

double bearingToHeading(double bearing_deg, double east_angle) {
  return wrapAngle(east_angle + kPi / 2.0 - bearing_deg * kRadPerDeg);
}

double headingToBearing(double heading_rad, double east_angle) {
  return wrapDegrees(90.0 - (heading_rad - east_angle) * kDegPerRad);
}

double yawRateToTurnRate(double r_rad_s) { return -r_rad_s * kDegPerRad; }
double turnRateToYawRate(double turn_deg_s) { return -turn_deg_s * kRadPerDeg; }

namespace ais {

std::optional<double> speedToMps(unsigned raw) {
  if (raw >= kSpeedNotAvailable) return std::nullopt;
  return knotsToMps(raw / 10.0);
}

unsigned mpsToSpeed(std::optional<double> mps) {
  if (!mps || !std::isfinite(*mps)) return kSpeedNotAvailable;
  const double tenths = std::round(mpsToKnots(*mps) * 10.0);
  return static_cast<unsigned>(std::clamp(tenths, 0.0, static_cast<double>(kSpeedFastMover)));
}

std::optional<double> latitudeToDegrees(int raw) {
  if (raw == kLatNotAvailable || raw > 90 * 600000 || raw < -90 * 600000) return std::nullopt;
  return raw / 600000.0;
}

std::optional<double> longitudeToDegrees(int raw) {
  if (raw == kLonNotAvailable || raw > 180 * 600000 || raw < -180 * 600000) return std::nullopt;
  return raw / 600000.0;
}

int degreesToLatitude(std::optional<double> deg) {
  if (!deg || !std::isfinite(*deg) || std::abs(*deg) > 90.0) return kLatNotAvailable;
  return static_cast<int>(std::lround(*deg * 600000.0));
}

int degreesToLongitude(std::optional<double> deg) {
  if (!deg || !std::isfinite(*deg) || std::abs(*deg) > 180.0) return kLonNotAvailable;
  return static_cast<int>(std::lround(*deg * 600000.0));
}

std::optional<double> courseToDegrees(unsigned raw) {
  if (raw >= kCourseNotAvailable) return std::nullopt;
  return raw / 10.0;
}

unsigned degreesToCourse(std::optional<double> deg) {
  if (!deg || !std::isfinite(*deg)) return kCourseNotAvailable;
  const auto tenths = static_cast<unsigned>(std::lround(wrapDegrees(*deg) * 10.0));
  return tenths >= 3600 ? 0 : tenths;  // 359.96° rounds to 360.0° = 0
}

std::optional<double> headingToDegrees(unsigned raw) {
  if (raw >= 360) return std::nullopt;  // 511 = not available; 360-510 are not headings
  return static_cast<double>(raw);
}

unsigned degreesToHeading(std::optional<double> deg) {
  if (!deg || !std::isfinite(*deg)) return kHeadingNotAvailable;
  const auto whole = static_cast<unsigned>(std::lround(wrapDegrees(*deg)));
  return whole >= 360 ? 0 : whole;
}

std::optional<double> turnToDegreesPerMinute(int raw) {
  if (raw <= -128 || raw >= 128) return std::nullopt;
  if (raw == 127) return std::numeric_limits<double>::infinity();
  if (raw == -127) return -std::numeric_limits<double>::infinity();
  const double root = raw / 4.733;
  return raw < 0 ? -root * root : root * root;
}

int degreesPerMinuteToTurn(std::optional<double> deg_per_min) {
  if (!deg_per_min || std::isnan(*deg_per_min)) return kTurnNotAvailable;
  if (std::isinf(*deg_per_min)) return *deg_per_min > 0 ? 127 : -127;
  const double raw = std::round(4.733 * std::sqrt(std::abs(*deg_per_min)));
  const int magnitude = static_cast<int>(std::min(raw, 126.0));
  return *deg_per_min < 0 ? -magnitude : magnitude;
}

std::optional<double> draughtToMetres(unsigned raw) {
  if (raw == 0) return std::nullopt;
  return raw / 10.0;
}

unsigned metresToDraught(std::optional<double> m) {
  if (!m || !std::isfinite(*m) || *m <= 0.0) return 0;
  return static_cast<unsigned>(std::min(std::round(*m * 10.0), 255.0));
}

std::optional<double> lengthFromDimensions(unsigned to_bow, unsigned to_stern) {
  if (to_bow == 0 && to_stern == 0) return std::nullopt;
  return static_cast<double>(to_bow) + static_cast<double>(to_stern);
}

std::optional<double> beamFromDimensions(unsigned to_port, unsigned to_starboard) {
  if (to_port == 0 && to_starboard == 0) return std::nullopt;
  return static_cast<double>(to_port) + static_cast<double>(to_starboard);
}

}  // namespace ais

}  // namespace usvplan::live
