#include "usvplan/live/gpsd_decoder.hpp"

#include <gps.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include <fmt/format.h>

#include "usvplan/live/units.hpp"

namespace usvplan::live {

namespace {

constexpr std::size_t kMaxLine = 16384;  // gpsd's longest lines (SKY with many satellites) are a few kB

// The value of the line's first "class" member, "" when there is none.
std::string jsonClass(std::string_view line) {
  constexpr std::string_view key = "\"class\":\"";
  const auto at = line.find(key);
  if (at == std::string_view::npos) return {};
  const auto begin = at + key.size();
  const auto end = line.find('"', begin);
  if (end == std::string_view::npos || end - begin > 32) return {};
  return std::string(line.substr(begin, end - begin));
}

// A fixed char array of libgps as text, without the padding of 6-bit AIS text ('@', spaces).
template <std::size_t N>
std::string text(const char (&a)[N]) {
  std::string s(a, strnlen(a, N));
  while (!s.empty() && (s.back() == ' ' || s.back() == '@')) s.pop_back();
  return s;
}

std::optional<double> finite(double v) {
  if (!std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<LatLon> aisPosition(int raw_lat, int raw_lon) {
  const auto lat = ais::latitudeToDegrees(raw_lat);
  const auto lon = ais::longitudeToDegrees(raw_lon);
  if (!lat || !lon) return std::nullopt;
  return LatLon{*lat, *lon};
}

// gpsd 3.22 writes a malformed ATT once the same device has carried an AIS message (the
// attitude shares a union with the AIS data, and json_att_dump then adds a "time" with a stray
// and a missing comma): {"class":"ATT","device":"…",,"time":"1970-…Z""heading":47.500,"pitch":…}.
// libgps cannot read it; the heading in it is right (HDT sets it), so take that member alone.
std::optional<double> headingMember(std::string_view line) {
  constexpr std::string_view key = "\"heading\":";
  const auto at = line.find(key);
  if (at == std::string_view::npos || line.find(key, at + 1) != std::string_view::npos) return std::nullopt;
  const char* begin = line.data() + at + key.size();
  const char* end = line.data() + line.size();
  double v = 0;
  const auto [next, ec] = std::from_chars(begin, end, v);
  if (ec != std::errc{} || next == begin || next == end || (*next != ',' && *next != '}') || !std::isfinite(v))
    return std::nullopt;
  return v;
}

void dimensions(AisReport& r, unsigned bow, unsigned stern, unsigned port, unsigned starboard) {
  r.length = ais::lengthFromDimensions(bow, stern);
  r.beam = ais::beamFromDimensions(port, starboard);
}

/// What every position report carries (types 1-3, 18 and 19 name these members alike).
template <class PositionMessage>
void motion(AisReport& r, const PositionMessage& m) {
  r.position = aisPosition(m.lat, m.lon);
  r.sog = ais::speedToMps(m.speed);
  r.cog = ais::courseToDegrees(m.course);
  r.heading = ais::headingToDegrees(m.heading);
  if (m.second < 60) r.second = m.second;
  r.accuracy = m.accuracy;
}

}  // namespace

struct GpsdDecoder::Impl {
  GpsdDecoderOptions options;
  std::unique_ptr<gps_data_t> data = std::make_unique<gps_data_t>();
  std::vector<char> buffer;
  std::optional<double> heading;
  UtcSeconds heading_received{0};
};

GpsdDecoder::GpsdDecoder(GpsdDecoderOptions options) : impl_(std::make_unique<Impl>()) { impl_->options = options; }
GpsdDecoder::~GpsdDecoder() = default;
GpsdDecoder::GpsdDecoder(GpsdDecoder&&) noexcept = default;
GpsdDecoder& GpsdDecoder::operator=(GpsdDecoder&&) noexcept = default;

void GpsdDecoder::reset() { impl_->heading.reset(); }

GpsdReport GpsdDecoder::decode(std::string_view line, UtcSeconds utc_received) {
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.remove_suffix(1);
  GpsdOther other{utc_received, jsonClass(line), {}, std::string(line)};
  if (line.size() > kMaxLine) {
    other.note = fmt::format("a line of {} bytes, longer than the {} read", line.size(), kMaxLine);
    return other;
  }
  if (line.empty() || line.front() != '{') {
    other.note = "not a JSON object";
    return other;
  }
  if (line.find('\0') != std::string_view::npos) {
    other.note = "a NUL byte in the line";
    return other;
  }
  const std::string& cls = other.json_class;
  if (cls != "TPV" && cls != "ATT" && cls != "AIS") return other;  // VERSION, DEVICES, WATCH, SKY, …

  // A clean slate for every line, so that a report depends on its line only.
  gps_data_t& d = *impl_->data;
  std::memset(&d, 0, sizeof d);
  impl_->buffer.assign(line.begin(), line.end());
  impl_->buffer.push_back('\0');
  gps_unpack(impl_->buffer.data(), &d);

  if (cls == "TPV") {
    if ((d.set & MODE_SET) == 0 && (d.set & LATLON_SET) == 0) {
      other.note = "a TPV libgps could not read";
      return other;
    }
    OwnFix f;
    f.utc = (d.set & TIME_SET) != 0 ? static_cast<double>(d.fix.time.tv_sec) + d.fix.time.tv_nsec * 1e-9
                                    : std::numeric_limits<double>::quiet_NaN();
    f.utc_received = utc_received;
    f.mode = d.fix.mode;
    f.status = d.fix.status;
    f.lat = d.fix.latitude;
    f.lon = d.fix.longitude;
    f.cog = finite(d.fix.track);
    f.sog = finite(d.fix.speed);
    if (impl_->heading && utc_received - impl_->heading_received >= 0.0 &&
        utc_received - impl_->heading_received <= impl_->options.heading_max_age)
      f.heading = impl_->heading;
    f.json = std::move(other.json);
    return f;
  }
  if (cls == "ATT") {
    std::optional<double> heading;
    if ((d.set & ATTITUDE_SET) != 0 && std::isfinite(d.attitude.heading)) heading = d.attitude.heading;
    else heading = headingMember(line);  // gpsd 3.22's malformed ATT, see headingMember
    if (!heading) {
      other.note = "an ATT without a heading";
      return other;
    }
    impl_->heading = wrapDegrees(*heading);
    impl_->heading_received = utc_received;
    return OwnHeading{utc_received, *impl_->heading, std::move(other.json)};
  }
  // AIS
  if ((d.set & AIS_SET) == 0) {
    other.note = "an AIS line libgps could not read (gpsd must send it unscaled)";
    return other;
  }
  const ais_t& a = d.ais;
  AisReport r;
  r.mmsi = a.mmsi;
  r.type = a.type;
  r.utc_received = utc_received;
  switch (a.type) {
    case 1:
    case 2:
    case 3: {
      const auto& m = a.type1;
      motion(r, m);
      r.rot = ais::turnToDegreesPerMinute(m.turn);
      r.nav_status = m.status;
      break;
    }
    case 18:
      motion(r, a.type18);
      break;
    case 19: {
      const auto& m = a.type19;
      motion(r, m);
      r.name = text(m.shipname);
      r.ship_type = m.shiptype;
      dimensions(r, m.to_bow, m.to_stern, m.to_port, m.to_starboard);
      break;
    }
    case 5: {
      const auto& m = a.type5;
      r.name = text(m.shipname);
      r.callsign = text(m.callsign);
      r.destination = text(m.destination);
      r.ship_type = m.shiptype;
      if (m.imo != 0) r.imo = m.imo;
      r.draught = ais::draughtToMetres(m.draught);
      dimensions(r, m.to_bow, m.to_stern, m.to_port, m.to_starboard);
      break;
    }
    case 24: {
      const auto& m = a.type24;
      // gpsd holds part A back and reports it with part B as one message ("both"), unless the
      // client asked for split24; either way take what the part carries.
      if (m.part != m.part_b) r.name = text(m.shipname);
      if (m.part != m.part_a) {
        r.ship_type = m.shiptype;
        r.callsign = text(m.callsign);
        // An auxiliary craft (MMSI 98xxxxxxx) sends its mother ship's MMSI instead of dimensions.
        if (a.mmsi / 10000000 != 98) dimensions(r, m.dim.to_bow, m.dim.to_stern, m.dim.to_port, m.dim.to_starboard);
      }
      break;
    }
    default:
      other.note = fmt::format("AIS message type {} is not a ship's position or static report", a.type);
      return other;
  }
  r.json = std::move(other.json);
  return r;
}

}  // namespace usvplan::live
