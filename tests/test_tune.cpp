// usvplan tune: the optimiser finds known optima, the scenario sets are disjoint and seeded,
// evaluation does not depend on the thread count, and a tiny tune writes a loadable planner block.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "sim_support.hpp"
#include "usvplan/global/sampling_params.hpp"
#include "usvplan/local/dwa_params.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/data/scenario_loader.hpp"
#include "usvplan/sim/simulator.hpp"
#include "usvplan/study/encounters.hpp"
#include "usvplan/study/sweep.hpp"
#include "usvplan/study/tune.hpp"

using namespace usvplan;
using namespace usvplan::study;

namespace {

// Small, quick scenarios for the end-to-end tests: a 200 m map (a route of about 140 m, 14 s),
// one ship, at most one island, and a time limit of 1.5 x 14 s + 5 s.
EncounterGenOptions smallGen() {
  return {.half_size = 100, .min_islands = 0, .max_islands = 1, .min_ships = 1, .max_ships = 1, .time_limit_factor = 1.5,
          .time_limit_margin = 5.0};
}

// Sanitizer builds run these ~25x slower: keep the planners' budgets small.
EvalOptions quickEval(int jobs) {
  EvalOptions e;  // weights: the defaults
  e.iterations = 200;
  e.jobs = jobs;
  e.seed = 7;
  return e;
}

// A tiny tune of `params`: two small training scenarios, one held out.
TuneOptions tinyTune(const std::string& params, std::uint64_t seed, int evaluations) {
  TuneOptions o;
  o.params = parseTuneParams(params);
  o.train = 2;
  o.test = 1;
  o.seed = seed;
  o.evaluations = evaluations;
  o.gen = smallGen();
  o.generator = TuneGenerator::Crossings;
  o.eval = quickEval(2);
  return o;
}

}  // namespace

