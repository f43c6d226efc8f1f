// The gpsd side: the decoder on gpsd's JSON lines (canned, as gpsd 3.22 writes them), and the
// client against a real gpsd started by the test (tests/gpsd_fixture.hpp): NMEA and AIVDM sent
// to gpsd's UDP source come back as OwnFix and AisReport with the values sent; gpsd killed
// mid-run and started again is reconnected with a visible back-off; garbage into gpsd does not
// break the client; no poll waits longer than asked.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "gpsd_fixture.hpp"
#include "live_samples.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/live/aivdm.hpp"
#include "usvplan/live/gpsd_client.hpp"
#include "usvplan/live/gpsd_decoder.hpp"
#include "usvplan/live/nmea.hpp"
#include "usvplan/live/units.hpp"

namespace {

using namespace usvplan;
using namespace usvplan::live;
using namespace std::chrono_literals;

// The report as a T, or nullptr. The pointer lives as long as the report: keep the report.
template <class T>
const T* as(const GpsdReport& r) {
  return std::get_if<T>(&r);
}
template <class T>
const T* as(GpsdReport&&) = delete;  // a pointer into a temporary would dangle

// A copy of the report as a T (a failure when it is something else).
template <class T>
std::optional<T> reportAs(const GpsdReport& r) {
  if (const T* p = std::get_if<T>(&r)) return *p;
  ADD_FAILURE() << "the report is another kind (index " << r.index() << ")";
  return std::nullopt;
}

// ---------------------------------------------------------------------------------------------
// Decoder

using live_test::docTable;

constexpr UtcSeconds kT = 1704110401.0;

TEST(LiveGpsdDecoder, TpvBecomesAnOwnFix) {
  GpsdDecoder d;
  const auto r = d.decode(
      R"({"class":"TPV","device":"udp://127.0.0.1:29472","mode":3,"time":"2024-01-01T12:00:01.250Z","ept":0.005,)"
      R"("lat":59.900000000,"lon":10.600000000,"altHAE":0.0000,"track":45.0000,"magtrack":48.5032,"speed":2.572,"eph":19.000})"
      "\r\n",
      kT + 0.3);
  const OwnFix* f = as<OwnFix>(r);
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->mode, 3);
  EXPECT_EQ(f->utc, 1704110401.25);
  EXPECT_EQ(f->utc_received, kT + 0.3);
  EXPECT_EQ(f->lat, 59.9);
  EXPECT_EQ(f->lon, 10.6);
  EXPECT_EQ(f->cog, 45.0);
  EXPECT_EQ(f->sog, 2.572);
  EXPECT_FALSE(f->heading);
  EXPECT_EQ(f->json.back(), '}');  // the line without its "\r\n"

  const std::optional<OwnFix> none = reportAs<OwnFix>(d.decode(R"({"class":"TPV","device":"x","mode":1})", kT));
  ASSERT_TRUE(none);
  EXPECT_EQ(none->mode, 1);
  EXPECT_TRUE(std::isnan(none->lat));
  EXPECT_TRUE(std::isnan(none->utc));
  EXPECT_FALSE(none->cog);
  const std::optional<OwnFix> untimed = reportAs<OwnFix>(d.decode(R"({"class":"TPV","mode":3,"lat":59.9,"lon":10.6})", kT));
  ASSERT_TRUE(untimed);
  EXPECT_TRUE(std::isnan(untimed->utc));  // GGA before any RMC
  const std::optional<OwnFix> inf = reportAs<OwnFix>(d.decode(R"({"class":"TPV","mode":3,"lat":1e999,"lon":-5})", kT));
  ASSERT_TRUE(inf);
  EXPECT_TRUE(std::isinf(inf->lat));  // passed on: the plausibility filter refuses it
}

