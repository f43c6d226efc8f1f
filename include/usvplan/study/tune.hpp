#pragma once
// Parameter tuning (`usvplan tune`, issues 11 and 20): an optimiser (NLopt, local or global)
// searches a normalised box of planner parameters for the values that minimise a stated
// objective over a TRAINING set of seeded random encounter scenarios; the best few candidates
// are compared on a VALIDATION set, where Table 3 wins unless beaten; the result is judged on a
// separate HELD-OUT set against the paper's Table 3 values, with a bootstrap confidence
// interval. See docs/parameter-studies.md.
//
// Four parts, usable on their own:
//  * scenarios from one of two generators: the encounter benchmark's random encounters
//    (study/encounters.hpp: 1-4 ships of every situation, some without AIS; the default) or the
//    first generator's crossings (0-3 islands, 1-3 ships crossing at random, maybe an eddy). The
//    three sets come from different seed streams and are checked disjoint;
//  * the objective: mean over scenarios of sailing time + penalties (collisions, non-compliant
//    encounters, goal not reached), with the COLREGs judge pinned to the untuned thresholds;
//  * minimise(): NLopt's Nelder-Mead / BOBYQA / COBYLA / Sbplx, or the global CRS2 / ISRES /
//    ESCH, in the unit box, with a fixed budget;
//  * pairedGain(): the held-out improvement per scenario, its mean and a bootstrap interval.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "usvplan/sim/parameter_catalog.hpp"
#include "usvplan/scenario/scenario.hpp"

