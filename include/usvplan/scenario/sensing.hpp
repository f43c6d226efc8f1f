#pragma once
// The scenario's `sensing:` block (docs/scenario-format.md, "sensing"; docs/simulation.md,
// "Sensing"): how the own ship learns of the traffic. Absent, the local planner is told every
// ship's true state at every cycle; present, it sees only the tracks it builds from AIS reports
// and radar detections (sim/sensing.hpp makes them, local/ship_tracker.hpp keeps the tracks).
// Plain values, checked by the scenario loader.
#include <cstdint>
#include <optional>

namespace usvplan {

struct AisSensingSpec {
  /// s between one ship's position reports; nullopt: `auto`, by class and speed as
  /// ITU-R M.1371-5 Annex 1, Table 1 gives (aisReportInterval in sim/sensing.hpp).
  std::optional<double> interval;
  double latency{1.0};         ///< s from a report's time of validity to its reception
  double position_sigma{10.0}; ///< m, per axis
  double velocity_sigma{0.3};  ///< m/s, per axis
  double dropout{0.05};        ///< probability that a report is lost
};

struct RadarSensingSpec {
  double range{3000.0};        ///< m from the own ship
  double sweep{2.5};           ///< s per antenna revolution: one detection per ship per sweep
  double position_sigma{15.0}; ///< m, per axis (radar measures no velocity)
};

struct SensingSpec {
  AisSensingSpec ais;
  std::optional<RadarSensingSpec> radar;  ///< absent: no radar
  std::uint64_t seed{1};                  ///< the sensors' own seed (not the simulation's)
};

}  // namespace usvplan