TEST(LiveGpsdDecoder, AttGivesTheHeadingAndTheNextFixesCarryIt) {
  GpsdDecoder d(GpsdDecoderOptions{1.5});
  const std::optional<OwnHeading> h = reportAs<OwnHeading>(d.decode(R"({"class":"ATT","device":"udp://x","heading":48.500})", kT));
  ASSERT_TRUE(h);
  EXPECT_EQ(h->heading, 48.5);
  const std::string tpv = R"({"class":"TPV","mode":3,"time":"2024-01-01T12:00:01.000Z","lat":59.9,"lon":10.6})";
  EXPECT_EQ(reportAs<OwnFix>(d.decode(tpv, kT + 1.0))->heading, 48.5);
  EXPECT_FALSE(reportAs<OwnFix>(d.decode(tpv, kT + 1.6))->heading);  // too old
  EXPECT_FALSE(reportAs<OwnFix>(d.decode(tpv, kT - 1.0))->heading);  // a fix before the heading
  d.decode(R"({"class":"ATT","heading":361.0})", kT + 2.0);
  EXPECT_EQ(reportAs<OwnFix>(d.decode(tpv, kT + 2.0))->heading, 1.0);
  d.reset();
  EXPECT_FALSE(reportAs<OwnFix>(d.decode(tpv, kT + 2.0))->heading);
  const std::optional<GpsdOther> o = reportAs<GpsdOther>(d.decode(R"({"class":"ATT","device":"x","pitch":1.0})", kT));
  ASSERT_TRUE(o);
  EXPECT_EQ(o->note, "an ATT without a heading");
  // gpsd 3.22's malformed ATT, once the device has carried AIS: the heading is still taken.
  const auto broken = reportAs<OwnHeading>(d.decode(
      R"({"class":"ATT","device":"udp://127.0.0.1:29472",,"time":"1970-01-01T00:00:05.352Z""heading":47.500,)"
      R"("pitch":0.00,"yaw":0.00,"roll":0.00,"dip":0.000,"acc_y":3311680.643,"depth":0.000})",
      kT));
  ASSERT_TRUE(broken);
  EXPECT_EQ(broken->heading, 47.5);
  EXPECT_TRUE(reportAs<GpsdOther>(d.decode(R"({"class":"ATT",,"heading":47.5x})", kT)));
  EXPECT_TRUE(reportAs<GpsdOther>(d.decode(R"({"class":"ATT",,"heading":1,"heading":2})", kT)));
}

TEST(LiveGpsdDecoder, AisLinesBecomeReportsInSiUnits) {
  GpsdDecoder d;
  const std::optional<AisReport> a1 = reportAs<AisReport>(d.decode(
      R"({"class":"AIS","device":"stdin","type":1,"repeat":0,"mmsi":371798000,"scaled":false,"status":0,)"
      R"("status_text":"Under way using engine","turn":-127,"speed":123,"accuracy":true,"lon":-74037230,)"
      R"("lat":29028980,"course":2240,"heading":215,"second":33,"maneuver":0,"raim":false,"radio":34017})",
      kT));
  ASSERT_TRUE(a1);
  EXPECT_EQ(a1->mmsi, 371798000u);
  EXPECT_EQ(a1->type, 1u);
  EXPECT_EQ(a1->utc_received, kT);
  ASSERT_TRUE(a1->position);
  EXPECT_EQ(a1->position->lat, 29028980 / 600000.0);
  EXPECT_EQ(a1->position->lon, -74037230 / 600000.0);
  EXPECT_EQ(a1->sog, knotsToMps(12.3));
  EXPECT_EQ(a1->cog, 224.0);
  EXPECT_EQ(a1->heading, 215.0);
  EXPECT_EQ(a1->rot, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(a1->nav_status, 0u);
  EXPECT_EQ(a1->second, 33u);
  EXPECT_TRUE(a1->accuracy);

  const std::optional<AisReport> na = reportAs<AisReport>(d.decode(
      R"({"class":"AIS","type":3,"mmsi":257000003,"scaled":false,"status":15,"turn":-128,"speed":1023,)"
      R"("accuracy":false,"lon":108600000,"lat":54600000,"course":3600,"heading":511,"second":60})",
      kT));
  ASSERT_TRUE(na);
  EXPECT_FALSE(na->position);
  EXPECT_FALSE(na->sog);
  EXPECT_FALSE(na->cog);
  EXPECT_FALSE(na->heading);
  EXPECT_FALSE(na->rot);
  EXPECT_FALSE(na->second);

  const std::optional<AisReport> a5 = reportAs<AisReport>(d.decode(
      R"({"class":"AIS","device":"stdin","type":5,"repeat":0,"mmsi":351759000,"scaled":false,"imo":9134270,)"
      R"("ais_version":0,"callsign":"3FOF8","shipname":"EVER DIADEM","shiptype":70,"to_bow":225,"to_stern":70,)"
      R"("to_port":1,"to_starboard":31,"epfd":1,"eta":"05-15T14:00Z","draught":122,"destination":"NEW YORK","dte":0})",
      kT));
  ASSERT_TRUE(a5);
  EXPECT_EQ(a5->type, 5u);
  EXPECT_EQ(a5->name, "EVER DIADEM");
  EXPECT_EQ(a5->callsign, "3FOF8");
  EXPECT_EQ(a5->destination, "NEW YORK");
  EXPECT_EQ(a5->imo, 9134270u);
  EXPECT_EQ(a5->ship_type, 70u);
  EXPECT_EQ(a5->length, 295.0);
  EXPECT_EQ(a5->beam, 32.0);
  EXPECT_EQ(a5->draught, 12.2);
  EXPECT_FALSE(a5->position);

  const std::optional<AisReport> a18 = reportAs<AisReport>(d.decode(
      R"({"class":"AIS","type":18,"repeat":0,"mmsi":338087471,"scaled":false,"reserved":0,"speed":1,)"
      R"("accuracy":false,"lon":-44443279,"lat":24410724,"course":796,"heading":511,"second":49,"regional":0,)"
      R"("cs":true,"display":false,"dsc":true,"band":true,"msg22":true,"raim":true,"radio":917510})",
      kT));
  ASSERT_TRUE(a18);
  EXPECT_EQ(a18->type, 18u);
  EXPECT_EQ(a18->sog, knotsToMps(0.1));
  EXPECT_EQ(a18->cog, 79.6);
  EXPECT_FALSE(a18->heading);
  EXPECT_EQ(a18->position->lat, 24410724 / 600000.0);

  const std::optional<AisReport> a19 = reportAs<AisReport>(d.decode(
      R"({"class":"AIS","type":19,"repeat":0,"mmsi":367059850,"scaled":false,"reserved":248,"speed":87,)"
      R"("accuracy":false,"lon":-53286235,"lat":17726217,"course":3359,"heading":511,"second":46,"regional":4,)"
      R"("shipname":"CAPT.J.RIMES","shiptype":70,"to_bow":5,"to_stern":21,"to_port":4,"to_starboard":4,)"
      R"("epfd":1,"raim":false,"dte":0,"assigned":false})",
      kT));
  ASSERT_TRUE(a19);
  EXPECT_EQ(a19->name, "CAPT.J.RIMES");
  EXPECT_EQ(a19->length, 26.0);
  EXPECT_EQ(a19->beam, 8.0);
  EXPECT_EQ(a19->sog, knotsToMps(8.7));

  const std::optional<AisReport> a24 = reportAs<AisReport>(d.decode(
      R"({"class":"AIS","type":24,"repeat":0,"mmsi":271041815,"scaled":false,"shipname":"PROGUY","shiptype":60,)"
      R"("vendorid":"1D00014","model":12,"serial":199796,"callsign":"TC6163","to_bow":0,"to_stern":15,)"
      R"("to_port":0,"to_starboard":5})",
      kT));
  ASSERT_TRUE(a24);
  EXPECT_EQ(a24->name, "PROGUY");
  EXPECT_EQ(a24->callsign, "TC6163");
  EXPECT_EQ(a24->ship_type, 60u);
  EXPECT_EQ(a24->length, 15.0);
  EXPECT_EQ(a24->beam, 5.0);
}

TEST(LiveGpsdDecoder, WhatItCannotUseBecomesGpsdOther) {
  GpsdDecoder d;
  const auto other = [&](const std::string& line) {
    const std::optional<GpsdOther> o = reportAs<GpsdOther>(d.decode(line, kT));
    return o ? *o : GpsdOther{};
  };
  EXPECT_EQ(other(R"({"class":"VERSION","release":"3.22","rev":"3.22","proto_major":3,"proto_minor":14})").json_class, "VERSION");
  EXPECT_EQ(other(R"({"class":"SKY","device":"x","satellites":[]})").note, "");
  EXPECT_EQ(other("not json at all").note, "not a JSON object");
  EXPECT_EQ(other("").note, "not a JSON object");
  EXPECT_EQ(other(R"({"class":"TPV","mode":"three","lat":"garbage"})").note, "a TPV libgps could not read");
  EXPECT_EQ(other(R"({"class":"AIS","type":1,"mmsi":1,"scaled":true,"turn":"fastleft","speed":12.3})").note,
            "an AIS line libgps could not read (gpsd must send it unscaled)");
  EXPECT_EQ(other(R"({"class":"AIS","type":4,"mmsi":3669702,"scaled":false})").note,
            "AIS message type 4 is not a ship's position or static report");
  EXPECT_EQ(other("{" + std::string(20000, ' ') + "}").note, "a line of 20002 bytes, longer than the 16384 read");
  EXPECT_EQ(other(std::string("{\"class\":\"TPV\"\0}", 16)).note, "a NUL byte in the line");
  // Random bytes after a brace: never a crash, always some report.
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> byte(1, 255), len(0, 400);
  const std::vector<std::string> seeds = {R"({"class":"TPV","mode":3,"lat":)", R"({"class":"AIS","type":5,"shipname":")",
                                          R"({"class":"ATT","heading":)", "{"};
  for (int i = 0; i < 3000; ++i) {
    std::string s = seeds[static_cast<std::size_t>(i) % seeds.size()];
    for (int n = len(rng); n-- > 0;) s += static_cast<char>(byte(rng));
    const GpsdReport r = d.decode(s, kT);
    EXPECT_FALSE(std::holds_alternative<GpsdLink>(r));
  }
}

// The replay property: the same lines at the same arrival times give the same reports, bit for bit.
TEST(LiveGpsdDecoder, DecodingIsAPureFunctionOfTheLines) {
  const std::vector<std::pair<std::string, UtcSeconds>> log = {
      {R"({"class":"ATT","heading":48.5})", kT},
      {R"({"class":"TPV","mode":3,"time":"2024-01-01T12:00:01.000Z","lat":59.9,"lon":10.6,"track":45.0,"speed":2.572})", kT + 0.1},
      {R"({"class":"AIS","type":1,"mmsi":257000001,"scaled":false,"status":0,"turn":3,"speed":147,"accuracy":true,"lon":6525926,"lat":33140741,"course":1234,"heading":125,"second":17})", kT + 0.2},
      {R"({"class":"TPV","mode":2,"lat":59.90001,"lon":10.60002})", kT + 1.1},
  };
  const auto run = [&] {
    GpsdDecoder d;
    std::vector<GpsdReport> out;
    for (const auto& [line, t] : log) out.push_back(d.decode(line, t));
    return out;
  };
  const auto a = run(), b = run();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].index(), b[i].index());
    if (const auto* f = as<OwnFix>(a[i])) {
      const auto* g = as<OwnFix>(b[i]);
      EXPECT_EQ(std::memcmp(&f->lat, &g->lat, sizeof f->lat), 0);
      EXPECT_EQ(std::memcmp(&f->lon, &g->lon, sizeof f->lon), 0);
      EXPECT_EQ(f->heading, g->heading);
      EXPECT_EQ(f->cog, g->cog);
      EXPECT_EQ(std::isnan(f->utc), std::isnan(g->utc));
    }
    if (const auto* r = as<AisReport>(a[i])) {
      const auto* s = as<AisReport>(b[i]);
      EXPECT_EQ(r->position->lat, s->position->lat);
      EXPECT_EQ(r->sog, s->sog);
      EXPECT_EQ(r->rot, s->rot);
    }
  }
  EXPECT_EQ(as<OwnFix>(a[1])->heading, 48.5);
  EXPECT_EQ(as<OwnFix>(a[3])->heading, 48.5);  // 1.1 s after the heading: within the 2 s
}