TEST(TuneOptimiser, FindsTheMinimumOfAShiftedQuadratic) {
  const std::vector<double> c{0.3, -1.2, 2.5};
  int calls = 0;
  const auto f = [&](const std::vector<double>& x) {
    ++calls;
    double s = 0;
    for (std::size_t i = 0; i < x.size(); ++i) s += (i + 1.0) * (x[i] - c[i]) * (x[i] - c[i]);
    return 5.0 + s;
  };
  for (Algorithm a : {Algorithm::NelderMead, Algorithm::Bobyqa, Algorithm::Cobyla, Algorithm::Sbplx}) {
    calls = 0;
    const MinimiseResult r = minimise(f, {0, 0, 0}, {-5, -5, -5}, {5, 5, 5}, 800, a);
    SCOPED_TRACE(algorithmName(a));
    ASSERT_EQ(r.x.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(r.x[i], c[i], 1e-3);
    EXPECT_NEAR(r.f, 5.0, 1e-5);
    EXPECT_EQ(r.evaluations, calls);
    EXPECT_EQ(static_cast<int>(r.history.size()), calls);
    EXPECT_LE(calls, 800);
    EXPECT_DOUBLE_EQ(*std::min_element(r.history.begin(), r.history.end()), r.f);
  }
}

TEST(TuneOptimiser, FindsTheRosenbrockValley) {
  const auto rosen = [](const std::vector<double>& x) {
    return 100.0 * (x[1] - x[0] * x[0]) * (x[1] - x[0] * x[0]) + (1.0 - x[0]) * (1.0 - x[0]);
  };
  for (Algorithm a : {Algorithm::NelderMead, Algorithm::Bobyqa}) {
    SCOPED_TRACE(algorithmName(a));
    const MinimiseResult r = minimise(rosen, {-1.2, 1.0}, {-2, -2}, {2, 3}, 2000, a);
    EXPECT_NEAR(r.x[0], 1.0, 1e-2);
    EXPECT_NEAR(r.x[1], 1.0, 2e-2);
    EXPECT_LT(r.f, 1e-4);
  }
}

TEST(TuneOptimiser, KeepsTheBudgetTheBoxAndDeterminism) {
  // The optimum (3, 3) is outside the box [0, 1]^2: the answer is the corner, in at most 25 calls.
  int calls = 0;
  const auto f = [&](const std::vector<double>& x) {
    ++calls;
    EXPECT_GE(x[0], 0.0);
    EXPECT_LE(x[0], 1.0);
    EXPECT_GE(x[1], 0.0);
    EXPECT_LE(x[1], 1.0);
    return (x[0] - 3) * (x[0] - 3) + (x[1] - 3) * (x[1] - 3);
  };
  const MinimiseResult a = minimise(f, {0.5, 0.5}, {0, 0}, {1, 1}, 25);
  EXPECT_LE(calls, 25);
  EXPECT_EQ(a.evaluations, calls);
  EXPECT_NEAR(a.x[0], 1.0, 0.05);
  EXPECT_NEAR(a.x[1], 1.0, 0.05);
  const MinimiseResult b = minimise(f, {0.5, 0.5}, {0, 0}, {1, 1}, 25);
  EXPECT_EQ(a.history, b.history);
  EXPECT_EQ(a.x, b.x);
}

TEST(TuneOptimiser, RethrowsTheObjectivesErrorAndRefusesBadBoxes) {
  int calls = 0;
  const auto f = [&](const std::vector<double>&) -> double {
    if (++calls == 3) throw std::runtime_error("boom");
    return static_cast<double>(calls);
  };
  EXPECT_THROW(minimise(f, {0.5}, {0}, {1}, 50), std::runtime_error);
  EXPECT_EQ(calls, 3);
  const auto g = [](const std::vector<double>&) { return 0.0; };
  EXPECT_THROW(minimise(g, {2.0}, {0}, {1}, 10), std::invalid_argument);
  EXPECT_THROW(minimise(g, {0.0}, {1}, {1}, 10), std::invalid_argument);
  EXPECT_THROW(parseAlgorithm("simplex"), InputError);
}

TEST(TuneScenarios, TrainingAndHeldOutSetsNeverShareAScenario) {
  for (std::uint64_t seed : {1u, 2u, 99u}) {
    const EncounterSets s = makeEncounterSets(seed, 25, 25);
    ASSERT_EQ(s.training.size(), 25u);
    ASSERT_EQ(s.held_out.size(), 25u);
    EXPECT_TRUE(sharedScenarios(s.training_yaml, s.held_out_yaml).empty());
    // Nor does any set repeat itself.
    std::set<std::string> all;
    for (const auto& y : s.training_yaml) all.insert(scenarioFingerprint(y));
    for (const auto& y : s.held_out_yaml) all.insert(scenarioFingerprint(y));
    EXPECT_EQ(all.size(), 50u);
  }
  // The check itself sees a repeat (names differ, contents equal).
  const std::string a = encounterScenarioYaml(5, ScenarioSet::Training, 3);
  std::string renamed = a;
  renamed.replace(renamed.find("name: "), std::string("name: tune-train-5-3").size(), "name: copy");
  const auto shared = sharedScenarios({encounterScenarioYaml(5, ScenarioSet::Training, 0), a}, {renamed});
  ASSERT_EQ(shared.size(), 1u);
  EXPECT_EQ(shared[0].first, 1u);
  EXPECT_EQ(shared[0].second, 0u);
}

TEST(TuneScenarios, AreDeterministicBySeedAndVaried) {
  EXPECT_EQ(encounterScenarioYaml(3, ScenarioSet::HeldOut, 4), encounterScenarioYaml(3, ScenarioSet::HeldOut, 4));
  EXPECT_NE(scenarioFingerprint(encounterScenarioYaml(3, ScenarioSet::HeldOut, 4)),
            scenarioFingerprint(encounterScenarioYaml(4, ScenarioSet::HeldOut, 4)));
  int with_eddy = 0, with_islands = 0;
  std::set<std::size_t> ship_counts;
  for (int i = 0; i < 40; ++i) {
    const Scenario s = encounterScenario(11, ScenarioSet::Training, i);
    EXPECT_GE(s.ships.size(), 1u);
    EXPECT_LE(s.ships.size(), 3u);
    EXPECT_LE(s.islands.size(), 3u);
    ship_counts.insert(s.ships.size());
    with_islands += s.islands.size() > 0 ? 1 : 0;
    with_eddy += s.current->at(s.start.position * 0.5 + s.goal.position * 0.5, 0.0).norm() > 0.0 ? 1 : 0;
    EXPECT_TRUE(s.placementProblem(s.start.position).empty());
    EXPECT_TRUE(s.placementProblem(s.goal.position).empty());
    EXPECT_GT(SimParams::from(s.params).sim_time_limit, (s.goal.position - s.start.position).norm() / s.vessel.speed);
  }
  EXPECT_EQ(ship_counts.size(), 3u);
  EXPECT_GT(with_eddy, 5);
  EXPECT_LT(with_eddy, 35);
  EXPECT_GT(with_islands, 10);
}

TEST(TuneParams, DefaultSetHasBoxesAroundTable3AndBadNamesAreRefused) {
  const auto names = defaultTuneParamNames();
  for (const auto& n : names) {
    const TuneParam p = tuneParam(n);
    const ParamInfo* info = findParameter(n);
    ASSERT_NE(info, nullptr) << n;
    EXPECT_LT(p.lo, p.start) << n;
    EXPECT_GT(p.hi, p.start) << n;
    EXPECT_GE(p.lo, info->min) << n;
    EXPECT_LE(p.hi, info->max) << n;
    EXPECT_DOUBLE_EQ(p.start, info->default_value) << n;
  }
  EXPECT_THROW(parseTuneParams("heading_weight,nope"), InputError);
  EXPECT_THROW(parseTuneParams("heading_weight,heading_weight"), InputError);
  EXPECT_THROW(parseTuneParams(""), InputError);
  EXPECT_EQ(parseTuneParams("dwa_horizon,current_gain").size(), 2u);
}

TEST(TuneEvaluate, SameResultForOneAndTwoThreads) {
  const EncounterSets sets = makeEncounterSets(21, 3, 1, smallGen());
  const Assignment a{{"heading_weight", 0.12}, {"current_gain", 0.9}};
  const Evaluation one = evaluate(sets.training, a, quickEval(1));
  const Evaluation two = evaluate(sets.training, a, quickEval(2));
  ASSERT_EQ(one.outcomes.size(), 3u);
  EXPECT_EQ(one.objective, two.objective);  // bit for bit
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(one.outcomes[i].cost, two.outcomes[i].cost);
    EXPECT_EQ(one.outcomes[i].collisions, two.outcomes[i].collisions);
    // The cost is the stated objective of that run.
    const ScenarioOutcome& o = one.outcomes[i];
    EXPECT_DOUBLE_EQ(o.cost, o.sailing_time + 1000.0 * o.collisions + 100.0 * o.noncompliant + (o.reached ? 0.0 : 2000.0));
  }
  double mean = 0;
  for (const auto& o : one.outcomes) mean += o.cost;
  EXPECT_DOUBLE_EQ(one.objective, mean / 3.0);
  EXPECT_THROW(evaluate(sets.training, {{"no_such", 1.0}}, quickEval(2)), InputError);
}

