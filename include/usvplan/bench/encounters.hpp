#pragma once
// The encounter benchmark (`usvplan bench --encounters`, docs/encounters.md): the 22 Imazu
// problems (scenarios/imazu/) and/or N seeded random encounters (study/encounters.hpp), each
// run with every chosen local planner, sensing and vessel model after a cheap deterministic
// global plan (the benchmark is about the local planner). Per run: collisions, near misses
// (hull-to-hull gap below a stated safety domain), the COLREGs judge's verdict for every ship
// and the rule it falls under (13, 14, 15, 17), the min CPA, time lost and route deviation.
//
// Jobs are numbered in one fixed order (encounter, local planner, sensing, model) and a shard
// i/n runs the jobs whose number is i modulo n (tables.hpp's Shard, as `usvplan bench --table`
// shards). Records hold no timings and every output is computed from records only, so the
// merged shards are byte for byte what one process writes.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "usvplan/bench/tables.hpp"

namespace usvplan::bench {

/// The values `--set`, `--sensing` and `--model` accept.
const std::vector<std::string>& encounterSets();     ///< imazu, random, all
const std::vector<std::string>& sensingVariants();   ///< perfect, realistic
const std::vector<std::string>& modelVariants();     ///< kinematic, 3dof

struct EncounterBenchOptions {
  std::string set{"imazu"};                       ///< imazu, random or all
  int count{1000};                                ///< random encounters (set random or all)
  std::uint64_t seed{1};                          ///< seed of the random set
  std::vector<std::string> locals{"proposed"};    ///< local planners (registry or the scenario's)
  std::vector<std::string> sensing{"perfect"};    ///< perfect and/or realistic
  std::vector<std::string> models{"kinematic"};   ///< kinematic and/or 3dof
  std::string global{"astar"};                    ///< the global planner (deterministic ones only)
  double safety_domain{50};                       ///< m, hull to hull: a closer pass is a near miss
  /// Planner parameters for every run, written as the scenario's `planner:` block (a scenario
  /// that has one already is refused); checked by the scenario loader like any other.
  std::vector<std::pair<std::string, std::string>> planner_params;
  std::filesystem::path imazu_dir;                ///< folder holding imazu-01.yaml ... imazu-22.yaml
  Shard shard;
  /// Called after each finished job with (done, total) of this shard; for a progress bar.
  std::function<void(std::size_t done, std::size_t total)> progress;
};

/// Throws InputError naming the option for an unknown set, variant or planner, a count < 0,
/// a safety domain <= 0 or realistic sensing before kScenarioHasSensingKey.
void checkEncounterOptions(const EncounterBenchOptions& options);

struct EncounterJob {
  std::size_t index{0};       ///< position in the unsharded list
  std::string set;            ///< imazu or random
  std::uint64_t encounter{0};  ///< Imazu problem number (1..22) or random encounter index
  std::string local, sensing, model;
};
/// Every job (unsharded) in the fixed order: Imazu problems, then random encounters; within
/// each encounter local planner, sensing, model in the order given.
std::vector<EncounterJob> encounterJobs(const EncounterBenchOptions& options);

/// The seed of the realistic sensing block of one encounter: its problem number for Imazu,
/// splitmix64(set_seed ^ splitmix64(encounter)) for a random one. One per encounter, shared by
/// its planner and model variants so they see the same sensor draws.
std::uint64_t encounterSensingSeed(const std::string& set, std::uint64_t encounter, std::uint64_t set_seed);

/// The scenario text a job runs: the Imazu file as committed, or the random encounter's text;
/// with realistic sensing the sensing block (seeded by the job's encounter) appended.
std::string encounterScenarioText(const EncounterJob& job, const EncounterBenchOptions& options);

/// One ship of one run, as the judge saw it.
struct ShipVerdict {
  std::string ship;
  std::string designed;  ///< the situation of the unaltered geometry (study::expectedEncounterType)
  std::string type;      ///< what the judge latched
  std::string rule;      ///< "13", "14", "15", "17", or "" when there was no risk of collision
  bool compliant{true};
  std::string reason;    ///< the judge's reason (empty when compliant)
  double cpa{std::numeric_limits<double>::quiet_NaN()};  ///< m, centre to centre
  double gap{std::numeric_limits<double>::quiet_NaN()};  ///< m, hull to hull (< 0: overlap)
  double t_cpa{std::numeric_limits<double>::quiet_NaN()};  ///< s
  std::string side;      ///< port / starboard / ahead / astern at the CPA
  bool collided{false};
  bool ais{true};        ///< the design's AIS flag (written to the scenario only once the key exists)
};

/// One job's result. Times in s, distances in m; NaN (null in JSON) where there is no value.
struct EncounterRun {
  std::size_t job{0};
  std::size_t jobs{0};   ///< jobs of the whole benchmark (all shards)
  std::string config;    ///< the benchmark's settings in one line: a merge refuses mixed runs
  std::string set;
  std::uint64_t seed{0};
  std::uint64_t encounter{0};
  std::string name;      ///< the scenario's name (imazu-07, random-1-000042)
  std::string local, global, sensing, model;
  bool reached_goal{false};
  std::string message;
  int collisions{0};
  double sailing_time{std::numeric_limits<double>::quiet_NaN()};
  double straight_time{std::numeric_limits<double>::quiet_NaN()};  ///< start-goal distance / service speed
  double time_lost{std::numeric_limits<double>::quiet_NaN()};      ///< sailing - straight (goal reached only)
  double path_length{std::numeric_limits<double>::quiet_NaN()};
  double route_deviation{std::numeric_limits<double>::quiet_NaN()};  ///< largest distance from the start-goal line
  double min_gap{std::numeric_limits<double>::quiet_NaN()};          ///< smallest hull-to-hull gap over the ships
  double safety_domain{50};
  std::vector<ShipVerdict> ships;
};

/// The COLREGs rule a judged type falls under: head-on 14, crossing-give-way 15,
/// crossing-stand-on and overtaken 17, overtaking 13; "" otherwise.
std::string ruleOf(const std::string& type);
/// The rules in the order tables show them, with their titles.
const std::vector<std::pair<std::string, std::string>>& ruleColumns();

/// Runs one job.
EncounterRun runEncounterJob(const EncounterJob& job, const EncounterBenchOptions& options);
/// Runs the shard's jobs, in job order.
std::vector<EncounterRun> runEncounterBench(const EncounterBenchOptions& options);

/// A merge's input in job order, checked: one configuration, no job twice, none missing.
/// Throws InputError naming `--merge` otherwise.
std::vector<EncounterRun> mergeEncounterRuns(std::vector<EncounterRun> runs);

nlohmann::json toJson(const EncounterRun& run);
/// True for a JSON Lines record of this benchmark (the paper's tables' records are not).
bool isEncounterRecord(const nlohmann::json& j);
/// Throws InputError naming `source` for a missing or mistyped field.
EncounterRun encounterRunFromJson(const nlohmann::json& j, const std::string& source);
std::string encounterJsonLines(const std::vector<EncounterRun>& runs);

/// Per (local planner, sensing, model): the figures the table, the CSV and the picture show.
struct VariantSummary {
  std::string local, sensing, model;
  std::size_t runs{0}, reached{0};
  std::size_t collision_runs{0};  ///< runs with at least one collision
  int collisions{0};              ///< collision events
  std::size_t ships{0};           ///< ship encounters
  std::size_t near_misses{0};     ///< ships passed closer than the safety domain without collision
  std::size_t near_miss_runs{0};
  /// Per rule (ruleColumns order): judged encounters and compliant ones.
  std::vector<std::size_t> judged, compliant;
  std::size_t unexpected_types{0};  ///< the judge latched another type than the design's
  std::vector<double> gaps;         ///< every ship's hull-to-hull gap, ascending
  double time_lost_mean{0}, time_lost_max{0};
  double deviation_mean{0}, deviation_max{0};
  double safety_domain{50};
};
std::vector<VariantSummary> summarizeEncounters(const std::vector<EncounterRun>& runs);

/// The summary table and every failed verdict, as Markdown.
std::string encounterMarkdown(const std::vector<EncounterRun>& runs);
/// One row per variant, SI units and fractions.
std::string encounterCsv(const std::vector<EncounterRun>& runs);
/// The picture: per variant the distribution (CDF) of the hull-to-hull gaps with the safety
/// domain marked, and compliance per rule as bars. PNG through the project's Cairo canvas.
void drawEncounterPicture(const std::vector<EncounterRun>& runs, const std::string& png);

}  // namespace usvplan::bench
