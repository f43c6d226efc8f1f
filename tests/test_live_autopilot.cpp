// The autopilot's three lines for one decision: APB, $PUSVS and the JSON line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>

#include "usvplan/core/error.hpp"
#include "usvplan/live/autopilot.hpp"
#include "usvplan/live/units.hpp"

namespace {

using namespace usvplan;
using namespace usvplan::live;

// The decision both tests send (docs/live.md shows its lines): 3.2 m/s, turning to port at
// 0.05 rad/s, giving way to TS1 on the way to WP2.
AutopilotCommand giveWayDecision() {
  return {.utc = 1704110401.25, .command = {3.2, 0.05}, .heading_to_steer = 312.4, .bearing_origin_to_destination = 310.0,
          .bearing_to_destination = 311.2, .destination_id = "WP2", .cross_track_error = -15.0, .note = "give-way TS1"};
}

TEST(LiveAutopilot, OneDecisionInThreeForms) {
  AutopilotCommand c = giveWayDecision();
  const AutopilotLines lines = encodeAutopilot(c);
  EXPECT_EQ(lines.apb.substr(0, lines.apb.find('*')), "$INAPB,A,A,0.008,R,N,V,V,310.0,T,WP2,311.2,T,312.4,T,A");
  EXPECT_EQ(lines.speed_demand.substr(0, lines.speed_demand.find('*')), "$PUSVS,3.20,-2.86,A,120001.25");
  EXPECT_EQ(lines.nmea(), lines.apb + lines.speed_demand);
  ASSERT_EQ(lines.json.back(), '\n');
  EXPECT_EQ(lines.json.find('\n'), lines.json.size() - 1);
  const auto j = nlohmann::json::parse(lines.json);
  EXPECT_EQ(j["class"], "USVPLAN.CMD");
  EXPECT_EQ(j["time"].get<double>(), c.utc);
  EXPECT_EQ(j["utc"], "2024-01-01T12:00:01.250Z");
  EXPECT_EQ(j["mode"], "A");
  EXPECT_EQ(j["heading_to_steer"].get<double>(), 312.4);
  EXPECT_EQ(j["speed"].get<double>(), 3.2);
  EXPECT_EQ(j["r"].get<double>(), 0.05);  // bit for bit
  EXPECT_EQ(j["turn_rate"].get<double>(), yawRateToTurnRate(0.05));
  EXPECT_EQ(j["destination"], "WP2");
  EXPECT_EQ(j["cross_track_error"].get<double>(), -15.0);
  EXPECT_EQ(j["note"], "give-way TS1");

  c.mode = DemandMode::Void;
  const AutopilotLines v = encodeAutopilot(c, "GP");
  EXPECT_EQ(v.apb.substr(0, 11), "$GPAPB,V,V,");
  EXPECT_NE(v.apb.find(",T,N*"), std::string::npos);
  EXPECT_NE(v.speed_demand.find(",V,"), std::string::npos);
  c.note = std::string("bad \xff utf-8");
  EXPECT_NO_THROW(commandJson(c));
  c.command.r = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(encodeAutopilot(c), Error);
}

// docs/live.md shows this decision's three lines: they must be what the code sends.
TEST(LiveAutopilot, TheDocumentedExampleIsWhatIsSent) {
  std::ifstream in(std::filesystem::path(USVPLAN_SOURCE_DIR) / "docs/live.md");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string doc = ss.str();
  const AutopilotCommand c = giveWayDecision();
  const AutopilotLines lines = encodeAutopilot(c);
  const auto line = [](std::string s) { return s.substr(0, s.find_first_of("\r\n")); };
  EXPECT_NE(doc.find(line(lines.apb)), std::string::npos) << line(lines.apb);
  EXPECT_NE(doc.find(line(lines.speed_demand)), std::string::npos) << line(lines.speed_demand);
  // The JSON is shown wrapped: compare it with its line breaks and indents taken out.
  const auto begin = doc.find("{\"class\":\"USVPLAN.CMD\"");
  ASSERT_NE(begin, std::string::npos);
  std::string shown = doc.substr(begin, doc.find("```", begin) - begin);
  std::string flat;
  for (std::size_t i = 0; i < shown.size(); ++i) {
    if (shown[i] == '\n') {
      while (i + 1 < shown.size() && shown[i + 1] == ' ') ++i;
      continue;
    }
    flat += shown[i];
  }
  EXPECT_EQ(flat, line(lines.json));
}

}  // namespace