TEST(TuneEndToEnd, SameSeedSameResultForOneAndTwoJobs) {
  TuneOptions o = tinyTune("dist_weight,obstacle_gain", 9, 4);
  const TuneResult r2 = runTune(o);
  o.eval.jobs = 1;
  const TuneResult r1 = runTune(o);
  EXPECT_EQ(r1.tuned, r2.tuned);
  EXPECT_EQ(r1.search.history, r2.search.history);
  EXPECT_EQ(r1.heldout_tuned.objective, r2.heldout_tuned.objective);
  EXPECT_EQ(r1.heldout_default.objective, r2.heldout_default.objective);
  EXPECT_EQ(tunedYaml(r1), tunedYaml(r2));
}

TEST(TuneEndToEnd, TinyTuneWritesALoadablePlannerBlock) {
  TuneOptions o = tinyTune("heading_weight,current_gain", 4, 10);
  int progress_calls = 0;
  o.progress = [&](int done, int budget, double, double) {
    ++progress_calls;
    EXPECT_LE(done, budget);
  };
  const TuneResult r2 = runTune(o);
  ASSERT_EQ(r2.tuned.size(), 2u);
  EXPECT_LE(r2.search.evaluations, 10);
  EXPECT_EQ(progress_calls, r2.search.evaluations);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_GE(r2.tuned[i], r2.params[i].lo);
    EXPECT_LE(r2.tuned[i], r2.params[i].hi);
  }
  EXPECT_DOUBLE_EQ(r2.defaults[0], 0.08);
  EXPECT_DOUBLE_EQ(r2.defaults[1], 1.2);
  // The tuned point is the best training evaluation, never worse than the default (which the
  // search evaluates first).
  EXPECT_DOUBLE_EQ(r2.train_tuned, *std::min_element(r2.search.history.begin(), r2.search.history.end()));
  EXPECT_LE(r2.train_tuned, r2.train_default);
  EXPECT_DOUBLE_EQ(r2.train_default, r2.search.history.front());
  ASSERT_EQ(r2.heldout_default.outcomes.size(), 1u);
  EXPECT_TRUE(sharedScenarios(r2.training_yaml, r2.held_out_yaml).empty());

  // tuned.yaml's planner block, pasted into a scenario, loads and sets exactly the tuned values.
  const std::string block = tunedYaml(r2);
  std::ifstream in(std::string(USVPLAN_SOURCE_DIR) + "/scenarios/scene2-ships.yaml");
  std::stringstream scene;
  scene << in.rdbuf();
  std::string text = scene.str();
  text = text.substr(0, text.find("\nplanner:") + 1) + block;
  const Scenario s = loadScenarioFromString(text, USVPLAN_SOURCE_DIR "/scenarios", "merged.yaml");
  EXPECT_EQ(DwaParams::from(s.params).heading_weight, r2.tuned[0]);
  EXPECT_EQ(SamplingParams::from(s.params).current_gain, r2.tuned[1]);
  EXPECT_EQ(DwaParams::from(s.params).dist_weight, DwaParams{}.dist_weight);

  const std::string report = tuneReport(r2, o);
  EXPECT_NE(report.find("held-out"), std::string::npos);
  EXPECT_NE(report.find("heading_weight"), std::string::npos);
}