TEST(LiveGpsdDecoder, ParsesGpsdAddresses) {
  GpsdClientOptions o;
  parseGpsdAddress("10.0.0.5:3000", o);
  EXPECT_EQ(o.host, "10.0.0.5");
  EXPECT_EQ(o.port, "3000");
  parseGpsdAddress("boat.local", o);
  EXPECT_EQ(o.host, "boat.local");
  EXPECT_EQ(o.port, "2947");
  parseGpsdAddress("[::1]:2948", o);
  EXPECT_EQ(o.host, "::1");
  EXPECT_EQ(o.port, "2948");
  EXPECT_THROW(parseGpsdAddress("host:0", o), InputError);
  EXPECT_THROW(parseGpsdAddress("host:x", o), InputError);
  EXPECT_THROW(parseGpsdAddress(":2947", o), InputError);
  EXPECT_THROW(parseGpsdAddress("::1:2947", o), InputError);
  try {
    parseGpsdAddress("host:99999", o);
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--gpsd: 'host:99999' is not HOST:PORT: port '99999' is not in 1-65535");
  }
}

TEST(LiveGpsdDecoder, DocumentedBackoffIsTheCodesDefaults) {
  const GpsdClientOptions o;
  const std::map<std::string, double> want = {{"initial_backoff", o.initial_backoff},
                                              {"backoff_factor", o.backoff_factor},
                                              {"max_backoff", o.max_backoff},
                                              {"connect_timeout", o.connect_timeout},
                                              {"heading_max_age", o.decoder.heading_max_age}};
  EXPECT_EQ(docTable("| option | default | meaning |"), want) << "docs/live.md, Reconnecting";
}

