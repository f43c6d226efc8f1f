#pragma once
// Encounter designs for the encounter benchmark (docs/encounters.md). The own ship sails north
// at its service speed from (0, -L) to (0, +L); every scripted ship holds one constant velocity
// for the whole run (none reacts), chosen so that if nobody altered it would pass the own ship
// at a designed time t_cpa at a designed distance dcpa. A design becomes format-1 scenario text
// (encounterYaml) that the scenario loader reads, so every benchmark run can be replayed with
// `usvplan simulate FILE`.
//
// Two sets use it: the 22 Imazu problems (study/imazu.hpp, committed as scenarios/imazu/) and
// a seeded generator of random encounters (randomEncounter): encounter i of seed s is a pure
// function of (s, i), the same text on any machine and in any shard.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "usvplan/core/vec2.hpp"
#include "usvplan/env/current.hpp"
#include "usvplan/local/colregs.hpp"
#include "usvplan/scenario/scenario.hpp"

namespace usvplan::study {

/// Scenario keys the generator writes, which the loader reads since the sensing work was merged
/// (docs/scenario-format.md, "sensing"; docs/encounters.md, "Realistic sensing"):
///  - ships[i].ais: false, a ship seen by radar only;
///  - sensing: {...}, the realistic sensing block of `--sensing realistic`.
inline constexpr bool kScenarioHasShipAisKey = true;
inline constexpr bool kScenarioHasSensingKey = true;

struct DesignedShip {
  std::string name;
  double radius{5};       ///< m, hull collision radius
  Vec2 start;             ///< m, position at t = 0
  Vec2 velocity;          ///< m/s, held for the whole run
  double t_cpa{0};        ///< s, designed time of the closest approach to the unaltered own ship
  double dcpa{0};         ///< m, designed distance between the centres then (signed: > 0 ship to port of our track)
  bool ais{true};         ///< false: not on AIS (radar only); written only with YamlOptions::ais_key
  EncounterType designed{EncounterType::None};  ///< the situation the design asked for
  std::string note;       ///< one-line comment written beside the ship
};

struct EncounterDesign {
  std::string name;         ///< "imazu-07", "random-1-000042"
  std::string description;
  std::string set;          ///< "imazu" or "random"
  std::uint64_t seed{0};    ///< random set: the generator's seed (0 for imazu)
  std::uint64_t index{0};   ///< imazu: the problem number 1..22; random: the encounter index
  Bounds bounds;
  Vec2 own_start, goal;     ///< the own ship sails north from own_start to goal
  double own_speed{10};     ///< m/s, the service speed (vessel.speed)
  double own_radius{3};     ///< m
  double goal_tolerance{10};
  std::vector<DesignedShip> ships;

  double ownHeading() const { return (goal - own_start).angle(); }
  /// Where the unaltered own ship is at time t (straight at service speed).
  Vec2 ownAt(double t) const;
  /// Straight-line distance start -> goal and its time at service speed.
  double straightDistance() const { return distance(own_start, goal); }
  double straightTime() const { return straightDistance() / own_speed; }
};

/// The map of an encounter whose own ship sails (0, -L) -> (0, L): +-(1.2 L + 2.5) m, so that the
/// voyage and the ships' approaches fit and A*'s 5 m cells (grid_resolution) are centred on the
/// own ship's track: its plan is then exactly the straight line [start, goal].
Bounds encounterBounds(double half_length);

/// The realistic sensing block of `--sensing realistic` (the example, per-run seed).
std::string realisticSensingBlock(std::uint64_t seed);

struct YamlOptions {
  bool ais_key{kScenarioHasShipAisKey};  ///< write `ais: false` for the ships not on AIS
  /// Append realisticSensingBlock(sensing_seed) (only meaningful once kScenarioHasSensingKey).
  std::optional<std::uint64_t> sensing_seed;
};
/// The design as format-1 scenario text: header comments (the construction and how to rerun
/// it), then one ship per line with its designed situation as a comment. Numbers are written
/// with fixed decimals (positions mm, velocities 0.1 mm/s), so the text is the same everywhere.
std::string encounterYaml(const EncounterDesign& design, const YamlOptions& options = {});

/// What the COLREGs judge would latch for `ship` if the own ship sailed straight from the start
/// at its service speed: the first risk-of-collision classification with the judge's
/// thresholds (the scenario's `judge_*` values), sampled every 0.1 s. None when there is none
/// before the straight-line arrival. `t_latch` receives the time when given.
EncounterType expectedEncounterType(const Scenario& scenario, const Ship& ship, double* t_latch = nullptr);
/// The same for any straight own track: from `own_start` at `own_velocity` (heading along it)
/// until `t_end`, classified with `th`.
EncounterType expectedEncounterType(Vec2 own_start, Vec2 own_velocity, double t_end, const Ship& ship,
                                    const ColregsThresholds& th, double* t_latch = nullptr);

/// The random generator's settings (docs/encounters.md, "The random encounters"); the defaults
/// are the benchmark's.
struct EncounterGeneratorOptions {
  int min_ships{1}, max_ships{4};
  double half_length{1000};          ///< m, own ship from (0, -L) to (0, L)
  double own_speed{10};              ///< m/s
  double t_cpa_min{50}, t_cpa_max{150};  ///< s, each ship's designed CPA time
  double dcpa_max{25};               ///< m, |designed DCPA| below this
  double min_start_range{250};       ///< m, no ship starts closer than this to the own ship
  double no_ais_share{0.2};          ///< share of ships marked ais: false
  double radius_min{3}, radius_max{10};  ///< m, ship hull radius
};

/// The situations the generator draws from, each with equal probability per ship.
const std::vector<EncounterType>& generatedTypes();

/// Random encounter `index` of the set seeded `seed`: 1-4 ships, each of a situation drawn from
/// generatedTypes() with its course and speed drawn from that situation's ranges and kept only
/// when the judge's classification of the unaltered geometry agrees (redrawn otherwise).
EncounterDesign randomEncounter(std::uint64_t seed, std::uint64_t index, const EncounterGeneratorOptions& options = {});

}  // namespace usvplan::study
