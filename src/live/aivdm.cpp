#include "usvplan/live/aivdm.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "usvplan/core/error.hpp"
#include "usvplan/live/nmea.hpp"
#include "usvplan/live/units.hpp"

namespace usvplan::live {

namespace {

// The message's bits, most significant first, as ITU-R M.1371 numbers them.
class BitWriter {
 public:
  void put(std::uint64_t value, unsigned width) {
    for (unsigned i = width; i-- > 0;) bits_.push_back(static_cast<std::uint8_t>((value >> i) & 1U));
  }
  /// Two's complement in `width` bits.
  void putSigned(std::int64_t value, unsigned width) {
    put(static_cast<std::uint64_t>(value) & ((std::uint64_t{1} << width) - 1), width);
  }
  void putText(std::string_view text, unsigned chars) {
    for (unsigned i = 0; i < chars; ++i) put(i < text.size() ? sixBitCode(text[i]) : 0U, 6);
  }
  std::size_t size() const { return bits_.size(); }

  AisPayload armoured() const {
    AisPayload p;
    p.fill_bits = static_cast<unsigned>((6 - bits_.size() % 6) % 6);
    for (std::size_t i = 0; i < bits_.size(); i += 6) {
      unsigned v = 0;
      for (std::size_t k = 0; k < 6; ++k) v = (v << 1) | (i + k < bits_.size() ? bits_[i + k] : 0U);
      p.armoured += armour(v);
    }
    return p;
  }