namespace usvplan::study {

// ---------------------------------------------------------------- encounter scenarios

struct EncounterGenOptions {
  double half_size{300};        ///< m: the map is [-half_size, half_size]^2
  int min_islands{0}, max_islands{3};
  int min_ships{1}, max_ships{3};
  double eddy_probability{0.5};  ///< chance of one eddy near the route
  /// planner.sim_time_limit = factor x the straight-line time at service speed + margin
  double time_limit_factor{3.0}, time_limit_margin{60.0};
};

/// Which seed stream a scenario comes from. The streams never share a generator, and
/// makeEncounterSets() / makeTuneSets() also check the sets share no scenario.
enum class ScenarioSet { Training = 0, HeldOut = 1, Validation = 2 };

/// Where tune's scenarios come from.
enum class TuneGenerator {
  /// The encounter benchmark's random encounters (randomEncounter, docs/encounters.md): open
  /// water, 1-4 ships of every situation, a fifth of them without AIS. Held-out encounter i of
  /// --seed S is the benchmark's random-S-i; training and validation draw seeds S + 1000 and
  /// S + 2000.
  Encounters,
  /// The first generator (encounterScenarioYaml): 0-3 islands, 1-3 ships crossing at random, an
  /// eddy half the time.
  Crossings,
};
/// "encounters", "crossings"; throws InputError naming --generator.
TuneGenerator parseGenerator(const std::string& name);
const char* generatorName(TuneGenerator g);

/// The YAML text (format 1) of scenario `index` of `set` for `seed`: a pure function of its
/// arguments. Its `planner:` block holds only sim_time_limit (see EncounterGenOptions).
std::string encounterScenarioYaml(std::uint64_t seed, ScenarioSet set, int index, const EncounterGenOptions& options = {});
/// The same scenario loaded and validated by loadScenarioFromString().
Scenario encounterScenario(std::uint64_t seed, ScenarioSet set, int index, const EncounterGenOptions& options = {});

/// What makes two scenarios the same (the YAML body without its name and description lines).
std::string scenarioFingerprint(const std::string& yaml);

struct EncounterSets {
  std::vector<Scenario> training, held_out, validation;
  std::vector<std::string> training_yaml, held_out_yaml, validation_yaml;
};
/// `train` training and `test` held-out scenarios for `seed`. Throws std::logic_error if a
/// held-out scenario repeats a training one (never expected: different seed streams).
EncounterSets makeEncounterSets(std::uint64_t seed, int train, int test, const EncounterGenOptions& options = {});
/// How makeTuneSets() builds its scenarios.
struct TuneSetOptions {
  TuneGenerator generator{TuneGenerator::Encounters};
  EncounterGenOptions crossings;  ///< the Crossings generator's settings
  bool realistic_sensing{false};  ///< Encounters: append the benchmark's realistic sensing block (same seeds)
  bool model_3dof{false};         ///< the own ship on the 3-DOF model (vessel.model), as `bench --model 3dof`
};
/// `train`, `validation` and `test` scenarios of `generator` for `seed`. Throws
/// std::logic_error if any two sets share a scenario.
EncounterSets makeTuneSets(std::uint64_t seed, int train, int validation, int test, const TuneSetOptions& options);
/// Indices (i, j) of training[i] == held_out[j] by fingerprint; empty when disjoint.
std::vector<std::pair<std::size_t, std::size_t>> sharedScenarios(const std::vector<std::string>& training_yaml,
                                                                 const std::vector<std::string>& held_out_yaml);

// ---------------------------------------------------------------- objective

struct ObjectiveWeights {
  double collision{1000};     ///< s added per collision
  double noncompliant{100};   ///< s added per non-compliant encounter
  double not_reached{2000};   ///< s added when the goal is not reached (its time counts as sim_time_limit)
};

struct ScenarioOutcome {
  bool reached{false};
  double sailing_time{0};  ///< s; the time limit when the goal was not reached
  double path_length{0};
  int collisions{0};
  int noncompliant{0};
  int encounters{0};
  double cost{0};          ///< sailing_time + the weighted penalties
};

struct Evaluation {
  double objective{0};  ///< mean cost over the scenarios
  std::vector<ScenarioOutcome> outcomes;
  int reached{0}, collisions{0}, noncompliant{0}, encounters{0};
  double mean_time_reached{0};  ///< mean sailing time over the runs that reached the goal (NaN if none)
};

struct EvalOptions {
  std::string planner{"coc-rrtstar"};
  std::string local{"proposed"};
  std::optional<std::uint64_t> iterations;  ///< global planner budget; default the planner's own
  std::uint64_t seed{1};                    ///< planner seed of scenario i is derived from (seed, i)
  int jobs{2};                              ///< threads; results are combined in index order
  ObjectiveWeights weights;
};

/// A parameter assignment: names from the parameter catalog and values.
using Assignment = std::vector<std::pair<std::string, double>>;

/// Simulates every scenario with `assignment` applied over its planner parameters and returns
/// the objective. The compliance judge uses each scenario's own (untuned) thresholds. The
/// result does not depend on `jobs`.
Evaluation evaluate(const std::vector<Scenario>& scenarios, const Assignment& assignment, const EvalOptions& options);

// ---------------------------------------------------------------- optimiser

/// Local (from x0): NelderMead, Bobyqa, Cobyla, Sbplx. Global (the whole box, a population
/// seeded by the search's seed; x0 is not special): Crs2 (controlled random search with local
/// mutation), Isres (an evolution strategy), Esch (an evolutionary algorithm). Debian's NLopt has
/// no CMA-ES.
enum class Algorithm { NelderMead, Bobyqa, Cobyla, Sbplx, Crs2, Isres, Esch };
/// "neldermead", "bobyqa", "cobyla", "sbplx", "crs2", "isres", "esch"; throws InputError naming --algorithm.
Algorithm parseAlgorithm(const std::string& name);
const char* algorithmName(Algorithm a);
bool globalAlgorithm(Algorithm a);

struct MinimiseResult {
  std::vector<double> x;               ///< best point found (in the box's coordinates)
  double f{0};
  int evaluations{0};
  std::vector<double> history;         ///< f of every evaluation, in order
  std::string stop_reason;
};

/// Minimises f over the box [lo, hi] from x0 with at most max_evaluations calls, working in
/// unit coordinates (each dimension mapped to [0, 1]); initial step `step` of the unit box (local
/// algorithms). A global algorithm's population is 2 (n + 1) points (NLopt's defaults, 10-20
/// (n + 1), would spend a tuning budget on the first generation), drawn from `seed`.
/// Deterministic. An exception thrown by f stops the search and is rethrown.
MinimiseResult minimise(const std::function<double(const std::vector<double>&)>& f, const std::vector<double>& x0,
                        const std::vector<double>& lo, const std::vector<double>& hi, int max_evaluations,
                        Algorithm algorithm = Algorithm::NelderMead, double step = 0.25, std::uint64_t seed = 1);

// ---------------------------------------------------------------- tune

struct TuneParam {
  std::string name;
  double lo{0}, hi{0};   ///< the search box (within the parameter's declared range)
  double start{0};       ///< Table 3 / the declared default
};
/// The default set: DWA weights, COLREGs margins, COC-RRT* gains, with their documented boxes.
std::vector<std::string> defaultTuneParamNames();
/// The default set for a generator: without the COC-RRT* gains for Encounters (open water, no
/// current: they change nothing there).
std::vector<std::string> defaultTuneParamNames(TuneGenerator generator);
/// The global planner tune uses by default: astar for Encounters (the benchmark's: on open
/// water its plan is the straight line), coc-rrtstar for Crossings.
std::string defaultTunePlanner(TuneGenerator generator);
/// The search box of one parameter: the documented box for the default set, else the
/// parameter's own range capped to [default/4, default*4] (or [0, 1] for a zero default).
/// Throws InputError naming --params for an unknown name.
TuneParam tuneParam(const std::string& name);
/// Parses "a,b,c" (throws InputError naming --params on unknown or repeated names).
std::vector<TuneParam> parseTuneParams(const std::string& list);

struct TuneOptions {
  std::vector<TuneParam> params;
  int train{8}, test{8};
  /// Validation scenarios: the `finalists` best training candidates and Table 3 are compared
  /// there, and Table 3 is kept unless one is better with 95 % confidence (its paired bootstrap
  /// interval of gain above 0). 0: the best training candidate.
  int validation{0};
  int finalists{4};
  std::uint64_t seed{1};
  int evaluations{40};
  Algorithm algorithm{Algorithm::NelderMead};
  EvalOptions eval;
  EncounterGenOptions gen;  ///< the Crossings generator's settings
  TuneGenerator generator{TuneGenerator::Encounters};
  bool realistic_sensing{false}, model_3dof{false};  ///< see TuneSetOptions
  /// After each evaluation: (done, budget, its training objective, best so far).
  std::function<void(int done, int budget, double f, double best)> progress;
};

/// The held-out comparison, scenario by scenario (paired): gain = mean cost with Table 3 - mean
/// cost tuned (s, > 0: tuned is better), relative = gain / Table 3's mean, each with a 95 %
/// percentile bootstrap interval (resampling scenarios, seeded: deterministic).
struct PairedGain {
  int n{0}, resamples{0};
  double mean_default{0}, mean_tuned{0};
  double gain{0}, gain_lo{0}, gain_hi{0};
  double relative{0}, relative_lo{0}, relative_hi{0};
  int better{0}, worse{0};  ///< scenarios where tuned costs less / more
};
PairedGain pairedGain(const Evaluation& table3, const Evaluation& tuned, std::uint64_t seed, int resamples = 2000);

struct Finalist {
  std::vector<double> values;
  double train{0}, validation{0};
  double validation_gain_lo{0};  ///< s, the lower end of its 95 % interval of gain over Table 3 there
};

struct TuneResult {
  std::vector<TuneParam> params;
  std::vector<double> defaults, tuned;
  MinimiseResult search;               ///< on the training set
  double train_default{0}, train_tuned{0};
  /// Validation (empty Evaluations without a validation set): the finalists, Table 3 first.
  std::vector<Finalist> finalists;
  Evaluation validation_default, validation_tuned;
  bool kept_default{false};            ///< no finalist beat Table 3 on the validation set with confidence
  Evaluation heldout_default, heldout_tuned;  ///< the reported result
  PairedGain heldout_gain;
  std::vector<std::string> training_yaml, held_out_yaml, validation_yaml;
};

TuneResult runTune(const TuneOptions& options);

/// `planner:` block with the tuned values (and a comment header): paste into a scenario.
std::string tunedYaml(const TuneResult& r);
/// A Markdown report: settings, tuned vs Table 3, held-out objective for both, per-scenario table.
std::string tuneReport(const TuneResult& r, const TuneOptions& o);

}  // namespace usvplan::study