// ---------------------------------------------------------------------------------------------
// A real gpsd

UtcSeconds nowUtc() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

// One burst of the own ship's sentences, as hil sends them: HDT first, so that its heading
// precedes the fix gpsd makes of RMC and GGA.
void sendOwnShip(usvplan::live_test::GpsdProcess& gpsd, const OwnShipNmea& s) {
  gpsd.send(encodeHdt(s));
  gpsd.send(encodeRmc(s));
  gpsd.send(encodeGga(s));
  gpsd.send(encodeVtg(s));
}

OwnShipNmea ownShipNow(double north_m = 0.0) {
  return {.utc = std::round(nowUtc() * 100.0) / 100.0, .lat = 55.2 + north_m / 111195.0, .lon = 10.85,
          .sog_knots = 5.0, .cog_deg = 12.5, .heading_deg = 14.0};
}

// Polls until `done` says so or `timeout` passes; returns every report.
std::vector<GpsdReport> pollUntil(GpsdClient& c, const std::function<bool(const std::vector<GpsdReport>&)>& done,
                                  std::chrono::milliseconds timeout, const std::function<void()>& between = {}) {
  std::vector<GpsdReport> all;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    for (auto& r : c.poll(100ms)) all.push_back(std::move(r));
    if (done(all)) break;
    if (between) between();
  }
  return all;
}