 private:
  std::vector<std::uint8_t> bits_;
};

void check(bool ok, const std::string& what) {
  if (!ok) throw Error("AIS: " + what);
}

void header(BitWriter& w, unsigned type, unsigned repeat, std::uint32_t mmsi) {
  check(repeat <= 3, fmt::format("repeat indicator {} is over 3", repeat));
  check(mmsi < (1U << 30), fmt::format("MMSI {} does not fit 30 bits", mmsi));
  w.put(type, 6);
  w.put(repeat, 2);
  w.put(mmsi, 30);
}

void dimensions(BitWriter& w, unsigned bow, unsigned stern, unsigned port, unsigned starboard) {
  w.put(std::min(bow, 511U), 9);
  w.put(std::min(stern, 511U), 9);
  w.put(std::min(port, 63U), 6);
  w.put(std::min(starboard, 63U), 6);
}

/// SOG to time stamp: the same 93 bits in a class A (1-3) and a class B (18) position report.
template <class PositionReport>
void motion(BitWriter& w, const PositionReport& m) {
  w.put(ais::mpsToSpeed(m.sog ? std::optional<double>(knotsToMps(*m.sog)) : std::nullopt), 10);
  w.put(m.accuracy ? 1 : 0, 1);
  w.putSigned(ais::degreesToLongitude(m.lon), 28);
  w.putSigned(ais::degreesToLatitude(m.lat), 27);
  w.put(ais::degreesToCourse(m.cog), 12);
  w.put(ais::degreesToHeading(m.heading), 9);
  w.put(std::min(m.second, 63U), 6);
}

}  // namespace

unsigned sixBitCode(char c) {
  if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  if (c >= '@' && c <= '_') return static_cast<unsigned>(c - '@');
  if (c >= ' ' && c <= '?') return static_cast<unsigned>(c);
  return 63;  // '?'
}

char armour(unsigned six_bits) {
  six_bits &= 63U;
  return static_cast<char>(six_bits < 40 ? six_bits + 48 : six_bits + 56);
}

std::optional<unsigned> dearmour(char c) {
  if (c >= '0' && c <= 'W') return static_cast<unsigned>(c - 48);
  if (c >= '`' && c <= 'w') return static_cast<unsigned>(c - 56);
  return std::nullopt;
}

AisPayload aisPayload(const AisPositionA& m) {
  check(m.type >= 1 && m.type <= 3, fmt::format("a class A position report is type 1, 2 or 3, not {}", m.type));
  check(m.nav_status <= 15, fmt::format("navigation status {} is over 15", m.nav_status));
  BitWriter w;
  header(w, m.type, m.repeat, m.mmsi);
  w.put(m.nav_status, 4);
  w.putSigned(ais::degreesPerMinuteToTurn(m.rot), 8);
  motion(w, m);
  w.put(std::min(m.maneuver, 3U), 2);
  w.put(0, 3);  // spare
  w.put(m.raim ? 1 : 0, 1);
  w.put(m.radio & 0x7FFFFU, 19);
  return w.armoured();  // 168 bits
}

AisPayload aisPayload(const AisStaticVoyage& m) {
  check(m.imo < (1U << 30), fmt::format("IMO number {} does not fit 30 bits", m.imo));
  BitWriter w;
  header(w, 5, m.repeat, m.mmsi);
  w.put(std::min(m.ais_version, 3U), 2);
  w.put(m.imo, 30);
  w.putText(m.callsign, 7);
  w.putText(m.name, 20);
  w.put(std::min(m.ship_type, 255U), 8);
  dimensions(w, m.to_bow, m.to_stern, m.to_port, m.to_starboard);
  w.put(std::min(m.epfd, 15U), 4);
  w.put(std::min(m.eta_month, 15U), 4);
  w.put(std::min(m.eta_day, 31U), 5);
  w.put(std::min(m.eta_hour, 31U), 5);
  w.put(std::min(m.eta_minute, 63U), 6);
  w.put(ais::metresToDraught(m.draught), 8);
  w.putText(m.destination, 20);
  w.put(m.dte ? 1 : 0, 1);
  w.put(0, 1);  // spare
  return w.armoured();  // 424 bits
}

AisPayload aisPayload(const AisPositionB& m) {
  BitWriter w;
  header(w, 18, m.repeat, m.mmsi);
  w.put(0, 8);  // reserved for regional applications
  motion(w, m);
  w.put(0, 2);  // reserved for regional applications
  w.put(m.cs_unit ? 1 : 0, 1);
  w.put(m.display ? 1 : 0, 1);
  w.put(m.dsc ? 1 : 0, 1);
  w.put(m.band ? 1 : 0, 1);
  w.put(m.msg22 ? 1 : 0, 1);
  w.put(m.assigned ? 1 : 0, 1);
  w.put(m.raim ? 1 : 0, 1);
  w.put(m.radio & 0xFFFFFU, 20);
  return w.armoured();  // 168 bits
}

AisPayload aisPayload24A(const AisStaticB& m) {
  BitWriter w;
  header(w, 24, m.repeat, m.mmsi);
  w.put(0, 2);  // part number A
  w.putText(m.name, 20);
  return w.armoured();  // 160 bits
}

AisPayload aisPayload24B(const AisStaticB& m) {
  check(m.serial < (1U << 20), fmt::format("serial number {} does not fit 20 bits", m.serial));
  BitWriter w;
  header(w, 24, m.repeat, m.mmsi);
  w.put(1, 2);  // part number B
  w.put(std::min(m.ship_type, 255U), 8);
  w.putText(m.vendor_id, 3);
  w.put(std::min(m.model, 15U), 4);
  w.put(m.serial, 20);
  w.putText(m.callsign, 7);
  if (m.mothership_mmsi) {
    check(*m.mothership_mmsi < (1U << 30), fmt::format("mothership MMSI {} does not fit 30 bits", *m.mothership_mmsi));
    w.put(*m.mothership_mmsi, 30);
  } else {
    dimensions(w, m.to_bow, m.to_stern, m.to_port, m.to_starboard);
  }
  w.put(0, 6);  // spare
  return w.armoured();  // 168 bits
}

std::vector<std::string> aivdmSentences(const AisPayload& payload, const AivdmOptions& options) {
  check(options.channel == 'A' || options.channel == 'B', fmt::format("channel '{}' is not A or B", options.channel));
  check(options.sequence_id <= 9, fmt::format("sequence id {} is over 9", options.sequence_id));
  check(options.talker.size() == 2, fmt::format("talker '{}' is not two characters", options.talker));
  constexpr std::size_t kChunk = 60;  // !AIVDM,n,n,s,c, + 60 + ,f*hh\r\n = 82 characters
  const std::size_t count = std::max<std::size_t>(1, (payload.armoured.size() + kChunk - 1) / kChunk);
  check(count <= 9, fmt::format("a payload of {} characters needs more than 9 fragments", payload.armoured.size()));
  const std::string seq = count > 1 ? std::to_string(options.sequence_id) : std::string{};
  std::vector<std::string> out;
  for (std::size_t i = 0; i < count; ++i) {
    const std::string chunk = payload.armoured.substr(i * kChunk, kChunk);
    const unsigned fill = i + 1 == count ? payload.fill_bits : 0;
    out.push_back(nmeaSentence('!', fmt::format("{}{},{},{},{},{},{},{}", options.talker,
                                                options.own_ship ? "VDO" : "VDM", count, i + 1, seq,
                                                options.channel, chunk, fill)));
  }
  return out;
}

std::vector<std::string> encodeAivdm(const AisPositionA& m, const AivdmOptions& options) {
  return aivdmSentences(aisPayload(m), options);
}
std::vector<std::string> encodeAivdm(const AisStaticVoyage& m, const AivdmOptions& options) {
  return aivdmSentences(aisPayload(m), options);
}
std::vector<std::string> encodeAivdm(const AisPositionB& m, const AivdmOptions& options) {
  return aivdmSentences(aisPayload(m), options);
}
std::vector<std::string> encodeAivdm(const AisStaticB& m, const AivdmOptions& options) {
  std::vector<std::string> out = aivdmSentences(aisPayload24A(m), options);
  for (auto& s : aivdmSentences(aisPayload24B(m), options)) out.push_back(std::move(s));
  return out;
}

}  // namespace usvplan::live
