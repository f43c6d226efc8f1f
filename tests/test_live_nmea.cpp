// NMEA 0183 sentences: the checksum against published sentences, each encoder's fields, the
// parser on garbage; and the unit conversions every live-mode field goes through.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "usvplan/core/error.hpp"
#include "usvplan/live/nmea.hpp"
#include "usvplan/live/units.hpp"

namespace {

using namespace usvplan;
using namespace usvplan::live;

constexpr UtcSeconds kNoon = 1704110401.25;  // 2024-01-01T12:00:01.25Z

std::string stripped(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s;
}

// The sentence up to and with its '*' (the checksum itself is tested on its own).
std::string head(const std::string& line) { return line.substr(0, line.find('*') + 1); }

NmeaSentence parsed(const std::string& line) {
  const auto p = parseNmea(line);
  EXPECT_TRUE(p) << line << ": " << p.error;
  return p ? *p : NmeaSentence{};
}

// ---------------------------------------------------------------------------------------------
// Units

TEST(LiveUnits, BearingsAndHeadingsConvertBothWays) {
  EXPECT_NEAR(bearingToHeading(0.0), kPi / 2, 1e-15);     // north
  EXPECT_NEAR(bearingToHeading(90.0), 0.0, 1e-15);        // east
  EXPECT_NEAR(bearingToHeading(180.0), -kPi / 2, 1e-15);  // south
  EXPECT_NEAR(std::abs(bearingToHeading(270.0)), kPi, 1e-15);  // west
  EXPECT_NEAR(headingToBearing(kPi / 2), 0.0, 1e-12);
  EXPECT_NEAR(headingToBearing(0.0), 90.0, 1e-12);
  EXPECT_NEAR(headingToBearing(-kPi / 2), 180.0, 1e-12);
  EXPECT_NEAR(headingToBearing(kPi), 270.0, 1e-12);
  for (double b = 0.0; b < 360.0; b += 7.3) EXPECT_NEAR(headingToBearing(bearingToHeading(b)), b, 1e-9) << b;
  for (double h = -3.1; h < 3.1; h += 0.37) EXPECT_NEAR(bearingToHeading(headingToBearing(h)), h, 1e-12) << h;
  // Off the origin's meridian the scenario's y axis is not true north: true east at a place
  // where it lies 0.02 rad counter-clockwise of x is heading 0.02.
  EXPECT_NEAR(bearingToHeading(90.0, 0.02), 0.02, 1e-15);
  EXPECT_NEAR(headingToBearing(0.02, 0.02), 90.0, 1e-12);
  const double below_zero = headingToBearing(kPi / 2 + 1e-17);
  EXPECT_GE(below_zero, 0.0);
  EXPECT_LT(below_zero, 360.0);
  EXPECT_EQ(wrapDegrees(-1e-17), 0.0);  // not 360
  EXPECT_EQ(wrapDegrees(720.5), 0.5);
}

TEST(LiveUnits, YawRateSignFlipsToStarboardPositive) {
  EXPECT_NEAR(yawRateToTurnRate(0.1), -0.1 * 180 / kPi, 1e-12);  // counter-clockwise = to port = negative
  EXPECT_NEAR(yawRateToTurnRate(-kPi / 180), 1.0, 1e-12);        // 1 deg/s to starboard
  EXPECT_NEAR(turnRateToYawRate(yawRateToTurnRate(0.0123)), 0.0123, 1e-15);
  EXPECT_NEAR(knotsToMps(1.0), 1852.0 / 3600.0, 1e-15);
  EXPECT_NEAR(mpsToKnots(knotsToMps(12.3)), 12.3, 1e-12);
}

TEST(LiveUnits, AisRawFieldsAndTheirNotAvailableCodes) {
  using namespace usvplan::live::ais;
  EXPECT_NEAR(*speedToMps(123), knotsToMps(12.3), 1e-12);
  EXPECT_FALSE(speedToMps(1023));
  EXPECT_NEAR(*speedToMps(1022), knotsToMps(102.2), 1e-12);
  EXPECT_EQ(mpsToSpeed(std::nullopt), 1023u);
  EXPECT_EQ(mpsToSpeed(knotsToMps(500.0)), 1022u);
  EXPECT_EQ(mpsToSpeed(-1.0), 0u);
  for (unsigned raw = 0; raw <= 1022; ++raw) ASSERT_EQ(mpsToSpeed(speedToMps(raw)), raw);

  EXPECT_EQ(*latitudeToDegrees(29028980), 29028980 / 600000.0);
  EXPECT_FALSE(latitudeToDegrees(0x3412140));  // 91°
  EXPECT_FALSE(longitudeToDegrees(0x6791AC0)); // 181°
  EXPECT_FALSE(latitudeToDegrees(54000001));   // beyond 90°
  EXPECT_EQ(degreesToLatitude(std::nullopt), 0x3412140);
  EXPECT_EQ(degreesToLongitude(std::numeric_limits<double>::quiet_NaN()), 0x6791AC0);
  EXPECT_EQ(degreesToLongitude(-123.395383333), -74037230);
  for (int raw : {-54000000, -1, 0, 1, 29028980, 54000000}) EXPECT_EQ(degreesToLatitude(latitudeToDegrees(raw)), raw);

  EXPECT_EQ(*courseToDegrees(2240), 224.0);
  EXPECT_FALSE(courseToDegrees(3600));
  EXPECT_EQ(degreesToCourse(359.97), 0u);
  EXPECT_EQ(degreesToCourse(-0.1), 3599u);
  EXPECT_EQ(*headingToDegrees(215), 215.0);
  EXPECT_FALSE(headingToDegrees(511));
  EXPECT_EQ(degreesToHeading(std::nullopt), 511u);
  EXPECT_EQ(degreesToHeading(359.6), 0u);

  EXPECT_FALSE(turnToDegreesPerMinute(-128));
  EXPECT_FALSE(turnToDegreesPerMinute(128));
  EXPECT_EQ(*turnToDegreesPerMinute(127), std::numeric_limits<double>::infinity());
  EXPECT_EQ(*turnToDegreesPerMinute(-127), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(*turnToDegreesPerMinute(0), 0.0);
  EXPECT_NEAR(*turnToDegreesPerMinute(-10), -std::pow(10 / 4.733, 2), 1e-12);  // to port
  for (int raw = -126; raw <= 126; ++raw) ASSERT_EQ(degreesPerMinuteToTurn(turnToDegreesPerMinute(raw)), raw);
  EXPECT_EQ(degreesPerMinuteToTurn(10000.0), 126);
  EXPECT_EQ(degreesPerMinuteToTurn(std::nullopt), -128);

  EXPECT_FALSE(draughtToMetres(0));
  EXPECT_EQ(*draughtToMetres(122), 12.2);
  EXPECT_EQ(metresToDraught(12.2), 122u);
  EXPECT_FALSE(lengthFromDimensions(0, 0));
  EXPECT_EQ(*lengthFromDimensions(0, 15), 15.0);
  EXPECT_EQ(*beamFromDimensions(1, 31), 32.0);
}

// ---------------------------------------------------------------------------------------------
// Checksum

TEST(LiveNmea, ChecksumMatchesPublishedSentences) {
  // The classic examples of the NMEA 0183 FAQ and gpsd's documentation.
  EXPECT_EQ(nmeaChecksum("GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,"), 0x47);
  EXPECT_EQ(nmeaChecksum("GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W"), 0x6A);
  EXPECT_EQ(nmeaChecksum("GPVTG,054.7,T,034.4,M,005.5,N,010.2,K"), 0x48);
  EXPECT_EQ(nmeaChecksum("HEHDT,341.8,T"), 0x21);
  // gpsd's test/sample.aivdm, type 1 (Kurt Schwehr's).
  EXPECT_EQ(nmeaChecksum("AIVDM,1,1,,A,15RTgt0PAso;90TKcjM8h6g208CQ,0"), 0x4A);
  EXPECT_EQ(nmeaSentence('$', "HEHDT,341.8,T"), "$HEHDT,341.8,T*21\r\n");
  EXPECT_EQ(nmeaSentence('!', "AIVDM,1,1,,A,15RTgt0PAso;90TKcjM8h6g208CQ,0"),
            "!AIVDM,1,1,,A,15RTgt0PAso;90TKcjM8h6g208CQ,0*4A\r\n");
  for (const char* line : {"$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*47",
                           "$GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W*6A",
                           "$GPVTG,054.7,T,034.4,M,005.5,N,010.2,K*48", "$HEHDT,341.8,T*21",
                           "!AIVDM,2,1,1,A,55?MbV02;H;s<HtKR20EHE:0@T4@Dn2222222216L961O5Gf0NSQEp6ClRp8,0*1C",
                           "!AIVDM,2,2,1,A,88888888880,2*25"})
    EXPECT_TRUE(parseNmea(line)) << line << ": " << parseNmea(line).error;
}

// ---------------------------------------------------------------------------------------------
// Own-ship encoders

OwnShipNmea ownShip() {
  return {.utc = kNoon, .lat = 59.9, .lon = 10.6, .sog_knots = 5.0, .cog_deg = 45.0, .heading_deg = 47.5};
}

TEST(LiveNmea, GgaCarriesTimePositionAndQuality) {
  const std::string line = encodeGga(ownShip());
  EXPECT_EQ(head(line), "$GPGGA,120001.25,5954.00000,N,01036.00000,E,1,08,1.0,0.0,M,0.0,M,,*");
  EXPECT_EQ(line.substr(line.size() - 2), "\r\n");
  const NmeaSentence s = parsed(line);
  EXPECT_EQ(s.talker, "GP");
  EXPECT_EQ(s.formatter, "GGA");
  ASSERT_EQ(s.fields.size(), 14u);
  EXPECT_LE(line.size(), kNmeaMaxLength);

  OwnShipNmea south = ownShip();
  south.lat = -33.8568;
  south.lon = -151.2153;
  const NmeaSentence ss = parsed(encodeGga(south));
  EXPECT_EQ(ss.field(1), "3351.40800");
  EXPECT_EQ(ss.field(2), "S");
  EXPECT_EQ(ss.field(3), "15112.91800");
  EXPECT_EQ(ss.field(4), "W");
  // Minutes that round up to 60 carry into the degrees.
  OwnShipNmea carry = ownShip();
  carry.lat = 59.99999999;
  carry.lon = -0.000000001;
  const NmeaSentence cs = parsed(encodeGga(carry));
  EXPECT_EQ(cs.field(1), "6000.00000");
  EXPECT_EQ(cs.field(3), "00000.00000");
}

TEST(LiveNmea, RmcVtgHdtCarrySpeedCourseHeadingAndDate) {
  const NmeaSentence rmc = parsed(encodeRmc(ownShip()));
  ASSERT_EQ(rmc.fields.size(), 12u);
  EXPECT_EQ(rmc.field(0), "120001.25");
  EXPECT_EQ(rmc.field(1), "A");
  EXPECT_EQ(rmc.field(2), "5954.00000");
  EXPECT_EQ(rmc.field(6), "5.00");
  EXPECT_EQ(rmc.field(7), "45.00");
  EXPECT_EQ(rmc.field(8), "010124");
  EXPECT_EQ(rmc.field(11), "A");
  const NmeaSentence vtg = parsed(encodeVtg(ownShip()));
  EXPECT_EQ(head(encodeVtg(ownShip())), "$GPVTG,45.00,T,,M,5.00,N,9.26,K,A*");
  EXPECT_EQ(vtg.formatter, "VTG");
  const std::string hdt = encodeHdt(ownShip());
  EXPECT_EQ(head(hdt), "$GPHDT,47.50,T*");
  EXPECT_EQ(head(encodeHdt(ownShip(), "HE")), "$HEHDT,47.50,T*");
  OwnShipNmea west = ownShip();
  west.heading_deg = -90.0;
  west.cog_deg = 360.0;
  EXPECT_EQ(parsed(encodeHdt(west)).field(0), "270.00");
  EXPECT_EQ(parsed(encodeRmc(west)).field(7), "0.00");
}

TEST(LiveNmea, TimeAndDateRoundTogetherAcrossMidnight) {
  const UtcSeconds just_before = 1704067200.0 - 0.004;  // 2023-12-31T23:59:59.996Z
  EXPECT_EQ(nmeaTime(just_before), "000000.00");
  EXPECT_EQ(nmeaDate(just_before), "010124");
  EXPECT_EQ(nmeaTime(1704067200.0 - 0.006), "235959.99");
  EXPECT_EQ(nmeaDate(1704067200.0 - 0.006), "311223");
  EXPECT_EQ(nmeaDate(951782400.0), "290200");  // 2000-02-29
  EXPECT_EQ(nmeaTime(-0.5), "235959.50");      // before the epoch
  EXPECT_EQ(nmeaDate(-0.5), "311269");
}

TEST(LiveNmea, EncodersRefuseWhatNoSentenceCanCarry) {
  OwnShipNmea bad = ownShip();
  bad.lat = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(encodeGga(bad), Error);
  bad = ownShip();
  bad.lon = 181.0;
  EXPECT_THROW(encodeRmc(bad), Error);
  bad = ownShip();
  bad.utc = std::numeric_limits<double>::infinity();
  EXPECT_THROW(encodeGga(bad), Error);
  bad = ownShip();
  bad.heading_deg = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(encodeHdt(bad), Error);
  EXPECT_THROW(encodeGga(ownShip(), "gps"), Error);
  try {
    bad = ownShip();
    bad.lat = std::numeric_limits<double>::quiet_NaN();
    encodeGga(bad);
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "GGA: latitude is nan, not a number NMEA can carry");
  }
}

// ---------------------------------------------------------------------------------------------
// Autopilot sentences

TEST(LiveNmea, ApbCarriesTheHeadingToSteerInFields13And14) {
  ApbFields f;
  f.cross_track_error_m = 92.6;  // 0.05 nm right of the track: steer left
  f.bearing_origin_to_destination = 44.96;
  f.destination_id = "WP3";
  f.bearing_to_destination = 46.04;
  f.heading_to_steer = 47.46;
  const std::string line = encodeApb(f);
  EXPECT_EQ(head(line), "$INAPB,A,A,0.050,L,N,V,V,45.0,T,WP3,46.0,T,47.5,T,A*");
  const NmeaSentence s = parsed(line);
  ASSERT_EQ(s.fields.size(), 15u);
  EXPECT_EQ(s.field(12), "47.5");  // field 13: heading to steer
  EXPECT_EQ(s.field(13), "T");     // field 14: true
  const auto back = decodeApb(s);
  ASSERT_TRUE(back) << back.error;
  EXPECT_TRUE(back->valid);
  EXPECT_NEAR(back->cross_track_error_m, 92.6, 1.0);
  EXPECT_EQ(back->destination_id, "WP3");
  EXPECT_EQ(back->heading_to_steer, 47.5);
  EXPECT_EQ(back->bearing_to_destination, 46.0);
  EXPECT_EQ(back->mode, 'A');

  f.valid = false;
  f.cross_track_error_m = -10.0;
  f.destination_id = "A,B*C$long name";
  f.arrival_circle_entered = true;
  const NmeaSentence v = parsed(encodeApb(f, "GP"));
  EXPECT_EQ(v.field(0), "V");
  EXPECT_EQ(v.field(1), "V");
  EXPECT_EQ(v.field(3), "R");
  EXPECT_EQ(v.field(5), "A");
  EXPECT_EQ(v.field(9), "A_B_C_long");  // reserved characters replaced, cut to 10
  EXPECT_EQ(v.field(14), "N");
  EXPECT_FALSE(decodeApb(parsed(encodeGga(ownShip()))));
}

TEST(LiveNmea, SpeedDemandSentenceRoundTrips) {
  SpeedDemand d{3.204, -1.5, DemandMode::Autonomous, kNoon};
  const std::string line = encodeSpeedDemand(d);
  EXPECT_EQ(head(line), "$PUSVS,3.20,-1.50,A,120001.25*");
  const NmeaSentence s = parsed(line);
  EXPECT_TRUE(s.proprietary());
  EXPECT_EQ(s.formatter, "USVS");
  const auto back = decodeSpeedDemand(s, kNoon + 5.0);
  ASSERT_TRUE(back) << back.error;
  EXPECT_EQ(back->speed, 3.20);
  EXPECT_EQ(back->turn_rate, -1.5);
  EXPECT_EQ(back->mode, DemandMode::Autonomous);
  EXPECT_NEAR(back->utc, kNoon, 1e-6);
  // The time of day is taken on the day nearest the reference: just after midnight, a demand
  // of 23:59:59 is yesterday's.
  const auto late = decodeSpeedDemand(parsed(encodeSpeedDemand({0, 0, DemandMode::SafeState, 1704067199.0})), 1704067201.0);
  ASSERT_TRUE(late);
  EXPECT_NEAR(late->utc, 1704067199.0, 1e-6);
  EXPECT_EQ(late->mode, DemandMode::SafeState);
  EXPECT_EQ(parsed(encodeSpeedDemand({-0.001, 0.004, DemandMode::Void, kNoon})).field(0), "0.00");  // no "-0.00"
  EXPECT_FALSE(decodeSpeedDemand(parsed(nmeaSentence('$', "PUSVS,1.0,x,A,120000.00")), kNoon));
  EXPECT_FALSE(decodeSpeedDemand(parsed(nmeaSentence('$', "PUSVS,1.0,0,Q,120000.00")), kNoon));
  EXPECT_FALSE(decodeSpeedDemand(parsed(nmeaSentence('$', "PUSVS,1.0,0,A,990000.00")), kNoon));
  EXPECT_FALSE(decodeSpeedDemand(parsed(nmeaSentence('$', "PUSVS,1.0")), kNoon));
  EXPECT_THROW(encodeSpeedDemand({std::numeric_limits<double>::quiet_NaN(), 0, DemandMode::Autonomous, kNoon}), Error);
}

TEST(LiveNmea, EverySentenceFitsTheStandardLength) {
  OwnShipNmea s = ownShip();
  s.lat = -89.99999;
  s.lon = -179.99999;
  s.sog_knots = 99.99;
  s.cog_deg = 359.99;
  s.altitude = -9999.9;
  for (const std::string& line : {encodeGga(s), encodeRmc(s), encodeVtg(s), encodeHdt(s)})
    EXPECT_LE(line.size(), kNmeaMaxLength) << line;
  ApbFields f;
  f.cross_track_error_m = 1e9;
  f.destination_id = std::string(40, 'X');
  f.bearing_origin_to_destination = f.bearing_to_destination = f.heading_to_steer = 359.94;
  EXPECT_LE(encodeApb(f).size(), kNmeaMaxLength) << encodeApb(f);
  EXPECT_LE(encodeSpeedDemand({1e9, -1e9, DemandMode::Autonomous, kNoon}).size(), kNmeaMaxLength);
}

// ---------------------------------------------------------------------------------------------
// Parser

TEST(LiveNmea, ParserSplitsAddressAndFields) {
  const auto p = parseNmea("$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*47\r\n");
  ASSERT_TRUE(p) << p.error;
  EXPECT_EQ(p->start, '$');
  EXPECT_EQ(p->address, "GPGGA");
  EXPECT_EQ(p->talker, "GP");
  EXPECT_EQ(p->formatter, "GGA");
  EXPECT_EQ(p->fields.size(), 14u);
  EXPECT_EQ(p->field(0), "123519");
  EXPECT_EQ(p->field(13), "");
  EXPECT_EQ(p->field(99), "");
  EXPECT_TRUE(p->had_checksum);
  const auto tagged = parseNmea("\\s:r003669945,c:1241544035*4A\\!AIVDM,1,1,,A,15RTgt0PAso;90TKcjM8h6g208CQ,0*4A");
  ASSERT_TRUE(tagged) << tagged.error;
  EXPECT_EQ(tagged->start, '!');
  EXPECT_EQ(tagged->field(4), "15RTgt0PAso;90TKcjM8h6g208CQ");
  EXPECT_TRUE(parseNmea("$GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W*6a"));  // lower-case hex
  const auto unchecked = parseNmea("$GPHDT,1.0,T", {false, kNmeaMaxLength});
  ASSERT_TRUE(unchecked);
  EXPECT_FALSE(unchecked->had_checksum);
}

TEST(LiveNmea, ParserRefusesGarbageWithAReason) {
  const auto reason = [](std::string_view line) { return parseNmea(line).error; };
  EXPECT_EQ(reason(""), "an empty line");
  EXPECT_EQ(reason("\r\n"), "an empty line");
  EXPECT_EQ(reason("GPGGA,1*00"), "starts with 'G', not '$' or '!'");
  EXPECT_EQ(reason(std::string("\x01$GP", 4)), "starts with byte 0x01, not '$' or '!'");
  EXPECT_EQ(reason("$HEHDT,341.8,T"), "no checksum ('*hh' missing)");
  EXPECT_EQ(reason("$HEHDT,341.8,T*22"), "checksum 22 given, 21 computed");
  EXPECT_EQ(reason("$HEHDT,341.8,T*2"), "checksum '2' is not two hex digits");
  EXPECT_EQ(reason("$HEHDT,341.8,T*ZZ"), "checksum 'ZZ' is not two hex digits");
  EXPECT_EQ(reason("$HEHDT,341.8,T*21junk"), "text after the checksum: 'junk'");
  EXPECT_EQ(reason(std::string("$HEHDT,3\x07" "41.8,T*21")), "byte 0x07 at column 9");
  EXPECT_EQ(reason("$HEHDT,3$41.8,T*21"), "reserved character '$' at column 9");
  EXPECT_EQ(reason(nmeaSentence('$', "GPG,1")), "address field 'GPG' is not a talker and a sentence formatter");
  EXPECT_EQ(reason(nmeaSentence('$', "gpgga,1")), "address field 'gpgga' is not a talker and a sentence formatter");
  EXPECT_EQ(reason("$" + std::string(100, 'A') + "*00"), "106 characters, more than the 82 NMEA 0183 allows");
  EXPECT_EQ(reason("\\s:unclosed tag block $GPHDT"), "a tag block ('\\') that is never closed");
}

TEST(LiveNmea, ParserRefusesEveryTruncationAndEveryFlippedCharacter) {
  for (const std::string& line : {stripped(encodeGga(ownShip())), stripped(encodeRmc(ownShip())),
                                 std::string("!AIVDM,1,1,,A,15RTgt0PAso;90TKcjM8h6g208CQ,0*4A")}) {
    ASSERT_TRUE(parseNmea(line)) << line;
    for (std::size_t n = 0; n < line.size(); ++n)
      EXPECT_FALSE(parseNmea(line.substr(0, n))) << "a prefix of " << n << " characters was accepted: " << line;
    for (std::size_t i = 1; i < line.find('*'); ++i) {
      std::string bad = line;
      bad[i] = static_cast<char>(bad[i] ^ 0x01);
      const auto p = parseNmea(bad);
      EXPECT_FALSE(p) << bad;
      EXPECT_FALSE(p.error.empty());
    }
  }
}

TEST(LiveNmea, ParserSurvivesRandomBytes) {
  std::mt19937 rng(20240101);
  std::uniform_int_distribution<int> byte(0, 255), length(0, 300), pick(0, 3);
  const std::string valid = stripped(encodeRmc(ownShip()));
  int accepted = 0;
  for (int i = 0; i < 20000; ++i) {
    std::string s;
    switch (pick(rng)) {
      case 0:  // pure noise
        for (int n = length(rng); n-- > 0;) s += static_cast<char>(byte(rng));
        break;
      case 1:  // noise after a start delimiter
        s = "$";
        for (int n = length(rng) % 90; n-- > 0;) s += static_cast<char>(byte(rng));
        break;
      case 2: {  // a valid sentence with a few bytes replaced
        s = valid;
        for (int n = 1 + byte(rng) % 3; n-- > 0;) s[static_cast<std::size_t>(byte(rng)) % s.size()] = static_cast<char>(byte(rng));
        break;
      }
      default:  // printable noise that looks like fields
        s = "$GP";
        for (int n = length(rng) % 80; n-- > 0;) s += ",*0123456789ABCDEF.NSEW"[byte(rng) % 23];
        break;
    }
    const auto p = parseNmea(s);
    if (p) {
      ++accepted;
      EXPECT_EQ(nmeaChecksum(std::string_view(s).substr(1, s.find('*') - 1)),
                std::stoi(s.substr(s.find('*') + 1, 2), nullptr, 16));
    } else {
      EXPECT_FALSE(p.error.empty());
      EXPECT_EQ(p.error.find('\n'), std::string::npos) << "a reason is one line";
    }
  }
  EXPECT_LT(accepted, 200) << "random bytes should almost never pass a checksum";
}

TEST(LiveNmea, SplitsADatagramIntoLines) {
  const auto lines = splitNmeaLines("$A*00\r\n$B*00\n\n$C*00\r$D");
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0], "$A*00");
  EXPECT_EQ(lines[2], "$C*00");
  EXPECT_EQ(lines[3], "$D");
  EXPECT_TRUE(splitNmeaLines("").empty());
  EXPECT_TRUE(splitNmeaLines("\r\n\r\n").empty());
}

}  // namespace
