#pragma once
// What the live tests share: the sample fleet they encode as AIVDM (two vessels, every message
// type usvplan writes, most fields set), and the docs/live.md tables they hold the code to.
//
//   gpsdecode reads the fleet back field by field (test_live_aivdm.cpp); a real gpsd turns the
//   same sentences into AisReports (test_live_gpsd.cpp).
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <string>

#include "usvplan/live/aivdm.hpp"

namespace usvplan::live_test {

/// NORDIC STAR, MMSI 257000001: a class A vessel under way, turning to starboard.
inline live::AisPositionA nordicStarPosition() {
  return {.mmsi = 257000001, .nav_status = 0, .rot = 12.5, .sog = 14.7, .accuracy = true, .lat = 55.2345678,
          .lon = 10.8765432, .cog = 123.4, .heading = 125, .second = 17, .maneuver = 1, .raim = true, .radio = 81234};
}
/// Its message 5, the name in lower case (the encoder raises it).
inline live::AisStaticVoyage nordicStarVoyage() {
  return {.mmsi = 257000001, .imo = 9876543, .callsign = "LAXY7", .name = "nordic star", .ship_type = 70, .to_bow = 120,
          .to_stern = 30, .to_port = 10, .to_starboard = 12, .eta_month = 6, .eta_day = 21, .eta_hour = 8,
          .eta_minute = 30, .draught = 7.4, .destination = "AARHUS"};
}
/// SMALL ONE, MMSI 257000004: a class B boat heading west.
inline live::AisPositionB smallOnePosition() {
  return {.mmsi = 257000004, .sog = 6.2, .lat = 55.1, .lon = 10.9, .cog = 270.0, .heading = 268, .second = 5};
}
/// Its message 24 (parts A and B).
inline live::AisStaticB smallOneStatic() {
  return {.mmsi = 257000004, .name = "SMALL ONE", .ship_type = 37, .vendor_id = "USV", .callsign = "OZ1234",
          .to_bow = 8, .to_stern = 4, .to_port = 2, .to_starboard = 2};
}

/// The `| \`name\` | number |` rows of the docs/live.md table under the header row `header`.
inline std::map<std::string, double> docTable(const std::string& header) {
  std::ifstream in(std::filesystem::path(USVPLAN_SOURCE_DIR) / "docs/live.md");
  std::map<std::string, double> rows;
  std::string line;
  bool inside = false;
  const std::regex row(R"(^\| `(\w+)` \| ([-+0-9.eE]+) \|)");
  while (std::getline(in, line)) {
    if (line.rfind(header, 0) == 0) {
      inside = true;
      continue;
    }
    if (!inside) continue;
    if (line.empty() || line.front() != '|') break;
    std::smatch m;
    if (std::regex_search(line, m, row)) rows[m[1]] = std::stod(m[2]);
  }
  return rows;
}

}  // namespace usvplan::live_test
