#pragma once
// AIS messages as AIVDM sentences (ITU-R M.1371-5 message layouts; IEC 61162-1 / NMEA 0183
// v4.10 "!AIVDM" encapsulation): what `usvplan hil` sends gpsd for every threat ship.
//
//  1/2/3  position report, class A (168 bits, one sentence)
//  5      static and voyage related data (424 bits: two sentences, 2 fill bits)
//  18     standard class B position report (168 bits)
//  24     class B static data, part A (name; 160 bits) and part B (type, vendor, call sign,
//         dimensions; 168 bits), one sentence each
//
// The message structs take engineering units (degrees, knots, metres); the raw codes come from
// live/units.hpp (ais::), so encoder and decoder share one definition of each unit. The payload
// is armoured 6 bits per character ('0'-'W', '`'-'w'), padded with fill bits to a whole
// character; a payload longer than 60 characters is split into fragments
// !AIVDM,<count>,<number>,<sequence id>,<channel>,<payload>,<fill bits>*hh, each at most 82
// characters. Text fields use the 6-bit ASCII of M.1371 Table 47 (lower case is raised,
// characters outside the table become '?'), padded with '@'.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace usvplan::live {

/// Message 1, 2 or 3: position report, class A.
struct AisPositionA {
  unsigned type{1};              ///< 1, 2 or 3
  unsigned repeat{0};            ///< repeat indicator 0-3
  std::uint32_t mmsi{0};         ///< 30 bits
  unsigned nav_status{15};       ///< 0 under way using engine, 1 at anchor, 5 moored, … 15 not defined
  std::optional<double> rot{};   ///< rate of turn, degrees per minute, + = starboard; ±infinity = turning fast, no indicator
  std::optional<double> sog{};   ///< speed over ground, knots (sent in 1/10 knot)
  bool accuracy{false};          ///< position accuracy: true = better than 10 m (DGNSS)
  std::optional<double> lat{};   ///< degrees (sent in 1/10000 minute)
  std::optional<double> lon{};   ///< degrees
  std::optional<double> cog{};   ///< course over ground, degrees true (sent in 1/10 degree)
  std::optional<double> heading{}; ///< true heading, degrees (sent whole)
  unsigned second{60};           ///< UTC second of the report 0-59; 60 not available, 61-63 special
  unsigned maneuver{0};          ///< special manoeuvre indicator 0-2
  bool raim{false};
  std::uint32_t radio{0};        ///< communication state, 19 bits (SOTDMA/ITDMA), raw
};

/// Message 5: static and voyage related data.
struct AisStaticVoyage {
  unsigned repeat{0};
  std::uint32_t mmsi{0};
  unsigned ais_version{0};       ///< 0 = ITU-R M.1371-1 compliant
  std::uint32_t imo{0};          ///< IMO number, 0 = not available
  std::string callsign{};        ///< up to 7 characters
  std::string name{};            ///< up to 20 characters
  unsigned ship_type{0};         ///< type of ship and cargo 0-255 (0 = not available)
  unsigned to_bow{0}, to_stern{0};            ///< m, 0-511 (511 = 511 m or more)
  unsigned to_port{0}, to_starboard{0};       ///< m, 0-63 (63 = 63 m or more)
  unsigned epfd{1};              ///< type of position fixing device: 1 GPS
  unsigned eta_month{0}, eta_day{0};          ///< 0 = not available
  unsigned eta_hour{24}, eta_minute{60};      ///< 24 / 60 = not available
  std::optional<double> draught{}; ///< m (sent in 1/10 m, 0 = not available)
  std::string destination{};     ///< up to 20 characters
  bool dte{false};               ///< data terminal ready: false = available
};

/// Message 18: standard class B equipment position report.
struct AisPositionB {
  unsigned repeat{0};
  std::uint32_t mmsi{0};
  std::optional<double> sog{};   ///< knots
  bool accuracy{false};
  std::optional<double> lat{}, lon{};  ///< degrees
  std::optional<double> cog{};   ///< degrees true
  std::optional<double> heading{}; ///< degrees true
  unsigned second{60};
  bool cs_unit{true};            ///< true = class B "CS" (carrier sense) unit
  bool display{false}, dsc{false}, band{true}, msg22{true}, assigned{false}, raim{false};
  std::uint32_t radio{0};        ///< 20 bits: communication-state selector flag + state, raw
};

/// Message 24: class B static data, parts A and B.
struct AisStaticB {
  unsigned repeat{0};
  std::uint32_t mmsi{0};
  std::string name{};            ///< part A, up to 20 characters
  unsigned ship_type{0};         ///< part B
  std::string vendor_id{};       ///< part B, manufacturer's ID, up to 3 characters
  unsigned model{0};             ///< part B, unit model code 0-15
  std::uint32_t serial{0};       ///< part B, serial number, 20 bits
  std::string callsign{};        ///< part B, up to 7 characters
  unsigned to_bow{0}, to_stern{0}, to_port{0}, to_starboard{0};  ///< part B, m
  std::optional<std::uint32_t> mothership_mmsi{};  ///< part B of an auxiliary craft (MMSI 98xxxxxxx): replaces the dimensions
};

struct AivdmOptions {
  char channel{'A'};             ///< radio channel: 'A' (161.975 MHz) or 'B' (162.025 MHz)
  unsigned sequence_id{0};       ///< 0-9: ties the fragments of a multi-sentence message together
  std::string talker{"AI"};      ///< "AI" mobile AIS station
  bool own_ship{false};          ///< true: "VDO" (own ship's report) instead of "VDM"
};

/// The message's bits (type first, MSB first) as a 6-bit armoured payload, and the fill bits
/// added to make a whole character.
struct AisPayload {
  std::string armoured;
  unsigned fill_bits{0};
};

AisPayload aisPayload(const AisPositionA& m);
AisPayload aisPayload(const AisStaticVoyage& m);
AisPayload aisPayload(const AisPositionB& m);
AisPayload aisPayload24A(const AisStaticB& m);
AisPayload aisPayload24B(const AisStaticB& m);

/// A payload as one or more !AIVDM sentences (each ending "\r\n"), fragments of at most 60
/// payload characters; the sequence id is left empty for a single sentence.
std::vector<std::string> aivdmSentences(const AisPayload& payload, const AivdmOptions& options = {});

/// Convenience: the message's sentences. Type 24 gives part A's sentence, then part B's.
/// Throws usvplan::Error for a field the message cannot carry (an MMSI over 30 bits, a
/// type other than 1-3, a repeat indicator over 3, …).
std::vector<std::string> encodeAivdm(const AisPositionA& m, const AivdmOptions& options = {});
std::vector<std::string> encodeAivdm(const AisStaticVoyage& m, const AivdmOptions& options = {});
std::vector<std::string> encodeAivdm(const AisPositionB& m, const AivdmOptions& options = {});
std::vector<std::string> encodeAivdm(const AisStaticB& m, const AivdmOptions& options = {});

/// M.1371 6-bit ASCII (Table 47): the code of a character ('@' 0, 'A'-'Z' 1-26, '[' … '_'
/// 27-31, ' ' … '?' 32-63); lower case is raised; anything else is '?' (63).
unsigned sixBitCode(char c);
/// The armoured character of a 6-bit value: 0-39 → '0'-'W', 40-63 → '`'-'w'.
char armour(unsigned six_bits);
/// The inverse of armour, or nullopt for a character outside the armour alphabet.
std::optional<unsigned> dearmour(char c);

}  // namespace usvplan::live
