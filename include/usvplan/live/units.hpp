#pragma once
// Navigation units in one place: every conversion between usvplan's frame and the units of the
// protocols the live mode speaks goes through a function here, and nowhere else.
//
//  usvplan (core/vec2.hpp, vessel/model.hpp): headings and courses in radians counter-clockwise
//    from the scenario's x axis (east), speeds in m/s, yaw rates in rad/s counter-clockwise
//    positive (r < 0 turns to starboard).
//  NMEA 0183 v4.x and ITU-R M.1371-5 (AIS): bearings, courses and headings in degrees clockwise
//    from true north, speeds in knots, rate of turn positive to starboard.
//  AIS raw fields (ITU-R M.1371-5, Table 49 and friends; what gpsd reports unscaled): SOG in
//    1/10 knot, latitude and longitude in 1/10000 minute (= 1/600000 degree), COG in 1/10
//    degree, true heading in whole degrees, each with a "not available" code.
#include <cmath>
#include <cstdint>
#include <optional>

#include "usvplan/core/vec2.hpp"

namespace usvplan::live {

constexpr double kMetresPerNauticalMile = 1852.0;
/// One knot in m/s (1852 m per hour).
constexpr double kKnot = 1852.0 / 3600.0;

constexpr double knotsToMps(double knots) { return knots * kKnot; }
constexpr double mpsToKnots(double mps) { return mps / kKnot; }

/// Wraps degrees to [0, 360).
double wrapDegrees(double deg);

/// A true bearing (degrees clockwise from true north) as a usvplan heading (radians
/// counter-clockwise from the scenario's x axis, in (-pi, pi]). `east_angle` is the angle from
/// the scenario's x axis to true east at the place (LocalProjection::eastAngle: the meridian
/// convergence, 0 on the origin's meridian); with it the conversion is exact off the meridian too.
double bearingToHeading(double bearing_deg, double east_angle = 0.0);
/// The inverse of bearingToHeading: a usvplan heading as a true bearing in [0, 360).
double headingToBearing(double heading_rad, double east_angle = 0.0);

/// A usvplan yaw rate (rad/s, counter-clockwise positive) as a turn rate in degrees per second,
/// positive to starboard (the sign of NMEA ROT and of AIS rate of turn).
double yawRateToTurnRate(double r_rad_s);
/// The inverse of yawRateToTurnRate.
double turnRateToYawRate(double turn_deg_s);

/// AIS raw fields ↔ SI and degrees (ITU-R M.1371-5 §3.3, Table 49 for message 1; the same codes
/// in messages 18, 19, 5 and 24). Decoders return nullopt for "not available" and for codes
/// outside the field's range; encoders take nullopt as "not available" and clamp to the range.
namespace ais {

constexpr unsigned kSpeedNotAvailable = 1023;    ///< SOG: 1023 = not available
constexpr unsigned kSpeedFastMover = 1022;       ///< SOG: 1022 = 102.2 knots or more
constexpr int kLonNotAvailable = 181 * 600000;   ///< 0x6791AC0
constexpr int kLatNotAvailable = 91 * 600000;    ///< 0x3412140
constexpr unsigned kCourseNotAvailable = 3600;   ///< COG: 3600 = not available
constexpr unsigned kHeadingNotAvailable = 511;   ///< true heading: 511 = not available
constexpr int kTurnNotAvailable = -128;          ///< ROT: -128 (0x80) = not available
constexpr unsigned kSecondNotAvailable = 60;     ///< time stamp: 60 = not available (61-63 other codes)

/// SOG, 1/10 knot → m/s (1022, "102.2 knots or more", gives 102.2 knots).
std::optional<double> speedToMps(unsigned raw);
/// m/s → SOG in 1/10 knot, rounded, at most 1022.
unsigned mpsToSpeed(std::optional<double> mps);
/// Latitude, 1/10000 minute → degrees (91° = not available; beyond ±90° is nullopt too).
std::optional<double> latitudeToDegrees(int raw);
/// Longitude, 1/10000 minute → degrees (181° = not available; beyond ±180° is nullopt too).
std::optional<double> longitudeToDegrees(int raw);
/// Degrees → 1/10000 minute, rounded; nullopt or out of range → the not-available code.
int degreesToLatitude(std::optional<double> deg);
int degreesToLongitude(std::optional<double> deg);
/// COG, 1/10 degree → degrees true.
std::optional<double> courseToDegrees(unsigned raw);
/// Degrees true → COG in 1/10 degree (wrapped into [0, 360), rounded).
unsigned degreesToCourse(std::optional<double> deg);
/// True heading, whole degrees (0-359; 511 = not available).
std::optional<double> headingToDegrees(unsigned raw);
unsigned degreesToHeading(std::optional<double> deg);
/// Rate of turn: ROT_AIS = 4.733·sqrt(ROT_sensor) in degrees per minute, sign kept, positive to
/// starboard. ±127 = turning faster than 5° in 30 s with no turn indicator: ±infinity here.
/// -128 (or 128, as some decoders print the 8-bit field) = not available.
std::optional<double> turnToDegreesPerMinute(int raw);
/// Degrees per minute → ROT_AIS in -126..126 (±infinity → ±127; nullopt → -128).
int degreesPerMinuteToTurn(std::optional<double> deg_per_min);
/// Draught in 1/10 m (message 5; 0 = not available) → metres.
std::optional<double> draughtToMetres(unsigned raw);
unsigned metresToDraught(std::optional<double> m);
/// Ship length and beam from the reference point's distances (messages 5, 19, 24B: to bow and
/// stern 0-511 m, to port and starboard 0-63 m); both parts 0 = not available.
std::optional<double> lengthFromDimensions(unsigned to_bow, unsigned to_stern);
std::optional<double> beamFromDimensions(unsigned to_port, unsigned to_starboard);

}  // namespace ais

}  // namespace usvplan::live