TEST(TuneObjective, TheComplianceJudgeReadsItsOwnThresholdsNeverThePlanners) {
  // Plain DWA ignores the COLREGs parameters, so all three runs sail the same track; only the
  // thresholds differ. A candidate that shrinks colregs_range to 0 (no ship is ever classified
  // by the planner) must not be judged by that: the judge reads judge_range.
  const Scenario base = loadScenario(USVPLAN_SOURCE_DIR "/scenarios/encounters/crossing-giveway.yaml");
  const Scenario loose = study::withParameter(base, "planner.colregs_range", 0.0);
  const Scenario blind_judge = study::withParameter(base, "planner.judge_range", 0.0);
  test_support::NamedRun req{.scenario = &base, .global_planner = "astar", .local_planner = "dwa"};
  const SimResult a = test_support::simulate(req);
  req.scenario = &loose;
  const SimResult b = test_support::simulate(req);
  req.scenario = &blind_judge;
  const SimResult c = test_support::simulate(req);
  ASSERT_EQ(a.encounters.size(), 1u);
  ASSERT_EQ(b.encounters.size(), 1u);
  ASSERT_EQ(c.encounters.size(), 1u);
  EXPECT_FALSE(a.encounters[0].compliant) << a.encounters[0].reason;
  EXPECT_EQ(a.sailing_time, b.sailing_time);  // the same track
  EXPECT_EQ(b.encounters[0].compliant, a.encounters[0].compliant);  // the planner's range is not the judge's
  EXPECT_EQ(b.encounters[0].type, a.encounters[0].type);
  EXPECT_EQ(b.encounters[0].reason, a.encounters[0].reason);
  EXPECT_TRUE(c.encounters[0].compliant);  // ...while the judge's own range does move it
  EXPECT_EQ(c.encounters[0].type, "none");
  // And the tuner refuses to tune the judge.
  EXPECT_THROW(study::tuneParam("judge_dcpa_safe"), InputError);
}

