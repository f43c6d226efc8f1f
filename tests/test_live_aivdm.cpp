// AIVDM encoding against two references: the published example sentences of gpsd's
// test/sample.aivdm (with their independently decoded fields: noaadata, the Maritec decoder),
// reproduced character for character; and gpsd's own decoder, gpsdecode (Debian gpsd-clients),
// run as a child process on sentences encoded here, whose JSON must give back every field.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gpsd_fixture.hpp"
#include "live_samples.hpp"
#include "test_support.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/live/aivdm.hpp"
#include "usvplan/live/nmea.hpp"

namespace {

using namespace usvplan;
using namespace usvplan::live;
using nlohmann::json;

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += x;
  return s;
}

TEST(LiveAivdm, ArmourAndSixBitText) {
  EXPECT_EQ(armour(0), '0');
  EXPECT_EQ(armour(39), 'W');
  EXPECT_EQ(armour(40), '`');
  EXPECT_EQ(armour(63), 'w');
  for (unsigned v = 0; v < 64; ++v) EXPECT_EQ(dearmour(armour(v)), v);
  EXPECT_FALSE(dearmour('X'));
  EXPECT_FALSE(dearmour('x'));
  EXPECT_EQ(sixBitCode('@'), 0u);
  EXPECT_EQ(sixBitCode('A'), 1u);
  EXPECT_EQ(sixBitCode('a'), 1u);
  EXPECT_EQ(sixBitCode('_'), 31u);
  EXPECT_EQ(sixBitCode(' '), 32u);
  EXPECT_EQ(sixBitCode('0'), 48u);
  EXPECT_EQ(sixBitCode('?'), 63u);
  EXPECT_EQ(sixBitCode('\xe9'), 63u);  // é: not in the table
  EXPECT_EQ(sixBitCode('{'), 63u);
}

// gpsd test/sample.aivdm, "Type 1: From Kurt Schwehr. Checked using the noaadata tools and the
// Maritec decoder": MMSI 371798000, status 0, ROT -127, SOG 12.3, accuracy 1, lon
// -123.395383333, lat 48.38163333333, COG 224, heading 215, time stamp 33, RAIM false, sync
// state 0, slot time-out 2, slot offset 1249.
TEST(LiveAivdm, ReproducesThePublishedType1Sentence) {
  const AisPositionA m{.mmsi = 371798000, .nav_status = 0, .rot = -kInf, .sog = 12.3, .accuracy = true,
                       .lat = 48.38163333333, .lon = -123.395383333, .cog = 224.0, .heading = 215.0, .second = 33,
                       .radio = (0u << 17) | (2u << 14) | 1249u};  // SOTDMA: sync state, slot time-out, slot offset
  EXPECT_EQ(joined(encodeAivdm(m)), "!AIVDM,1,1,,A,15RTgt0PAso;90TKcjM8h6g208CQ,0*4A\r\n");
}

// "Type 5: From Kurt Schwehr. Checked using the noaadata tools and the Maritec decoder": EVER
// DIADEM, its text fields padded with spaces as the transponder sent them. The dump says ETA
// hour 16; the payload carries 14 (gpsdecode and this encoder agree), so 14 it is.
TEST(LiveAivdm, ReproducesThePublishedType5Sentences) {
  const AisStaticVoyage m{.mmsi = 351759000, .imo = 9134270, .callsign = "3FOF8  ", .name = "EVER DIADEM         ",
                          .ship_type = 70, .to_bow = 225, .to_stern = 70, .to_port = 1, .to_starboard = 31, .epfd = 1,
                          .eta_month = 5, .eta_day = 15, .eta_hour = 14, .eta_minute = 0, .draught = 12.2,
                          .destination = "NEW YORK            "};
  const auto lines = encodeAivdm(m, {.sequence_id = 1});
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0], "!AIVDM,2,1,1,A,55?MbV02;H;s<HtKR20EHE:0@T4@Dn2222222216L961O5Gf0NSQEp6ClRp8,0*1C\r\n");
  EXPECT_EQ(lines[1], "!AIVDM,2,2,1,A,88888888880,2*25\r\n");
  EXPECT_EQ(aisPayload(m).armoured.size(), 71u);  // 424 bits + 2 fill bits
  EXPECT_EQ(aisPayload(m).fill_bits, 2u);
}

