// Stations in (data/gpx_reader): the first route's points, else the waypoints, names kept;
// every bad file is one InputError naming the file and the point.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli_support.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/data/gpx_reader.hpp"

namespace {

namespace fs = std::filesystem;
using namespace usvplan;

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = cli_test::scratchDir("gpx-reader") / name;
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

const char* kHead =
    "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    "<gpx version=\"1.1\" creator=\"test\" xmlns=\"http://www.topografix.com/GPX/1/1\">\n";

/// The stations as "name (lat, lon) | …", the degrees in their shortest exact form.
std::string listed(const std::vector<NamedPosition>& stations) {
  std::string s;
  for (const NamedPosition& p : stations)
    s += fmt::format("{}{} ({}, {})", s.empty() ? "" : " | ", p.name, p.position.lat, p.position.lon);
  return s;
}

/// The InputError reading `text` raises (fails the test when it reads).
InputError refusal(const std::string& name, const std::string& text) {
  const fs::path p = write(name, text);
  try {
    readGpxStations(p);
    ADD_FAILURE() << name << " was read";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), p.string()) << e.what();
    return e;
  }
  return InputError("", "", "");
}

}  // namespace

TEST(GpxReader, TakesTheFirstRoutesPointsWithTheirNames) {
  const std::string text = std::string(kHead) +
                           "<wpt lat=\"1\" lon=\"1\"><name>ignored</name></wpt>\n"
                           "<rte><name>survey</name>\n"
                           "  <rtept lat=\"55.2\" lon=\"10.85\"><name> Buoy A </name></rtept>\n"
                           "  <rtept lat=\"+55.21\" lon=\"-0.5\"/>\n"
                           "  <rtept lat=\"55.22\" lon=\"10.87\"><ele>0</ele><name>Buoy &amp; C</name></rtept>\n"
                           "</rte>\n"
                           "<rte><rtept lat=\"0\" lon=\"0\"><name>second route</name></rtept></rte>\n</gpx>\n";
  // The unnamed point is named by its place in the file.
  EXPECT_EQ(listed(readGpxStations(write("route.gpx", text))), "Buoy A (55.2, 10.85) | WP2 (55.21, -0.5) | Buoy & C (55.22, 10.87)");
}

TEST(GpxReader, WithoutARouteTakesTheWaypoints) {
  const std::string text = std::string(kHead) +
                           "<metadata><name>stations</name></metadata>\n"
                           "<wpt lat=\"-33.9\" lon=\"151.2\"><name>S1</name></wpt>\n"
                           "<wpt lat=\"-33.91\" lon=\"151.21\"></wpt>\n"
                           "<trk><trkseg><trkpt lat=\"0\" lon=\"0\"/></trkseg></trk>\n</gpx>\n";
  EXPECT_EQ(listed(readGpxStations(write("wpt.gpx", text))), "S1 (-33.9, 151.2) | WP2 (-33.91, 151.21)");
}

TEST(GpxReader, ReadsGpx10AndPrefixedElements) {
  const std::vector<NamedPosition> v10 = readGpxStations(write(
      "v10.gpx", "<?xml version=\"1.0\"?><gpx version=\"1.0\" xmlns=\"http://www.topografix.com/GPX/1/0\">"
                 "<wpt lat=\"10\" lon=\"20\"><name>old</name></wpt></gpx>"));
  ASSERT_EQ(v10.size(), 1u);
  EXPECT_EQ(v10[0].name, "old");
  const std::vector<NamedPosition> prefixed = readGpxStations(write(
      "prefixed.gpx", "<g:gpx xmlns:g=\"http://www.topografix.com/GPX/1/1\" version=\"1.1\">"
                      "<g:rte><g:rtept lat=\"1.5\" lon=\"2.5\"><g:name>P</g:name></g:rtept></g:rte></g:gpx>"));
  ASSERT_EQ(prefixed.size(), 1u);
  EXPECT_EQ(prefixed[0].name, "P");
  EXPECT_EQ(prefixed[0].position.lat, 1.5);
}

TEST(GpxReader, BadFilesAreOneLineNamingTheFileAndThePoint) {
  EXPECT_NE(std::string(refusal("broken.gpx", std::string(kHead) + "<wpt lat=\"1\" lon=\"2\">\n</gpx>").what())
                .find("not well-formed XML"),
            std::string::npos);
  EXPECT_NE(std::string(refusal("broken2.gpx", std::string(kHead) + "\n\n<wpt lat=\"1\" lon=\"2\"></wp>\n</gpx>").what())
                .find("line 5"),
            std::string::npos);
  EXPECT_NE(std::string(refusal("empty.gpx", "").what()).find("not well-formed XML"), std::string::npos);
  EXPECT_NE(std::string(refusal("kml.gpx", "<kml><Placemark/></kml>").what()).find("not a GPX file"), std::string::npos);
  EXPECT_NE(std::string(refusal("none.gpx", std::string(kHead) + "<trk/></gpx>").what()).find("no stations"),
            std::string::npos);
  const InputError empty_route = refusal("emptyrte.gpx", std::string(kHead) + "<rte><name>x</name></rte><wpt lat=\"1\" lon=\"1\"/></gpx>");
  EXPECT_EQ(empty_route.key(), "rte[0]");

  const auto key = [&](const std::string& name, const std::string& point) {
    return refusal(name, std::string(kHead) + "<wpt lat=\"1\" lon=\"1\"/>" + point + "</gpx>");
  };
  InputError e = key("lat91.gpx", "<wpt lat=\"91\" lon=\"0\"/>");
  EXPECT_EQ(e.key(), "wpt[1].lat");
  EXPECT_NE(e.problem().find("outside [-90, 90]"), std::string::npos) << e.what();
  EXPECT_EQ(key("lon.gpx", "<wpt lat=\"0\" lon=\"-180.5\"/>").key(), "wpt[1].lon");
  EXPECT_EQ(key("nan.gpx", "<wpt lat=\"NaN\" lon=\"0\"/>").key(), "wpt[1].lat");
  EXPECT_EQ(key("inf.gpx", "<wpt lat=\"0\" lon=\"inf\"/>").key(), "wpt[1].lon");
  EXPECT_EQ(key("hex.gpx", "<wpt lat=\"0x10\" lon=\"0\"/>").key(), "wpt[1].lat");
  EXPECT_EQ(key("text.gpx", "<wpt lat=\"north\" lon=\"0\"/>").key(), "wpt[1].lat");
  EXPECT_EQ(key("blank.gpx", "<wpt lat=\"\" lon=\"0\"/>").key(), "wpt[1].lat");
  EXPECT_EQ(key("missing.gpx", "<wpt lon=\"0\"/>").key(), "wpt[1].lat");
  EXPECT_EQ(refusal("rtept.gpx", std::string(kHead) + "<rte><rtept lat=\"0\" lon=\"1e9\"/></rte></gpx>").key(),
            "rte[0].rtept[0].lon");

  try {
    readGpxStations(cli_test::scratchDir("gpx-reader") / "absent.gpx");
    FAIL();
  } catch (const InputError& e2) {
    EXPECT_NE(std::string(e2.what()).find("absent.gpx"), std::string::npos);
  }
}