// ---------------------------------------------------------------- issue 20: tuning that generalises

TEST(TuneOptimiser, GlobalAlgorithmsFindTheQuadraticsMinimumAndRepeatBySeed) {
  const auto f = [](const std::vector<double>& x) { return 2.0 + (x[0] - 1.5) * (x[0] - 1.5) + 3 * (x[1] + 2) * (x[1] + 2); };
  for (Algorithm a : {Algorithm::Crs2, Algorithm::Isres, Algorithm::Esch}) {
    SCOPED_TRACE(algorithmName(a));
    EXPECT_TRUE(globalAlgorithm(a));
    const MinimiseResult r = minimise(f, {0, 0}, {-5, -5}, {5, 5}, 600, a, 0.25, 7);
    EXPECT_LE(r.evaluations, 600);
    // CRS2 refines locally; the evolutionary ones only get near (measured: ISRES < 0.05, ESCH 0.055 above the minimum).
    EXPECT_NEAR(r.f, 2.0, a == Algorithm::Crs2 ? 1e-4 : a == Algorithm::Isres ? 0.05 : 0.1);
    EXPECT_EQ(minimise(f, {0, 0}, {-5, -5}, {5, 5}, 600, a, 0.25, 7).history, r.history);  // same seed, same search
    EXPECT_NE(minimise(f, {0, 0}, {-5, -5}, {5, 5}, 600, a, 0.25, 8).history, r.history);
  }
  EXPECT_FALSE(globalAlgorithm(Algorithm::NelderMead));
  EXPECT_EQ(parseAlgorithm("crs2"), Algorithm::Crs2);
  EXPECT_THROW(parseAlgorithm("cmaes"), InputError);
}

TEST(TuneScenarios, TheEncounterGeneratorsHeldOutSetIsTheBenchmarksAndTheThreeSetsAreDisjoint) {
  TuneSetOptions o;  // the encounter benchmark's generator
  const EncounterSets s = makeTuneSets(5, 3, 3, 4, o);
  ASSERT_EQ(s.held_out_yaml.size(), 4u);
  ASSERT_EQ(s.validation.size(), 3u);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(s.held_out_yaml[i], encounterYaml(randomEncounter(5, i)));  // random-5-i
  EXPECT_TRUE(sharedScenarios(s.training_yaml, s.held_out_yaml).empty());
  EXPECT_TRUE(sharedScenarios(s.training_yaml, s.validation_yaml).empty());
  EXPECT_TRUE(sharedScenarios(s.validation_yaml, s.held_out_yaml).empty());
  EXPECT_FALSE(s.training[0].vessel.model.enabled);
  EXPECT_FALSE(s.training[0].sensing.has_value());  // perfect sensing
  // Realistic sensing and the 3-DOF model, as the benchmark's --sensing / --model set them.
  o.realistic_sensing = true;
  o.model_3dof = true;
  const EncounterSets r = makeTuneSets(5, 1, 1, 1, o);
  EXPECT_NE(r.held_out_yaml[0].find("sensing: {ais:"), std::string::npos);
  EXPECT_TRUE(r.held_out[0].vessel.model.enabled);
  EXPECT_EQ(makeTuneSets(5, 1, 1, 1, o).held_out_yaml, r.held_out_yaml);
  EXPECT_EQ(parseGenerator("crossings"), TuneGenerator::Crossings);
  EXPECT_THROW(parseGenerator("imazu"), InputError);
  EXPECT_EQ(defaultTunePlanner(TuneGenerator::Encounters), "astar");
  EXPECT_EQ(defaultTuneParamNames(TuneGenerator::Encounters).size(), 6u);  // not the COC-RRT* gains on open water
}