// "Type 18: From Kurt Schwehr. Checked with the noaadata tools": SOG 0.1, accuracy 0, lon
// -74.07213166666666666666666667, lat 40.68454, COG 79.6, heading 511, time stamp 49, RAIM
// true, comm-state selector 1, comm state 393222 (flags as gpsdecode gives them).
TEST(LiveAivdm, ReproducesThePublishedType18Sentence) {
  const AisPositionB m{.mmsi = 338087471, .sog = 0.1, .lat = 40.68454, .lon = -44443279 / 600000.0, .cog = 79.6,
                       .second = 49, .cs_unit = true, .display = false, .dsc = true, .band = true, .msg22 = true,
                       .raim = true, .radio = (1u << 19) | 393222u};
  EXPECT_EQ(joined(encodeAivdm(m)), "!AIVDM,1,1,,A,B52K>;h00Fc>jpUlNV@ikwpUoP06,0*4C\r\n");
}

// "Type 24: From Nirgal. One pair of type A and type B messages. Checked against the Maritec
// decoder": PROGUY, ship type 60, vendor ID 1D00014 (manufacturer "1D0", unit model 12,
// serial 199796 in M.1371-5's split of the same 42 bits), call sign TC6163, dimensions 0/15/0/5.
TEST(LiveAivdm, ReproducesThePublishedType24Sentences) {
  const AisStaticB m{.mmsi = 271041815, .name = "PROGUY", .ship_type = 60, .vendor_id = "1D0", .model = 12,
                     .serial = 199796, .callsign = "TC6163", .to_bow = 0, .to_stern = 15, .to_port = 0, .to_starboard = 5};
  const auto lines = encodeAivdm(m);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0], "!AIVDM,1,1,,A,H42O55i18tMET00000000000000,2*6D\r\n");
  EXPECT_EQ(lines[1], "!AIVDM,1,1,,A,H42O55lti4hhhilD3nink000?050,0*40\r\n");
}

TEST(LiveAivdm, FragmentsAreNumberedChecksummedAndShortEnough) {
  AisStaticVoyage m;
  m.mmsi = 257123450;
  m.name = "BELT FERRY";
  AivdmOptions o;
  o.sequence_id = 7;
  o.channel = 'B';
  const auto lines = encodeAivdm(m, o);
  ASSERT_EQ(lines.size(), 2u);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    EXPECT_LE(lines[i].size(), kNmeaMaxLength);
    const auto p = parseNmea(lines[i]);
    ASSERT_TRUE(p) << p.error;
    EXPECT_EQ(p->start, '!');
    EXPECT_EQ(p->address, "AIVDM");
    ASSERT_EQ(p->fields.size(), 6u);
    EXPECT_EQ(p->field(0), "2");
    EXPECT_EQ(p->field(1), std::to_string(i + 1));
    EXPECT_EQ(p->field(2), "7");
    EXPECT_EQ(p->field(3), "B");
    EXPECT_EQ(p->field(5), i == 0 ? "0" : "2");
  }
  EXPECT_EQ(parseNmea(lines[0])->field(4).size(), 60u);
  o.own_ship = true;
  EXPECT_EQ(encodeAivdm(AisPositionA{}, o)[0].substr(0, 7), "!AIVDO,");
  AisPositionA bad;
  bad.type = 4;
  EXPECT_THROW(encodeAivdm(bad), Error);
  bad.type = 1;
  bad.mmsi = 1u << 30;
  EXPECT_THROW(encodeAivdm(bad), Error);
  o.sequence_id = 10;
  EXPECT_THROW(encodeAivdm(m, o), Error);
}

// ---------------------------------------------------------------------------------------------
// gpsdecode

struct Decoded {
  std::vector<json> messages;
  std::string error;
};

