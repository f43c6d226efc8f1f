// usvplan tune [--params K1,K2,...] [--generator G] [--train N] [--validation V] [--test M]
//              [--finalists F] [--seed S] [--evaluations N] [--algorithm A] [--sensing S]
//              [--model M] [--planner P] [--local L] [--iterations N] [--jobs J] [--out DIR]
// Tunes planner parameters on seeded random encounter scenarios with a derivative-free
// optimiser (NLopt, local or global), keeps Table 3 unless a finalist beats it on a VALIDATION
// set, and reports the tuned values next to Table 3's on a HELD-OUT set with a bootstrap
// interval (docs/parameter-studies.md).
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "options.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/global/planner.hpp"
#include "usvplan/local/planner.hpp"
#include "usvplan/study/tune.hpp"

namespace usvplan::cli {
namespace {

struct TuneCliOptions {
  std::string params;
  std::string generator{"encounters"};
  int train{8}, test{8}, validation{8}, finalists{4};
  std::uint64_t seed{1};
  int evaluations{40};
  std::string algorithm{"neldermead"};
  std::string sensing{"perfect"}, model{"kinematic"};
  std::string planner;  // default: the generator's (study::defaultTunePlanner)
  std::string local{"proposed"};
  std::optional<std::uint64_t> iterations;
  int jobs{2};
  std::string out{"out/tune"};
};

nlohmann::json evaluationJson(const study::Evaluation& e) {
  nlohmann::json j{{"objective", e.objective},       {"reached", e.reached},       {"collisions", e.collisions},
                   {"noncompliant", e.noncompliant}, {"encounters", e.encounters},
                   {"mean_time_reached", std::isfinite(e.mean_time_reached) ? nlohmann::json(e.mean_time_reached)
                                                                            : nlohmann::json(nullptr)}};
  for (const auto& r : e.outcomes)
    j["scenarios"].push_back({{"reached", r.reached}, {"sailing_time", r.sailing_time}, {"path_length", r.path_length},
                              {"collisions", r.collisions}, {"noncompliant", r.noncompliant}, {"encounters", r.encounters},
                              {"cost", r.cost}});
  return j;
}

nlohmann::json gainJson(const study::PairedGain& g) {
  return {{"scenarios", g.n},          {"resamples", g.resamples},     {"mean_table3", g.mean_default},
          {"mean_tuned", g.mean_tuned}, {"gain", g.gain},               {"gain_ci95", {g.gain_lo, g.gain_hi}},
          {"relative", g.relative},     {"relative_ci95", {g.relative_lo, g.relative_hi}},
          {"better", g.better},         {"worse", g.worse}};
}

int runTuneCommand(TuneCliOptions c) {
  study::TuneOptions o;
  o.generator = study::parseGenerator(c.generator);
  if (c.sensing != "perfect" && c.sensing != "realistic")
    throw InputError("", "--sensing", "'" + c.sensing + "': perfect or realistic");
  if (c.model != "kinematic" && c.model != "3dof") throw InputError("", "--model", "'" + c.model + "': kinematic or 3dof");
  if (c.sensing == "realistic" && o.generator != study::TuneGenerator::Encounters)
    throw InputError("", "--sensing", "realistic sensing needs --generator encounters");
  o.realistic_sensing = c.sensing == "realistic";
  o.model_3dof = c.model == "3dof";
  if (c.planner.empty()) c.planner = study::defaultTunePlanner(o.generator);
  std::string names;
  for (const auto& n : study::defaultTuneParamNames(o.generator)) names += (names.empty() ? "" : ",") + n;
  o.params = study::parseTuneParams(c.params.empty() ? names : c.params);
  o.train = c.train;
  o.test = c.test;
  o.validation = c.validation;
  o.finalists = c.finalists;
  o.seed = c.seed;
  o.evaluations = c.evaluations;
  o.algorithm = study::parseAlgorithm(c.algorithm);
  o.eval.planner = c.planner;
  o.eval.local = c.local;
  o.eval.iterations = c.iterations;
  o.eval.jobs = c.jobs;
  o.eval.seed = c.seed;
  // Unknown planner names fail before any work.
  (void)globalPlannerRegistry().get(c.planner);
  (void)localPlannerRegistry().get(c.local);
  if (isatty(2))
    o.progress = [](int done, int budget, double f, double best) {
      std::cerr << fmt::format("\rtune: {}/{} evaluations, objective {:.2f} s, best {:.2f} s   ", done, budget, f, best)
                << std::flush;
    };
  const study::TuneResult r = study::runTune(o);
  if (isatty(2)) std::cerr << '\n';

  namespace fs = std::filesystem;
  fs::create_directories(fs::path(c.out) / "scenarios");
  std::ofstream(fs::path(c.out) / "tuned.yaml") << study::tunedYaml(r);
  std::ofstream(fs::path(c.out) / "report.md") << study::tuneReport(r, o);
  for (std::size_t i = 0; i < r.training_yaml.size(); ++i)
    std::ofstream(fs::path(c.out) / "scenarios" / fmt::format("train-{:03}.yaml", i)) << r.training_yaml[i];
  for (std::size_t i = 0; i < r.held_out_yaml.size(); ++i)
    std::ofstream(fs::path(c.out) / "scenarios" / fmt::format("heldout-{:03}.yaml", i)) << r.held_out_yaml[i];
  for (std::size_t i = 0; i < r.validation_yaml.size(); ++i)
    std::ofstream(fs::path(c.out) / "scenarios" / fmt::format("validation-{:03}.yaml", i)) << r.validation_yaml[i];
  nlohmann::json j{{"seed", c.seed},
                   {"generator", c.generator},
                   {"sensing", c.sensing},
                   {"model", c.model},
                   {"train", c.train},
                   {"validation", c.validation},
                   {"test", c.test},
                   {"algorithm", c.algorithm},
                   {"evaluations_budget", c.evaluations},
                   {"evaluations_used", r.search.evaluations},
                   {"planner", c.planner},
                   {"local", c.local}};
  for (std::size_t i = 0; i < r.params.size(); ++i)
    j["params"].push_back({{"name", r.params[i].name}, {"lo", r.params[i].lo}, {"hi", r.params[i].hi},
                           {"default", r.defaults[i]}, {"tuned", r.tuned[i]}});
  j["train_objective_default"] = r.train_default;
  j["train_objective_tuned"] = r.train_tuned;
  if (!r.finalists.empty()) {
    j["validation_default"] = evaluationJson(r.validation_default);
    j["validation_tuned"] = evaluationJson(r.validation_tuned);
    for (const auto& f : r.finalists)
      j["finalists"].push_back({{"values", f.values},
                                {"train_objective", f.train},
                                {"validation_objective", f.validation},
                                {"validation_gain_ci95_low", f.validation_gain_lo}});
  }
  j["kept_table3"] = r.kept_default;
  j["heldout_default"] = evaluationJson(r.heldout_default);
  j["heldout_tuned"] = evaluationJson(r.heldout_tuned);
  j["heldout_gain"] = gainJson(r.heldout_gain);
  j["history"] = r.search.history;
  std::ofstream(fs::path(c.out) / "tune.json") << j.dump(2) << '\n';

  std::cout << fmt::format(
      "tune: seed {}, {} scenarios ({} sensing, {} model): {} training / {} validation / {} held-out, {} + {}, {} ({}/{} "
      "evaluations, stop: {})\n",
      c.seed, c.generator, c.sensing, c.model, c.train, c.validation, c.test, c.planner, c.local, c.algorithm,
      r.search.evaluations, c.evaluations, r.search.stop_reason);
  std::cout << fmt::format("{:<20} {:>18} {:>12} {:>12}\n", "parameter", "box", "Table 3", "tuned");
  for (std::size_t i = 0; i < r.params.size(); ++i)
    std::cout << fmt::format("{:<20} {:>18} {:>12g} {:>12.4g}\n", r.params[i].name,
                             fmt::format("[{:g}, {:g}]", r.params[i].lo, r.params[i].hi), r.defaults[i], r.tuned[i]);
  const auto line = [&](const char* which, const study::Evaluation& e) {
    std::cout << fmt::format("held-out {:<8} objective {:>9.2f} s   reached {}/{}   collisions {}   non-compliant {}/{}\n", which,
                             e.objective, e.reached, e.outcomes.size(), e.collisions, e.noncompliant, e.encounters);
  };
  if (!r.finalists.empty())
    std::cout << fmt::format("validation: Table 3 {:.2f} s, best of {} finalists {:.2f} s: {}\n", r.validation_default.objective,
                             r.finalists.size() - 1, r.validation_tuned.objective,
                             r.kept_default ? "Table 3 kept (no finalist beat it with 95% confidence)" : "the finalist is returned");
  line("Table 3", r.heldout_default);
  line("tuned", r.heldout_tuned);
  const study::PairedGain& g = r.heldout_gain;
  std::cout << fmt::format("held-out gain {:+.2f} s per scenario, 95% CI [{:+.2f}, {:+.2f}] ({:+.1f}%, CI [{:+.1f}%, {:+.1f}%]); "
                           "better on {}, worse on {} of {}\n",
                           g.gain, g.gain_lo, g.gain_hi, 100 * g.relative, 100 * g.relative_lo, 100 * g.relative_hi, g.better,
                           g.worse, g.n);
  std::cout << fmt::format("(training objective, not the result: Table 3 {:.2f} s, tuned {:.2f} s)\n", r.train_default,
                           r.train_tuned);
  std::cout << fmt::format("wrote {0}/tuned.yaml {0}/report.md {0}/tune.json {0}/scenarios/\n", c.out);
  return 0;
}

}  // namespace

Runner registerTune(CLI::App& app) {
  auto opt = std::make_shared<TuneCliOptions>();
  CLI::App* sub = app.add_subcommand("tune", "Tune planner parameters on random encounter scenarios; report on a held-out set");
  sub->add_option("--params", opt->params,
                  "Comma-separated parameter names (default: heading_weight,dist_weight,velocity_weight,colregs_dcpa_safe,"
                  "colregs_tcpa_max,colregs_range,current_gain,obstacle_gain)");
  sub->add_option("--generator", opt->generator,
                  "Scenarios: encounters (the encounter benchmark's random encounters; held-out = its set of --seed) or "
                  "crossings (islands, eddies, crossing ships)")
      ->capture_default_str();
  sub->add_option("--train", opt->train, "Training scenarios")->capture_default_str()->check(CLI::Range(1, 100000));
  sub->add_option("--validation", opt->validation,
                  "Validation scenarios: the finalists and Table 3 compared there, Table 3 kept unless beaten (0: none)")
      ->capture_default_str()
      ->check(CLI::Range(0, 100000));
  sub->add_option("--finalists", opt->finalists, "Best training candidates compared on the validation set")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  sub->add_option("--test", opt->test, "Held-out scenarios")->capture_default_str()->check(CLI::Range(1, 100000));
  sub->add_option("--sensing", opt->sensing, "perfect, or realistic (the benchmark's AIS and radar; --generator encounters)")
      ->capture_default_str();
  sub->add_option("--model", opt->model, "kinematic or 3dof (the own ship's model)")->capture_default_str();
  sub->add_option("--seed", opt->seed, "Seed of the scenario sets and the planner runs")->capture_default_str();
  sub->add_option("--evaluations", opt->evaluations, "Budget: objective evaluations of the optimiser (each runs every training scenario)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000000));
  sub->add_option("--algorithm", opt->algorithm,
                  "NLopt: neldermead, bobyqa, cobyla, sbplx (local, from Table 3) or crs2, isres, esch (global)")
      ->capture_default_str();
  sub->add_option("--planner", opt->planner, "Global planner (default: astar for encounters, coc-rrtstar for crossings)");
  sub->add_option("--local", opt->local, "Local planner")->capture_default_str();
  addIterationsOption(*sub, opt->iterations);
  sub->add_option("--jobs", opt->jobs, "Threads evaluating one candidate's scenarios (results do not depend on it)")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  sub->add_option("--out", opt->out, "Output folder (tuned.yaml, report.md, tune.json, scenarios/)")->capture_default_str();
  return [opt] { return runTuneCommand(*opt); };
}

}  // namespace usvplan::cli
