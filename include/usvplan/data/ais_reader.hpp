#pragma once
// AIS position reports (MarineCadastre / NOAA CSV: MMSI, BaseDateTime, LAT, LON, SOG, COG,
// Heading, VesselName, …, Length, …) → threat ships. See docs/real-data.md.
//
// Columns are matched by name (case-insensitive, any order); MMSI, BaseDateTime, LAT and LON
// are required. Not-available values (LAT 91, LON 181, SOG 102.3, COG 360, Heading 511) are
// read as absent. One Ship per MMSI: its reports sorted by time, projected to metres, as a
// ShipTrack::timed with times relative to the start time.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "usvplan/env/traffic.hpp"
#include "usvplan/data/geo.hpp"

namespace usvplan {

struct AisOptions {
  /// The instant of the run's t = 0; default: the earliest report of the ships kept.
  std::optional<UtcSeconds> start_time;
  /// Keep at most this many ships (0 = all): those with the most reports inside the bounds,
  /// ties to the smaller MMSI.
  std::size_t max_ships{0};
  /// Hull radius (m) of a ship whose Length column is empty; otherwise radius = Length / 2.
  double default_radius{10};
  /// A report implying more than this speed over ground (m/s) from the ship's previous one is
  /// a position glitch and dropped. 0 = keep all.
  double max_speed{30};
};

struct AisTraffic {
  ShipTraffic ships;
  UtcSeconds start_time{0};        ///< the instant of t = 0
  std::vector<std::string> mmsi;   ///< MMSI of ships[i]
  std::vector<std::string> notes;  ///< one line each: reports read, skipped, ships kept
};

/// Reads `file`. Ships with no report inside `bounds` are left out (they never come near).
/// Bad input (a missing column, a value that is not a number or not a time) is refused with
/// InputError naming the file, the line and the column.
AisTraffic readAis(const std::filesystem::path& file, const LocalProjection& projection, const Bounds& bounds,
                   const AisOptions& options = {});

}  // namespace usvplan