// Runs `gpsdecode [args] < sentences` and reads its JSON lines.
Decoded gpsdecode(const std::string& sentences, const std::string& args) {
  const auto program = usvplan::live_test::findProgram("gpsdecode", {"/usr/bin/gpsdecode"});
  if (!program) return {{}, "absent"};
  const auto dir = usvplan::test_support::perTestScratch("aivdm");
  {
    std::ofstream in(dir / "in.aivdm", std::ios::binary);
    in << sentences;
  }
  const std::string cmd = "'" + program->string() + "' " + args + " < '" + (dir / "in.aivdm").string() + "' > '" +
                          (dir / "out.json").string() + "' 2> '" + (dir / "err.txt").string() + "'";
  const int status = std::system(cmd.c_str());
  Decoded d;
  std::ifstream out(dir / "out.json");
  std::string line;
  while (std::getline(out, line))
    if (!line.empty()) d.messages.push_back(json::parse(line));
  if (status != 0) d.error = "gpsdecode exited with status " + std::to_string(status);
  return d;
}

bool haveGpsdecode() { return usvplan::live_test::findProgram("gpsdecode", {"/usr/bin/gpsdecode"}).has_value(); }
constexpr const char* kNoGpsdecode =
    "gpsdecode is not installed (Debian package gpsd-clients; scripts/install-deps.sh installs it)";