TEST(TuneGain, APairedBootstrapIntervalAroundTheMeanGain) {
  const auto costs = [](std::vector<double> c) {
    Evaluation e;
    for (double x : c) e.outcomes.push_back(ScenarioOutcome{.cost = x});
    return e;
  };
  // Every scenario 1 s faster: the gain is 1 s whatever is resampled.
  const PairedGain same = pairedGain(costs({10, 20, 30, 40}), costs({9, 19, 29, 39}), 3);
  EXPECT_DOUBLE_EQ(same.gain, 1.0);
  EXPECT_DOUBLE_EQ(same.gain_lo, 1.0);
  EXPECT_DOUBLE_EQ(same.gain_hi, 1.0);
  EXPECT_DOUBLE_EQ(same.relative, 1.0 / 25.0);
  EXPECT_EQ(same.better, 4);
  EXPECT_EQ(same.worse, 0);
  // Mixed: better on three, much worse on one; the interval spans zero and holds the mean.
  const PairedGain mixed = pairedGain(costs({50, 50, 50, 50, 50, 50, 50, 50}), costs({48, 48, 48, 48, 48, 48, 48, 70}), 3);
  EXPECT_DOUBLE_EQ(mixed.gain, (7 * 2.0 - 20.0) / 8.0);
  EXPECT_LE(mixed.gain_lo, mixed.gain);
  EXPECT_GE(mixed.gain_hi, mixed.gain);
  EXPECT_LT(mixed.gain_lo, 0.0);
  EXPECT_GT(mixed.gain_hi, 0.0);
  EXPECT_EQ(mixed.better, 7);
  EXPECT_EQ(mixed.worse, 1);
  EXPECT_EQ(pairedGain(costs({50, 50, 50, 50, 50, 50, 50, 50}), costs({48, 48, 48, 48, 48, 48, 48, 70}), 3).gain_lo, mixed.gain_lo);
  EXPECT_THROW(pairedGain(costs({1, 2}), costs({1}), 3), std::invalid_argument);
}

TEST(TuneEndToEnd, TheValidationSetNeverLetsAWorseSetThanTable3Through) {
  TuneOptions o = tinyTune("heading_weight,velocity_weight", 6, 6);
  o.validation = 2;
  o.finalists = 2;
  const TuneResult r = runTune(o);
  ASSERT_FALSE(r.finalists.empty());
  EXPECT_LE(r.finalists.size(), 3u);
  EXPECT_EQ(r.finalists.front().values, r.defaults);  // Table 3 is always a finalist
  EXPECT_DOUBLE_EQ(r.validation_default.objective, r.finalists.front().validation);
  EXPECT_LE(r.validation_tuned.objective, r.validation_default.objective);
  if (r.kept_default) {
    EXPECT_EQ(r.tuned, r.defaults);
    EXPECT_EQ(r.heldout_tuned.objective, r.heldout_default.objective);
    EXPECT_DOUBLE_EQ(r.heldout_gain.gain, 0.0);
  } else {
    EXPECT_LT(r.validation_tuned.objective, r.validation_default.objective);
    for (const Finalist& f : r.finalists)
      if (f.values == r.tuned) {
        EXPECT_GT(f.validation_gain_lo, 0.0);  // better with confidence
      }
  }
  EXPECT_EQ(r.heldout_gain.n, 1);
  EXPECT_NE(tuneReport(r, o).find("Held-out gain"), std::string::npos);
  EXPECT_EQ(r.validation_yaml.size(), 2u);
  EXPECT_TRUE(sharedScenarios(r.validation_yaml, r.held_out_yaml).empty());
}