std::string describe(const std::vector<GpsdReport>& reports) {
  std::string s;
  for (const auto& r : reports) {
    if (const auto* l = as<GpsdLink>(r)) s += "link: " + l->message + "\n";
    else if (const auto* f = as<OwnFix>(r)) s += "fix: " + f->json + "\n";
    else if (const auto* a = as<AisReport>(r)) s += "ais: " + a->json + "\n";
    else if (const auto* h = as<OwnHeading>(r)) s += "att: " + h->json + "\n";
    else if (const auto* o = as<GpsdOther>(r)) s += "other: " + o->json.substr(0, 120) + (o->note.empty() ? "" : " (" + o->note + ")") + "\n";
  }
  return s;
}

GpsdClientOptions clientFor(const usvplan::live_test::GpsdProcess& gpsd) {
  GpsdClientOptions o;
  o.host = gpsd.host();
  o.port = gpsd.portText();
  o.initial_backoff = 0.1;
  o.backoff_factor = 2.0;
  o.max_backoff = 0.8;
  return o;
}

const OwnFix* timedFixIn(const std::vector<GpsdReport>& reports) {
  for (auto it = reports.rbegin(); it != reports.rend(); ++it)
    if (const auto* f = as<OwnFix>(*it); f != nullptr && f->mode >= 2 && std::isfinite(f->utc) && f->sog) return f;
  return nullptr;
}

