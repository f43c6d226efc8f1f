#include "usvplan/live/nmea.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

#include "usvplan/core/civil_date.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/live/units.hpp"

namespace usvplan::live {

namespace {

constexpr long long kCentisecondsPerDay = 8640000;

long long floorDiv(long long a, long long b) { return a / b - ((a % b != 0) && ((a < 0) != (b < 0)) ? 1 : 0); }

// Centiseconds since the epoch, rounded; throws for a time NMEA cannot carry.
long long centiseconds(UtcSeconds t, const char* what) {
  if (!std::isfinite(t) || std::abs(t) > 1e13) throw Error(fmt::format("{}: the time {} is not an instant", what, t));
  return std::llround(t * 100.0);
}

void requireFinite(double v, const char* sentence, const char* field) {
  if (!std::isfinite(v)) throw Error(fmt::format("{}: {} is {}, not a number NMEA can carry", sentence, field, v));
}

// Fixed-point text without a "-0.00".
std::string fixed(double v, int decimals) {
  std::string s = fmt::format("{:.{}f}", v, decimals);
  if (s.front() == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

// ddmm.mmmmm,N or dddmm.mmmmm,E (5 decimals of a minute: 1.85 cm of latitude).
std::string angleField(double deg, int degree_digits, char pos, char neg) {
  const long long total = std::llround(std::abs(deg) * 60.0 * 100000.0);
  const long long whole = total / 6000000, rest = total % 6000000;
  return fmt::format("{:0{}d}{:02d}.{:05d},{}", whole, degree_digits, rest / 100000, rest % 100000, deg < 0 ? neg : pos);
}

std::string latField(double lat, const char* sentence) {
  requireFinite(lat, sentence, "latitude");
  if (std::abs(lat) > 90.0) throw Error(fmt::format("{}: latitude {} is beyond ±90°", sentence, lat));
  return angleField(lat, 2, 'N', 'S');
}

std::string lonField(double lon, const char* sentence) {
  requireFinite(lon, sentence, "longitude");
  if (std::abs(lon) > 180.0) throw Error(fmt::format("{}: longitude {} is beyond ±180°", sentence, lon));
  return angleField(lon, 3, 'E', 'W');
}

std::string talkerOf(std::string_view talker, const char* sentence) {
  if (talker.size() != 2 || !std::all_of(talker.begin(), talker.end(), [](char c) {
        return (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
      }))
    throw Error(fmt::format("{}: talker '{}' is not two upper-case letters or digits", sentence, talker));
  return std::string(talker);
}

bool isHex(char c) { return (c >= '0' && c <= '9') || (c >= 'A' && c <= 'F') || (c >= 'a' && c <= 'f'); }
int hexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return c - 'a' + 10;
}

std::string describeByte(unsigned char c) {
  if (c >= 0x20 && c < 0x7F) return fmt::format("'{}'", static_cast<char>(c));
  return fmt::format("byte 0x{:02X}", c);
}

std::optional<double> number(const std::string& s) {
  if (s.empty()) return std::nullopt;
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc{} || end != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

// "hhmmss[.ss…]" → seconds of the day.
std::optional<double> timeOfDay(const std::string& s) {
  if (s.size() < 6 || !std::all_of(s.begin(), s.begin() + 6, [](char c) { return c >= '0' && c <= '9'; }))
    return std::nullopt;
  const int h = (s[0] - '0') * 10 + (s[1] - '0'), m = (s[2] - '0') * 10 + (s[3] - '0');
  const auto sec = number(s.substr(4));
  if (!sec || h > 23 || m > 59 || *sec < 0 || *sec >= 61) return std::nullopt;
  return h * 3600.0 + m * 60.0 + *sec;
}

}  // namespace

std::uint8_t nmeaChecksum(std::string_view body) {
  std::uint8_t x = 0;
  for (const char c : body) x ^= static_cast<std::uint8_t>(c);
  return x;
}

std::string nmeaSentence(char start, std::string_view body) {
  return fmt::format("{}{}*{:02X}\r\n", start, body, nmeaChecksum(body));
}

std::string nmeaTime(UtcSeconds t) {
  const long long cs = centiseconds(t, "NMEA time");
  const long long of_day = cs - floorDiv(cs, kCentisecondsPerDay) * kCentisecondsPerDay;
  const long long s = of_day / 100;
  return fmt::format("{:02d}{:02d}{:02d}.{:02d}", s / 3600, (s / 60) % 60, s % 60, of_day % 100);
}

std::string nmeaDate(UtcSeconds t) {
  const CivilDate c = civilFromDays(floorDiv(centiseconds(t, "NMEA date"), kCentisecondsPerDay));
  return fmt::format("{:02d}{:02d}{:02d}", c.day, c.month, ((c.year % 100) + 100) % 100);
}

std::string encodeGga(const OwnShipNmea& s, std::string_view talker) {
  requireFinite(s.hdop, "GGA", "HDOP");
  requireFinite(s.altitude, "GGA", "altitude");
  const std::string body =
      fmt::format("{}GGA,{},{},{},{},{:02d},{},{},M,0.0,M,,", talkerOf(talker, "GGA"), nmeaTime(s.utc),
                  latField(s.lat, "GGA"), lonField(s.lon, "GGA"), std::clamp(s.quality, 0, 9),
                  std::clamp(s.satellites, 0, 99), fixed(s.hdop, 1), fixed(s.altitude, 1));
  return nmeaSentence('$', body);
}

std::string encodeRmc(const OwnShipNmea& s, std::string_view talker) {
  requireFinite(s.sog_knots, "RMC", "speed over ground");
  requireFinite(s.cog_deg, "RMC", "course over ground");
  const std::string body = fmt::format("{}RMC,{},A,{},{},{},{},{},,,{}", talkerOf(talker, "RMC"), nmeaTime(s.utc),
                                       latField(s.lat, "RMC"), lonField(s.lon, "RMC"), fixed(s.sog_knots, 2),
                                       fixed(wrapDegrees(s.cog_deg), 2), nmeaDate(s.utc), s.faa_mode);
  return nmeaSentence('$', body);
}

std::string encodeVtg(const OwnShipNmea& s, std::string_view talker) {
  requireFinite(s.sog_knots, "VTG", "speed over ground");
  requireFinite(s.cog_deg, "VTG", "course over ground");
  const std::string body =
      fmt::format("{}VTG,{},T,,M,{},N,{},K,{}", talkerOf(talker, "VTG"), fixed(wrapDegrees(s.cog_deg), 2),
                  fixed(s.sog_knots, 2), fixed(s.sog_knots * 1.852, 2), s.faa_mode);
  return nmeaSentence('$', body);
}

std::string encodeHdt(const OwnShipNmea& s, std::string_view talker) {
  requireFinite(s.heading_deg, "HDT", "heading");
  return nmeaSentence('$', fmt::format("{}HDT,{},T", talkerOf(talker, "HDT"), fixed(wrapDegrees(s.heading_deg), 2)));
}

std::string encodeApb(const ApbFields& f, std::string_view talker) {
  requireFinite(f.cross_track_error_m, "APB", "cross-track error");
  requireFinite(f.bearing_origin_to_destination, "APB", "bearing origin to destination");
  requireFinite(f.bearing_to_destination, "APB", "bearing to destination");
  requireFinite(f.heading_to_steer, "APB", "heading to steer");
  std::string id;
  for (const char c : f.destination_id) {
    if (id.size() == 10) break;
    const bool reserved = c < 0x20 || c > 0x7E || c == ',' || c == '*' || c == '$' || c == '!' || c == '\\' ||
                          c == '^' || c == '~';
    id += reserved ? '_' : c;
  }
  const double xte_nm = std::min(std::abs(f.cross_track_error_m) / kMetresPerNauticalMile, 99.999);
  const char status = f.valid ? 'A' : 'V';
  const std::string body = fmt::format(
      "{}APB,{},{},{},{},N,{},{},{},T,{},{},T,{},T,{}", talkerOf(talker, "APB"), status, status, fixed(xte_nm, 3),
      f.cross_track_error_m >= 0 ? 'L' : 'R', f.arrival_circle_entered ? 'A' : 'V', f.perpendicular_passed ? 'A' : 'V',
      fixed(wrapDegrees(f.bearing_origin_to_destination), 1), id, fixed(wrapDegrees(f.bearing_to_destination), 1),
      fixed(wrapDegrees(f.heading_to_steer), 1), f.valid ? f.mode : 'N');
  return nmeaSentence('$', body);
}

std::string encodeSpeedDemand(const SpeedDemand& d) {
  requireFinite(d.speed, "PUSVS", "speed demand");
  requireFinite(d.turn_rate, "PUSVS", "turn-rate demand");
  const std::string body = fmt::format("PUSVS,{},{},{},{}", fixed(std::clamp(d.speed, -999.0, 999.0), 2),
                                       fixed(std::clamp(d.turn_rate, -999.0, 999.0), 2), static_cast<char>(d.mode),
                                       nmeaTime(d.utc));
  return nmeaSentence('$', body);
}

const std::string& NmeaSentence::field(std::size_t i) const {
  static const std::string empty;
  return i < fields.size() ? fields[i] : empty;
}

Parsed<NmeaSentence> parseNmea(std::string_view line, const NmeaParseOptions& options) {
  using P = Parsed<NmeaSentence>;
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r' || line.back() == ' ' || line.back() == '\t'))
    line.remove_suffix(1);
  if (!line.empty() && line.front() == '\\') {  // IEC 61162-450 tag block: \s:…,c:…*hh\ before the sentence
    const auto close = line.find('\\', 1);
    if (close == std::string_view::npos || close > 256) return P::fail("a tag block ('\\') that is never closed");
    line.remove_prefix(close + 1);
  }
  if (line.empty()) return P::fail("an empty line");
  if (line.size() + 2 > options.max_length)
    return P::fail(fmt::format("{} characters, more than the {} NMEA 0183 allows", line.size() + 2, options.max_length));
  const char start = line.front();
  if (start != '$' && start != '!')
    return P::fail(fmt::format("starts with {}, not '$' or '!'", describeByte(static_cast<unsigned char>(start))));
  const auto star = line.find('*');
  const std::string_view body = line.substr(1, star == std::string_view::npos ? std::string_view::npos : star - 1);
  for (std::size_t i = 0; i < body.size(); ++i) {
    const auto c = static_cast<unsigned char>(body[i]);
    if (c < 0x20 || c > 0x7E) return P::fail(fmt::format("{} at column {}", describeByte(c), i + 2));
    if (c == '$' || c == '!' || c == '\\' || c == '~')
      return P::fail(fmt::format("reserved character {} at column {}", describeByte(c), i + 2));
  }
  NmeaSentence s;
  s.start = start;
  if (star == std::string_view::npos) {
    if (options.require_checksum) return P::fail("no checksum ('*hh' missing)");
  } else {
    const std::string_view sum = line.substr(star + 1);
    if (sum.size() != 2 || !isHex(sum[0]) || !isHex(sum[1])) {
      for (const char c : sum)
        if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7E)
          return P::fail(fmt::format("{} in the checksum", describeByte(static_cast<unsigned char>(c))));
      return P::fail(sum.size() > 2 && isHex(sum[0]) && isHex(sum[1])
                         ? fmt::format("text after the checksum: '{}'", sum.substr(2))
                         : fmt::format("checksum '{}' is not two hex digits", sum));
    }
    const int given = hexValue(sum[0]) * 16 + hexValue(sum[1]);
    const int computed = nmeaChecksum(body);
    if (given != computed) return P::fail(fmt::format("checksum {:02X} given, {:02X} computed", given, computed));
    s.had_checksum = true;
  }
  std::size_t pos = 0;
  bool first = true;
  while (true) {
    const auto comma = body.find(',', pos);
    const std::string_view part = body.substr(pos, comma == std::string_view::npos ? std::string_view::npos : comma - pos);
    if (first) s.address = std::string(part);
    else s.fields.emplace_back(part);
    first = false;
    if (comma == std::string_view::npos) break;
    pos = comma + 1;
  }
  const auto alnum = [](char c) { return (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9'); };
  const bool address_ok = std::all_of(s.address.begin(), s.address.end(), alnum);
  if (address_ok && s.address.size() >= 2 && s.address.size() <= 10 && s.address.front() == 'P') {
    s.talker = "P";
    s.formatter = s.address.substr(1);
  } else if (address_ok && s.address.size() == 5) {
    s.talker = s.address.substr(0, 2);
    s.formatter = s.address.substr(2);
  } else {
    return P::fail(fmt::format("address field '{}' is not a talker and a sentence formatter", s.address));
  }
  return {std::move(s), {}};
}

std::vector<std::string_view> splitNmeaLines(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const auto end = text.find_first_of("\r\n", pos);
    const std::string_view part = text.substr(pos, end == std::string_view::npos ? std::string_view::npos : end - pos);
    if (!part.empty()) lines.push_back(part);
    if (end == std::string_view::npos) break;
    pos = end + 1;
  }
  return lines;
}

Parsed<ApbFields> decodeApb(const NmeaSentence& s) {
  using P = Parsed<ApbFields>;
  if (s.formatter != "APB" || s.proprietary()) return P::fail(fmt::format("{} is not an APB", s.address));
  if (s.fields.size() < 14) return P::fail(fmt::format("APB with {} fields, fewer than 14", s.fields.size()));
  ApbFields f;
  f.valid = s.field(0) == "A" && s.field(1) == "A";
  const auto xte = number(s.field(2));
  if (!xte || *xte < 0) return P::fail(fmt::format("APB cross-track error '{}' is not a distance", s.field(2)));
  if (s.field(3) != "L" && s.field(3) != "R") return P::fail(fmt::format("APB direction to steer '{}' is not L or R", s.field(3)));
  if (s.field(4) != "N") return P::fail(fmt::format("APB cross-track units '{}', not N (nautical miles)", s.field(4)));
  f.cross_track_error_m = *xte * kMetresPerNauticalMile * (s.field(3) == "L" ? 1.0 : -1.0);
  f.arrival_circle_entered = s.field(5) == "A";
  f.perpendicular_passed = s.field(6) == "A";
  const auto bod = number(s.field(7)), btd = number(s.field(10)), hts = number(s.field(12));
  if (!bod || s.field(8) != "T") return P::fail(fmt::format("APB bearing origin to destination '{},{}' is not degrees true", s.field(7), s.field(8)));
  if (!btd || s.field(11) != "T") return P::fail(fmt::format("APB bearing to destination '{},{}' is not degrees true", s.field(10), s.field(11)));
  if (!hts || s.field(13) != "T") return P::fail(fmt::format("APB heading to steer '{},{}' is not degrees true", s.field(12), s.field(13)));
  f.bearing_origin_to_destination = *bod;
  f.destination_id = s.field(9);
  f.bearing_to_destination = *btd;
  f.heading_to_steer = *hts;
  f.mode = s.field(14).size() == 1 ? s.field(14)[0] : 'A';
  return {f, {}};
}

Parsed<SpeedDemand> decodeSpeedDemand(const NmeaSentence& s, UtcSeconds reference) {
  using P = Parsed<SpeedDemand>;
  if (s.address != "PUSVS") return P::fail(fmt::format("{} is not a PUSVS", s.address));
  if (s.fields.size() < 4) return P::fail(fmt::format("PUSVS with {} fields, fewer than 4", s.fields.size()));
  SpeedDemand d;
  const auto speed = number(s.field(0)), turn = number(s.field(1));
  if (!speed) return P::fail(fmt::format("PUSVS speed '{}' is not a number", s.field(0)));
  if (!turn) return P::fail(fmt::format("PUSVS turn rate '{}' is not a number", s.field(1)));
  const std::string& mode = s.field(2);
  if (mode != "A" && mode != "S" && mode != "V") return P::fail(fmt::format("PUSVS mode '{}' is not A, S or V", mode));
  const auto tod = timeOfDay(s.field(3));
  if (!tod) return P::fail(fmt::format("PUSVS time '{}' is not hhmmss.ss", s.field(3)));
  d.speed = *speed;
  d.turn_rate = *turn;
  d.mode = static_cast<DemandMode>(mode[0]);
  const double day = std::isfinite(reference) ? std::floor(reference / 86400.0) * 86400.0 : 0.0;
  double best = day + *tod;
  for (const double candidate : {day - 86400.0 + *tod, day + 86400.0 + *tod})
    if (std::abs(candidate - reference) < std::abs(best - reference)) best = candidate;
  d.utc = best;
  return {d, {}};
}

}  // namespace usvplan::live
