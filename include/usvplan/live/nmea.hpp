#pragma once
// NMEA 0183 sentences (NMEA 0183 v4.10 / IEC 61162-1): the checksum, encoders for the own
// ship's GGA, RMC, VTG and HDT (what `usvplan hil` sends to gpsd), for APB (what the live mode
// sends the autopilot) and for usvplan's proprietary speed demand $PUSVS, and a tolerant
// parser that rejects garbage with a one-line reason and never throws.
//
// Units at this interface are the protocol's: latitude and longitude in degrees (WGS84, north
// and east positive), courses, bearings and headings in degrees clockwise from true north,
// speeds in knots (own-ship sentences) or m/s ($PUSVS), time as UtcSeconds (data/geo.hpp).
// Conversions to usvplan's frame live in live/units.hpp. docs/live.md documents every field.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "usvplan/data/geo.hpp"

namespace usvplan::live {

/// A value or the one-line reason there is none. Parsers return it instead of throwing.
template <class T>
struct Parsed {
  std::optional<T> value;
  std::string error;  ///< empty when value is set

  explicit operator bool() const { return value.has_value(); }
  const T& operator*() const { return *value; }
  const T* operator->() const { return &*value; }
  static Parsed fail(std::string why) { return {std::nullopt, std::move(why)}; }
};

/// NMEA 0183 checksum: the XOR of every character of `body`, the text between the start
/// delimiter ('$' or '!') and the '*'.
std::uint8_t nmeaChecksum(std::string_view body);
/// A whole sentence: start + body + '*' + two upper-case hex digits + "\r\n".
std::string nmeaSentence(char start, std::string_view body);

/// The longest sentence NMEA 0183 allows: 82 characters from the start delimiter to the
/// <CR><LF> inclusive (so 80 without them).
constexpr std::size_t kNmeaMaxLength = 82;

// ---------------------------------------------------------------------------------------------
// Own-ship sentences (a GNSS receiver and a heading sensor, as `hil` pretends to be)

struct OwnShipNmea {
  UtcSeconds utc{0};       ///< time of the fix
  double lat{0}, lon{0};   ///< degrees, WGS84
  double sog_knots{0};     ///< speed over ground, knots
  double cog_deg{0};       ///< course over ground, degrees true
  double heading_deg{0};   ///< true heading (HDT), degrees
  int quality{1};          ///< GGA fix quality: 0 invalid, 1 GPS, 2 DGPS, … (4.10 Table)
  int satellites{8};       ///< GGA satellites in use
  double hdop{1.0};        ///< GGA horizontal dilution of precision
  double altitude{0};      ///< GGA antenna altitude above mean sea level, m
  char faa_mode{'A'};      ///< RMC/VTG mode indicator: A autonomous, D differential, E dead reckoning, N not valid
};

/// $--GGA,hhmmss.ss,ddmm.mmmmm,N,dddmm.mmmmm,E,q,ss,h.h,a.a,M,0.0,M,,*hh. Throws usvplan::Error
/// for a non-finite or out-of-range latitude, longitude or time (no sentence can carry them).
std::string encodeGga(const OwnShipNmea& s, std::string_view talker = "GP");
/// $--RMC,hhmmss.ss,A,lat,N,lon,E,sog,cog,ddmmyy,,,m*hh (status A, magnetic variation empty,
/// mode indicator; the v2.3–v4.00 layout, without v4.10's navigational status, which gpsd and
/// every reader accept). Throws like encodeGga.
std::string encodeRmc(const OwnShipNmea& s, std::string_view talker = "GP");
/// $--VTG,cog,T,,M,sog,N,kmh,K,m*hh (magnetic course empty). Throws for non-finite values.
std::string encodeVtg(const OwnShipNmea& s, std::string_view talker = "GP");
/// $--HDT,h.h,T*hh. Talker "GP" (a GNSS compass) by default: gpsd 3.22's packet lexer drops
/// the gyro talker "HE" without a word, so a heading sent as $HEHDT never reaches a client.
std::string encodeHdt(const OwnShipNmea& s, std::string_view talker = "GP");

// ---------------------------------------------------------------------------------------------
// Autopilot sentences (what the live mode commands)

/// APB, "heading/track controller (autopilot) sentence B". docs/live.md gives each field.
struct ApbFields {
  bool valid{true};                    ///< fields 1-2: A,A when the data are valid; V,V when not
  double cross_track_error_m{0};       ///< fields 3-5: signed, + = the vessel is right of the track (steer left); sent in nautical miles
  bool arrival_circle_entered{false};  ///< field 6: A = entered, V = not
  bool perpendicular_passed{false};    ///< field 7: A = passed the perpendicular at the destination, V = not
  double bearing_origin_to_destination{0};  ///< fields 8-9: degrees true (T)
  std::string destination_id;          ///< field 10: the waypoint's name (up to 10 characters; longer is cut)
  double bearing_to_destination{0};    ///< fields 11-12: present position to destination, degrees true
  double heading_to_steer{0};          ///< fields 13-14: degrees true: what the autopilot steers
  char mode{'A'};                      ///< field 15 (NMEA 2.3+): A autonomous, D differential, E estimated, M manual, S simulator, N not valid
};
/// $--APB,…*hh. Throws usvplan::Error for a non-finite value.
std::string encodeApb(const ApbFields& f, std::string_view talker = "IN");

/// The mode of a $PUSVS speed demand.
enum class DemandMode : char {
  Autonomous = 'A',  ///< the planner's demand: follow it
  SafeState = 'S',   ///< the planner is in its documented safe state; the demand is that state's
  Void = 'V',        ///< no valid demand: the autopilot applies its own failsafe
};

/// usvplan's proprietary speed and turn-rate demand (manufacturer mnemonic "USV", sentence "S"):
/// $PUSVS,<speed m/s>,<turn rate deg/s>,<mode>,<hhmmss.ss>*hh. docs/live.md documents it.
struct SpeedDemand {
  double speed{0};      ///< surge speed demand through the water, m/s (>= 0), 2 decimals
  double turn_rate{0};  ///< yaw-rate demand, degrees per second, positive to starboard, 2 decimals
  DemandMode mode{DemandMode::Autonomous};
  UtcSeconds utc{0};    ///< time of the fix the demand answers (the autopilot can refuse stale ones)
};
/// Throws usvplan::Error for a non-finite value.
std::string encodeSpeedDemand(const SpeedDemand& d);

// ---------------------------------------------------------------------------------------------
// Parsing

struct NmeaSentence {
  char start{'$'};          ///< '$' (parametric) or '!' (encapsulated, as AIVDM)
  std::string address;      ///< the address field: "GPGGA", "AIVDM", "PUSVS"
  std::string talker;       ///< "GP", "AI", …; "P" for a proprietary sentence
  std::string formatter;    ///< "GGA", "VDM", …; for a proprietary sentence the rest ("USVS")
  std::vector<std::string> fields;  ///< the data fields after the address, without the checksum
  bool had_checksum{false};