// The tests against a real gpsd: each starts its own (tests/gpsd_fixture.hpp), and is skipped
// where gpsd is not installed.
class LiveGpsd : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!gpsd.available()) GTEST_SKIP() << gpsd.skipReason();
    ASSERT_TRUE(gpsd.start()) << gpsd.log();
  }

  /// Polls `client` until it is connected (at most 5 s): the reports on the way.
  static std::vector<GpsdReport> connect(GpsdClient& client) {
    return pollUntil(client, [&](const auto&) { return client.connected(); }, 5s);
  }

  usvplan::live_test::GpsdProcess gpsd;
};

TEST_F(LiveGpsd, OwnFixAndAisTargetsComeBackThroughARealGpsd) {
  GpsdClient client(clientFor(gpsd));
  auto reports = connect(client);
  ASSERT_TRUE(client.connected()) << describe(reports) << gpsd.log();

  const AisPositionA a1 = live_test::nordicStarPosition();
  const AisStaticVoyage s5 = live_test::nordicStarVoyage();
  const AisPositionB b18 = live_test::smallOnePosition();
  const AisStaticB b24 = live_test::smallOneStatic();

  OwnShipNmea sent;
  int burst = 0;
  const auto send = [&] {
    sent = ownShipNow(10.0 * burst++);
    sendOwnShip(gpsd, sent);
    for (const auto& line : encodeAivdm(a1)) gpsd.send(line);
    for (const auto& line : encodeAivdm(s5, {.sequence_id = static_cast<unsigned>(burst % 10)})) gpsd.send(line);
    for (const auto& line : encodeAivdm(b18)) gpsd.send(line);
    for (const auto& line : encodeAivdm(b24)) gpsd.send(line);
  };
  const auto seen = [](const std::vector<GpsdReport>& all, unsigned type) {
    for (const auto& r : all)
      if (const auto* a = as<AisReport>(r); a != nullptr && a->type == type) return a;
    return static_cast<const AisReport*>(nullptr);
  };
  const auto complete = [&](const std::vector<GpsdReport>& all) {
    const OwnFix* f = timedFixIn(all);
    return f != nullptr && f->heading && seen(all, 1) && seen(all, 5) && seen(all, 18) && seen(all, 24);
  };
  send();
  reports = pollUntil(client, complete, 10s, send);
  ASSERT_TRUE(complete(reports)) << describe(reports) << gpsd.log();

  const OwnFix* f = timedFixIn(reports);
  // The fix gpsd made of the last burst it reported: one of ours, 10 m apart.
  const double north = (f->lat - 55.2) * 111195.0;
  EXPECT_NEAR(north, std::round(north / 10.0) * 10.0, 0.01) << f->json;
  EXPECT_NEAR(f->lon, 10.85, 1e-9);
  EXPECT_EQ(f->mode, 3);
  EXPECT_NEAR(*f->sog, knotsToMps(5.0), 1e-3);  // gpsd prints m/s to 3 decimals
  EXPECT_NEAR(*f->cog, 12.5, 1e-4);
  EXPECT_EQ(*f->heading, 14.0);
  EXPECT_LE(std::abs(f->utc - sent.utc), 10.0);
  EXPECT_EQ(std::fmod(std::round(f->utc * 100.0), 1.0), 0.0);

  const AisReport* r1 = seen(reports, 1);
  EXPECT_EQ(r1->mmsi, 257000001u);
  EXPECT_EQ(r1->position->lat, std::lround(*a1.lat * 600000) / 600000.0);
  EXPECT_EQ(r1->position->lon, std::lround(*a1.lon * 600000) / 600000.0);
  EXPECT_NEAR(*r1->sog, knotsToMps(14.7), 1e-12);
  EXPECT_NEAR(*r1->cog, 123.4, 1e-12);
  EXPECT_EQ(r1->heading, 125.0);
  EXPECT_EQ(r1->second, 17u);
  const AisReport* r5 = seen(reports, 5);
  EXPECT_EQ(r5->name, "NORDIC STAR");
  EXPECT_EQ(r5->callsign, "LAXY7");
  EXPECT_EQ(r5->length, 150.0);
  EXPECT_EQ(r5->beam, 22.0);
  const AisReport* r18 = seen(reports, 18);
  EXPECT_EQ(r18->mmsi, 257000004u);
  EXPECT_NEAR(*r18->sog, knotsToMps(6.2), 1e-12);
  EXPECT_EQ(r18->cog, 270.0);
  EXPECT_EQ(r18->heading, 268.0);
  const AisReport* r24 = seen(reports, 24);
  EXPECT_EQ(r24->name, "SMALL ONE");
  EXPECT_EQ(r24->callsign, "OZ1234");
  EXPECT_EQ(r24->length, 12.0);
  EXPECT_EQ(r24->beam, 4.0);
}

