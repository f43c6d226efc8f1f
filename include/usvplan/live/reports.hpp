#pragma once
// The typed reports the live mode hears from gpsd (gpsd JSON protocol, gpsd 3.22: classes TPV,
// ATT and AIS), in SI units and degrees, before any projection to scenario metres. They need no
// libgps: the plausibility filter and the loop use them in every build; live/gpsd_decoder.hpp
// makes them from gpsd's JSON lines.
//
// Every line gpsd sends becomes exactly one report: a TPV an OwnFix, an ATT an OwnHeading, an
// AIS line an AisReport, anything else (VERSION, DEVICES, WATCH, SKY, …, or a line libgps could
// not read) a GpsdOther. Each keeps its JSON line and the instant it arrived, so a log of them
// can be decoded again into the same reports, bit for bit.
#include <cstdint>
#include <optional>
#include <string>
#include <variant>

#include "usvplan/data/geo.hpp"

namespace usvplan::live {

/// The own ship's fix, from a TPV report.
struct OwnFix {
  UtcSeconds utc{0};           ///< the fix's time (TPV "time"); NaN when gpsd gave none (e.g. GGA before any RMC)
  UtcSeconds utc_received{0};  ///< when the line arrived (the client's clock)
  int mode{0};                 ///< TPV "mode": 0 not seen, 1 no fix, 2 2-D, 3 3-D. Below 2 the position is meaningless
  int status{0};               ///< TPV "status" (gps.h STATUS_*: 0 unknown/none, 1 GPS, 2 DGPS, … 5 dead reckoning); 0 when absent
  double lat{0}, lon{0};       ///< degrees, WGS84; NaN when absent (gpsd passes NaN on; the plausibility filter refuses it)
  std::optional<double> cog;   ///< course over ground, degrees true (TPV "track")
  std::optional<double> sog;   ///< speed over ground, m/s (TPV "speed")
  /// True heading, degrees: the latest ATT heading if it arrived at most
  /// GpsdDecoderOptions::heading_max_age before this fix (gpsd 3.22 has no heading in TPV).
  std::optional<double> heading;
  std::string json;            ///< the gpsd line
};

/// A true heading, from an ATT report (gpsd makes one of each HDT sentence).
struct OwnHeading {
  UtcSeconds utc_received{0};
  double heading{0};  ///< degrees true
  std::string json;
};

/// An AIS report of another ship (gpsd decodes the AIVDM; unscaled raw fields converted by
/// live/units.hpp ais::). Fields a message type does not carry are absent.
struct AisReport {
  std::uint32_t mmsi{0};
  unsigned type{0};            ///< message type: 1-3 and 18-19 position, 5 and 24 static (19 both)
  UtcSeconds utc_received{0};  ///< when the line arrived (AIS carries only the second of the minute)
  std::optional<LatLon> position;  ///< degrees; absent when "not available"
  std::optional<double> sog;       ///< m/s
  std::optional<double> cog;       ///< degrees true
  std::optional<double> heading;   ///< degrees true
  std::optional<double> rot;       ///< rate of turn, degrees per minute, + = starboard (types 1-3); ±infinity = fast, no indicator
  std::optional<unsigned> nav_status;  ///< types 1-3
  std::optional<unsigned> second;      ///< UTC second of the position, 0-59
  bool accuracy{false};                ///< position accuracy flag (true = DGNSS, < 10 m)
  std::string name;            ///< types 5, 19, 24; "" when not given
  std::string callsign;        ///< types 5, 24
  std::string destination;     ///< type 5
  std::optional<unsigned> ship_type;   ///< types 5, 19, 24
  std::optional<std::uint32_t> imo;    ///< type 5
  std::optional<double> length;        ///< m, to bow + to stern (types 5, 19, 24)
  std::optional<double> beam;          ///< m, to port + to starboard
  std::optional<double> draught;       ///< m (type 5)
  std::string json;
};

/// A line that is not a fix, a heading or an AIS report: gpsd's VERSION, DEVICES, WATCH, SKY,
/// ERROR…, or a line libgps could not read (then `note` says so).
struct GpsdOther {
  UtcSeconds utc_received{0};
  std::string json_class;  ///< the line's "class", "" when it has none
  std::string note;        ///< "" for a class the live mode has no use for; why otherwise
  std::string json;
};

/// A change of the connection to gpsd.
struct GpsdLink {
  enum class Kind {
    Connected,      ///< connected and watching
    ConnectFailed,  ///< an attempt failed; the next one is `retry_in` seconds later
    Lost,           ///< the connection ended (gpsd gone, an error); the next attempt is `retry_in` later
  };
  Kind kind{Kind::Connected};
  UtcSeconds utc{0};    ///< the client's clock
  double retry_in{0};   ///< s until the next attempt (ConnectFailed, Lost)
  int attempt{0};       ///< the number of the attempt this event ends or begins (1 = the first)
  std::string message;  ///< one line: "connected to 127.0.0.1:2947", "connect to …: Connection refused"
};

using GpsdReport = std::variant<OwnFix, OwnHeading, AisReport, GpsdOther, GpsdLink>;

}  // namespace usvplan::live
