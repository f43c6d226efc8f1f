// The plausibility filter: what cannot be right is discarded with a one-line reason; what can
// is accepted; a bad reference does not lock the filter for ever.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <regex>
#include <string>

#include "live_samples.hpp"
#include "usvplan/live/plausibility.hpp"
#include "usvplan/live/units.hpp"

namespace {

using namespace usvplan;
using namespace usvplan::live;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr UtcSeconds kT0 = 1704110400.0;

// A fix `north` metres north of (55.2, 10.85) at t0 + dt.
OwnFix fixAt(double north, double dt, std::optional<double> sog = 5.0) {
  OwnFix f;
  f.mode = 3;
  f.utc = kT0 + dt;
  f.utc_received = kT0 + dt + 0.05;
  f.lat = 55.2 + north / 111195.0;  // metres per degree of latitude on the mean sphere
  f.lon = 10.85;
  f.sog = sog;
  f.cog = 0.0;
  return f;
}

using live_test::docTable;

PlausibilityLimits limits() {
  PlausibilityLimits l;
  l.vessel_speed = 6.0;  // max 6 × 1.5 + 2 = 11 m/s
  return l;
}

TEST(LivePlausibility, GreatCircleDistance) {
  EXPECT_NEAR(greatCircleDistance({0, 0}, {0, 1}), 111195.0, 1.0);
  EXPECT_NEAR(greatCircleDistance({55.2, 10.85}, {55.2, 10.85}), 0.0, 1e-9);
  EXPECT_NEAR(greatCircleDistance({89.9, 0}, {89.9, 180}), 2 * 0.1 * 111195.0, 1.0);
  EXPECT_NEAR(greatCircleDistance({0, 179.9}, {0, -179.9}), 0.2 * 111195.0, 1.0);  // across the antimeridian
}

TEST(LivePlausibility, AcceptsASteadyTrack) {
  FixFilter f(limits());
  EXPECT_EQ(f.limits().maxSpeed(), 11.0);
  for (int i = 0; i < 10; ++i) {
    const Verdict v = f.check(fixAt(5.0 * i, i));
    EXPECT_TRUE(v.accepted) << v.reason;
    EXPECT_EQ(v.reason, "");
  }
  ASSERT_TRUE(f.reference());
  EXPECT_EQ(f.reference()->utc, kT0 + 9);
}

TEST(LivePlausibility, DiscardsWhatCannotBeRightWithAReason) {
  FixFilter f(limits());
  ASSERT_TRUE(f.check(fixAt(0, 0)).accepted);
  OwnFix nofix = fixAt(5, 1);
  nofix.mode = 1;
  EXPECT_EQ(f.check(nofix).reason, "no fix (mode 1)");
  OwnFix nan = fixAt(5, 1);
  nan.lat = kNaN;
  EXPECT_EQ(f.check(nan).reason, "latitude is NaN");
  nan = fixAt(5, 1);
  nan.lon = kNaN;
  EXPECT_EQ(f.check(nan).reason, "longitude is NaN");
  OwnFix inf = fixAt(5, 1);
  inf.lat = std::numeric_limits<double>::infinity();
  EXPECT_EQ(f.check(inf).reason, "a position at infinity");
  OwnFix off = fixAt(5, 1);
  off.lat = 91.0;
  EXPECT_EQ(f.check(off).reason, "latitude 91 is beyond ±90°");
  EXPECT_EQ(f.check(fixAt(5, 1, 25.0)).reason, "speed over ground 25.0 m/s, beyond the vessel's 11.0 m/s");
  EXPECT_EQ(f.check(fixAt(3200, 1)).reason, "a jump of 3.2 km (more than the 1.0 km allowed)");
  EXPECT_EQ(f.check(fixAt(100, 1)).reason, "a jump of 100 m in 1.0 s (at most 41 m: 11.0 m/s for 1.0 s + 30 m)");
  EXPECT_EQ(f.check(fixAt(0, -2)).reason, "2.00 s older than the previous fix");
  OwnFix nancog = fixAt(5, 1);
  nancog.cog = kNaN;
  EXPECT_EQ(f.check(nancog).reason, "course over ground is not finite");
  // None of them moved the reference.
  EXPECT_EQ(f.reference()->utc, kT0);
  EXPECT_TRUE(f.check(fixAt(8, 1)).accepted);
}

TEST(LivePlausibility, FixesWithoutTimeUseTheirArrival) {
  FixFilter f(limits());
  OwnFix a = fixAt(0, 0), b = fixAt(30, 3);
  a.utc = b.utc = kNaN;  // GGA before any RMC: gpsd gives no time
  EXPECT_TRUE(f.check(a).accepted);
  EXPECT_TRUE(f.check(b).accepted) << f.check(b).reason;
  OwnFix c = fixAt(200, 3.5);
  c.utc = kNaN;
  EXPECT_FALSE(f.check(c).accepted);
}

TEST(LivePlausibility, ABadReferenceIsLeftBehindAfterTheReanchorTime) {
  FixFilter f(limits());
  ASSERT_TRUE(f.check(fixAt(50000, 0)).accepted);  // a glitch 50 km off becomes the first reference
  for (int i = 1; i <= 30; ++i) EXPECT_FALSE(f.check(fixAt(5.0 * i, i)).accepted) << i;
  const Verdict v = f.check(fixAt(5.0 * 31, 31));
  EXPECT_TRUE(v.accepted);
  EXPECT_EQ(v.reason.substr(0, 33), "re-anchored after 31 s without an");
  EXPECT_TRUE(f.check(fixAt(5.0 * 32, 32)).accepted);
  f.reset();
  EXPECT_FALSE(f.reference());
}

TEST(LivePlausibility, AisTargetsAreCheckedPerMmsi) {
  AisFilter f;
  AisReport r;
  r.mmsi = 257000001;
  r.type = 1;
  r.utc_received = kT0;
  r.position = LatLon{55.2, 10.85};
  r.sog = 8.0;
  EXPECT_TRUE(f.check(r).accepted);
  AisReport other = r;
  other.mmsi = 257000002;
  other.position = LatLon{55.5, 10.85};  // 33 km away, but another ship
  EXPECT_TRUE(f.check(other).accepted);
  EXPECT_EQ(f.targets(), 2u);
  AisReport jump = r;
  jump.utc_received = kT0 + 10;
  jump.position = LatLon{55.25, 10.85};
  EXPECT_EQ(f.check(jump).reason, "MMSI 257000001: a jump of 5.6 km (more than the 5.0 km allowed)");
  AisReport fast = r;
  fast.utc_received = kT0 + 10;
  fast.sog = 60.0;
  EXPECT_EQ(f.check(fast).reason, "MMSI 257000001: speed over ground 60.0 m/s, beyond 35.0 m/s");
  AisReport nopos = r;
  nopos.position.reset();
  EXPECT_EQ(f.check(nopos).reason, "MMSI 257000001: position not available");
  AisReport nan = r;
  nan.position = LatLon{kNaN, 10.0};
  EXPECT_EQ(f.check(nan).reason, "MMSI 257000001: latitude is NaN");
  AisReport zero = r;
  zero.mmsi = 0;
  EXPECT_EQ(f.check(zero).reason, "MMSI 0 is not nine digits");
  AisReport stat;
  stat.mmsi = 257000003;
  stat.type = 5;
  stat.utc_received = kT0;
  stat.name = "NORDIC STAR";
  EXPECT_TRUE(f.check(stat).accepted);
  AisReport ok = r;
  ok.utc_received = kT0 + 10;
  ok.position = LatLon{55.2 + 80.0 / 111195.0, 10.85};
  EXPECT_TRUE(f.check(ok).accepted) << f.check(ok).reason;
  f.forgetOlderThan(kT0 + 5);
  EXPECT_EQ(f.targets(), 1u);
}

TEST(LivePlausibility, DocumentedLimitsAreTheCodesDefaults) {
  const PlausibilityLimits fix;
  const std::map<std::string, double> want = {{"vessel_speed", fix.vessel_speed},     {"speed_factor", fix.speed_factor},
                                              {"speed_margin", fix.speed_margin},     {"max_jump", fix.max_jump},
                                              {"position_noise", fix.position_noise}, {"reanchor_after", fix.reanchor_after}};
  EXPECT_EQ(docTable("| limit | default | meaning |"), want) << "docs/live.md, the own fix's limits";
  const AisPlausibilityLimits ais;
  const std::map<std::string, double> want_ais = {{"max_speed", ais.max_speed},
                                                  {"max_jump", ais.max_jump},
                                                  {"position_noise", ais.position_noise},
                                                  {"reanchor_after", ais.reanchor_after}};
  EXPECT_EQ(docTable("| AIS limit | default | meaning |"), want_ais) << "docs/live.md, the AIS limits";
}

}  // namespace