TEST_F(LiveGpsd, ReconnectsWithBackoffWhenGpsdGoesAndComesBack) {
  GpsdClient client(clientFor(gpsd));
  const auto feed = [&] { sendOwnShip(gpsd, ownShipNow()); };
  auto reports = pollUntil(client, [](const auto& all) { return timedFixIn(all) != nullptr; }, 10s, feed);
  ASSERT_NE(timedFixIn(reports), nullptr) << describe(reports) << gpsd.log();

  gpsd.kill();  // gone mid-run, without a goodbye
  reports = pollUntil(client, [](const auto& all) {
    int failures = 0;
    for (const auto& r : all)
      if (const auto* l = as<GpsdLink>(r); l != nullptr && l->kind == GpsdLink::Kind::ConnectFailed) ++failures;
    return failures >= 4;
  }, 5s);
  std::vector<const GpsdLink*> links;
  for (const auto& r : reports)
    if (const auto* l = as<GpsdLink>(r)) links.push_back(l);
  ASSERT_GE(links.size(), 5u) << describe(reports);
  EXPECT_EQ(links[0]->kind, GpsdLink::Kind::Lost) << links[0]->message;
  EXPECT_EQ(links[0]->retry_in, 0.1);  // a productive connection resets the back-off
  // Each failure doubles the wait, up to the cap: 0.1 (lost), 0.2, 0.4, 0.8, 0.8.
  const std::vector<double> expected = {0.1, 0.2, 0.4, 0.8, 0.8};
  for (std::size_t i = 1; i < links.size() && i < expected.size(); ++i) {
    EXPECT_EQ(links[i]->kind, GpsdLink::Kind::ConnectFailed) << links[i]->message;
    EXPECT_DOUBLE_EQ(links[i]->retry_in, expected[i]) << links[i]->message;
    // …and the attempts are that far apart on the clock.
    EXPECT_GE(links[i]->utc - links[i - 1]->utc, expected[i - 1] - 0.02) << links[i]->message;
    EXPECT_NE(links[i]->message.find("Connection refused"), std::string::npos) << links[i]->message;
  }
  EXPECT_FALSE(client.connected());

  ASSERT_TRUE(gpsd.start()) << gpsd.log();  // the same ports
  reports = pollUntil(client, [](const auto& all) { return timedFixIn(all) != nullptr; }, 10s, feed);
  bool reconnected = false;
  for (const auto& r : reports)
    if (const auto* l = as<GpsdLink>(r); l != nullptr && l->kind == GpsdLink::Kind::Connected) reconnected = true;
  EXPECT_TRUE(reconnected) << describe(reports);
  EXPECT_NE(timedFixIn(reports), nullptr) << describe(reports) << gpsd.log();
  EXPECT_EQ(client.nextBackoff(), 0.1);
}