  bool proprietary() const { return talker == "P"; }
  /// Field i (0 = the first after the address), or "" when there are fewer fields.
  const std::string& field(std::size_t i) const;
};

struct NmeaParseOptions {
  bool require_checksum{true};
  std::size_t max_length{kNmeaMaxLength};  ///< with <CR><LF>; longer lines are refused
};

/// Parses one line (trailing <CR>/<LF> and spaces ignored; a leading IEC 61162-450 tag block
/// "\…\" skipped). Refuses, with the reason, an empty line, a wrong start delimiter, an oversized
/// line, a byte outside printable ASCII, a reserved character in the body, a missing, malformed
/// or wrong checksum, text after the checksum and an address that is not talker + formatter.
Parsed<NmeaSentence> parseNmea(std::string_view line, const NmeaParseOptions& options = {});

/// The lines of a datagram or buffer (split at <LF>, <CR> or both; empty lines dropped).
std::vector<std::string_view> splitNmeaLines(std::string_view text);

/// The fields of an APB (any talker) back, for `hil` and the tests.
Parsed<ApbFields> decodeApb(const NmeaSentence& s);
/// The fields of a $PUSVS back. The time of day is resolved to the day of `reference` (the
/// instant nearest to it), since the sentence carries no date.
Parsed<SpeedDemand> decodeSpeedDemand(const NmeaSentence& s, UtcSeconds reference);

/// NMEA time and date text of an instant: "hhmmss.ss" (rounded to 1/100 s) and "ddmmyy".
std::string nmeaTime(UtcSeconds t);
std::string nmeaDate(UtcSeconds t);

}  // namespace usvplan::live