TEST(LiveAivdm, GpsdecodeReadsBackEveryFieldOfEveryType) {
  if (!haveGpsdecode()) GTEST_SKIP() << kNoGpsdecode;
  const AisPositionA a1 = live_test::nordicStarPosition();
  AisPositionA a2 = a1;  // type 2, south-west, turning to port
  a2.type = 2;
  a2.mmsi = 257000002;
  a2.lat = -33.8568;
  a2.lon = -151.2153;
  a2.rot = -3.0;
  a2.nav_status = 8;
  const AisPositionA a3{.type = 3, .mmsi = 257000003};  // everything not available
  const AisStaticVoyage s5 = live_test::nordicStarVoyage();
  const AisPositionB b18 = live_test::smallOnePosition();
  const AisStaticB b24 = live_test::smallOneStatic();
  const std::string input = joined(encodeAivdm(a1)) + joined(encodeAivdm(a2)) + joined(encodeAivdm(a3)) +
                            joined(encodeAivdm(s5, {.sequence_id = 3})) + joined(encodeAivdm(b18)) + joined(encodeAivdm(b24));

  const Decoded raw = gpsdecode(input, "-u");
  ASSERT_TRUE(raw.error.empty()) << raw.error;
  ASSERT_EQ(raw.messages.size(), 6u) << input;  // gpsd reports the two parts of a 24 as one
  const json& m1 = raw.messages[0];
  EXPECT_EQ(m1["type"], 1);
  EXPECT_EQ(m1["mmsi"], 257000001);
  EXPECT_EQ(m1["status"], 0);
  EXPECT_EQ(m1["turn"], std::lround(4.733 * std::sqrt(12.5)));
  EXPECT_EQ(m1["speed"], 147);
  EXPECT_EQ(m1["accuracy"], true);
  EXPECT_EQ(m1["lat"], std::lround(55.2345678 * 600000));
  EXPECT_EQ(m1["lon"], std::lround(10.8765432 * 600000));
  EXPECT_EQ(m1["course"], 1234);
  EXPECT_EQ(m1["heading"], 125);
  EXPECT_EQ(m1["second"], 17);
  EXPECT_EQ(m1["maneuver"], 1);
  EXPECT_EQ(m1["raim"], true);
  EXPECT_EQ(m1["radio"], 81234);
  const json& m2 = raw.messages[1];
  EXPECT_EQ(m2["type"], 2);
  EXPECT_EQ(m2["lat"], std::lround(-33.8568 * 600000));
  EXPECT_EQ(m2["lon"], std::lround(-151.2153 * 600000));
  EXPECT_EQ(m2["turn"], -std::lround(4.733 * std::sqrt(3.0)));
  EXPECT_EQ(m2["status"], 8);
  const json& m3 = raw.messages[2];
  EXPECT_EQ(m3["type"], 3);
  EXPECT_EQ(m3["speed"], 1023);
  EXPECT_EQ(m3["lat"], 0x3412140);
  EXPECT_EQ(m3["lon"], 0x6791AC0);
  EXPECT_EQ(m3["course"], 3600);
  EXPECT_EQ(m3["heading"], 511);
  EXPECT_EQ(m3["second"], 60);
  EXPECT_EQ(m3["turn"], -128);
  EXPECT_EQ(m3["status"], 15);
  const json& m5 = raw.messages[3];
  EXPECT_EQ(m5["type"], 5);
  EXPECT_EQ(m5["mmsi"], 257000001);
  EXPECT_EQ(m5["imo"], 9876543);
  EXPECT_EQ(m5["callsign"], "LAXY7");
  EXPECT_EQ(m5["shipname"], "NORDIC STAR");
  EXPECT_EQ(m5["shiptype"], 70);
  EXPECT_EQ(m5["to_bow"], 120);
  EXPECT_EQ(m5["to_stern"], 30);
  EXPECT_EQ(m5["to_port"], 10);
  EXPECT_EQ(m5["to_starboard"], 12);
  EXPECT_EQ(m5["eta"], "06-21T08:30Z");
  EXPECT_EQ(m5["draught"], 74);
  EXPECT_EQ(m5["destination"], "AARHUS");
  const json& m18 = raw.messages[4];
  EXPECT_EQ(m18["type"], 18);
  EXPECT_EQ(m18["speed"], 62);
  EXPECT_EQ(m18["lat"], std::lround(55.1 * 600000));
  EXPECT_EQ(m18["lon"], std::lround(10.9 * 600000));
  EXPECT_EQ(m18["course"], 2700);
  EXPECT_EQ(m18["heading"], 268);
  EXPECT_EQ(m18["second"], 5);
  EXPECT_EQ(m18["cs"], true);
  const json& m24 = raw.messages[5];
  EXPECT_EQ(m24["type"], 24);
  EXPECT_EQ(m24["mmsi"], 257000004);
  EXPECT_EQ(m24["shipname"], "SMALL ONE");
  EXPECT_EQ(m24["shiptype"], 37);
  EXPECT_EQ(m24["callsign"], "OZ1234");
  EXPECT_EQ(m24["to_bow"], 8);
  EXPECT_EQ(m24["to_stern"], 4);
  EXPECT_EQ(m24["to_port"], 2);
  EXPECT_EQ(m24["to_starboard"], 2);

  // Scaled, the same sentences give degrees and knots.
  const Decoded scaled = gpsdecode(input, "");
  ASSERT_TRUE(scaled.error.empty()) << scaled.error;
  ASSERT_EQ(scaled.messages.size(), 6u);
  EXPECT_NEAR(scaled.messages[0]["lat"].get<double>(), 55.2345678, 1e-6);
  EXPECT_NEAR(scaled.messages[0]["lon"].get<double>(), 10.8765432, 1e-6);
  EXPECT_NEAR(scaled.messages[0]["speed"].get<double>(), 14.7, 1e-9);
  EXPECT_NEAR(scaled.messages[0]["course"].get<double>(), 123.4, 1e-9);
  EXPECT_NEAR(scaled.messages[1]["lat"].get<double>(), -33.8568, 1e-6);
  EXPECT_NEAR(scaled.messages[3]["draught"].get<double>(), 7.4, 1e-9);
}

TEST(LiveAivdm, GpsdecodeAgreesOnThePublishedExamples) {
  if (!haveGpsdecode()) GTEST_SKIP() << kNoGpsdecode;
  // The published type 5: gpsdecode reads ETA hour 14 from the payload (see above).
  const Decoded d = gpsdecode("!AIVDM,2,1,1,A,55?MbV02;H;s<HtKR20EHE:0@T4@Dn2222222216L961O5Gf0NSQEp6ClRp8,0*1C\r\n"
                              "!AIVDM,2,2,1,A,88888888880,2*25\r\n",
                              "-u");
  ASSERT_EQ(d.messages.size(), 1u);
  EXPECT_EQ(d.messages[0]["shipname"], "EVER DIADEM");
  EXPECT_EQ(d.messages[0]["eta"], "05-15T14:00Z");
}

}  // namespace