TEST(LiveGpsdClient, NoGpsdThereIsRetriedAndNoPollWaitsLongerThanAsked) {
  const std::uint16_t nobody = usvplan::live_test::freeLoopbackPort(SOCK_STREAM);
  for (const std::string& host : {std::string("127.0.0.1"), std::string("192.0.2.1")}) {  // refused; TEST-NET-1, unanswered
    GpsdClientOptions o;
    o.host = host;
    o.port = std::to_string(host == "127.0.0.1" ? nobody : 2947);
    o.initial_backoff = 0.05;
    o.max_backoff = 0.2;
    o.connect_timeout = 0.3;
    GpsdClient client(o);
    std::vector<GpsdReport> all;
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < 15; ++i) {
      const auto p0 = std::chrono::steady_clock::now();
      for (auto& r : client.poll(60ms)) all.push_back(std::move(r));
      EXPECT_LT(std::chrono::steady_clock::now() - p0, 120ms) << host;
    }
    EXPECT_LT(std::chrono::steady_clock::now() - t0, 2s);
    EXPECT_FALSE(client.connected());
    EXPECT_GE(client.attempts(), 2) << host << "\n" << describe(all);
    bool failed = false;
    for (const auto& r : all)
      if (const auto* l = as<GpsdLink>(r); l != nullptr && l->kind == GpsdLink::Kind::ConnectFailed) failed = true;
    EXPECT_TRUE(failed) << host << "\n" << describe(all);
  }
}

TEST_F(LiveGpsd, GarbageIntoGpsdDoesNotBreakTheClient) {
  GpsdClient client(clientFor(gpsd));
  auto reports = connect(client);
  ASSERT_TRUE(client.connected()) << describe(reports);

  std::mt19937 rng(42);
  std::uniform_int_distribution<int> byte(0, 255), len(1, 1400);
  const std::string rmc = encodeRmc(ownShipNow());
  for (int i = 0; i < 300; ++i) {
    std::string junk;
    for (int n = len(rng); n-- > 0;) junk += static_cast<char>(byte(rng));
    gpsd.send(junk);
    if (i % 10 == 0) {
      gpsd.send(rmc.substr(0, rmc.size() / 2));                          // truncated
      gpsd.send("$GPRMC,120000.00,A,9999.99999,N,*00\r\n");              // bad checksum
      gpsd.send(nmeaSentence('$', "GPRMC,999999,A,9959.00000,N,18100.00000,E,nan,inf,999999,,,A"));  // nonsense fields
      gpsd.send("!AIVDM,2,2,9,A,88888888880,2*2D\r\n");                  // a second fragment without a first
      gpsd.send(nmeaSentence('!', "AIVDM,1,1,,A,15RTgt0PAso;9,0"));     // a short type 1
    }
    if (i % 50 == 0)
      for (auto& r : client.poll(10ms)) reports.push_back(std::move(r));
  }
  ASSERT_TRUE(gpsd.running()) << gpsd.log();
  // Afterwards a good fix still comes through, on the same connection.
  const auto feed = [&] { sendOwnShip(gpsd, ownShipNow()); };
  std::vector<GpsdReport> after = pollUntil(client, [](const auto& all) { return timedFixIn(all) != nullptr; }, 10s, feed);
  const OwnFix* f = timedFixIn(after);
  ASSERT_NE(f, nullptr) << describe(after) << gpsd.log();
  EXPECT_NEAR(f->lat, 55.2, 1e-9);
  for (const auto& r : after)
    if (const auto* l = as<GpsdLink>(r)) ADD_FAILURE() << "the connection changed: " << l->message;
}

TEST_F(LiveGpsd, AQuietConnectionPollsForNoLongerThanAsked) {
  GpsdClient client(clientFor(gpsd));
  auto reports = connect(client);
  ASSERT_TRUE(client.connected()) << describe(reports);
  pollUntil(client, [](const auto&) { return false; }, 500ms);  // let gpsd's greeting pass
  for (int i = 0; i < 5; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto got = client.poll(80ms);
    const auto took = std::chrono::steady_clock::now() - t0;
    EXPECT_LT(took, 150ms);
    if (got.empty()) {
      EXPECT_GE(took, 75ms);
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  client.poll(0ms);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 20ms);
}

}  // namespace
