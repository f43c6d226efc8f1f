#include "usvplan/study/tune.hpp"

#include <nlopt.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <tuple>

#include <fmt/format.h>

#include "usvplan/core/error.hpp"
#include "usvplan/core/rng.hpp"
#include "usvplan/data/scenario_loader.hpp"
#include "usvplan/sim/simulator.hpp"
#include "usvplan/study/encounters.hpp"
#include "usvplan/study/sweep.hpp"

namespace usvplan::study {
namespace {

constexpr double kOwnSpeed = 10.0;  // m/s, Table 3's u
constexpr double kInflation = 1.3;  // Table 3's E read as 1 + E = 1.3 (docs/scenario-format.md)

const char* setName(ScenarioSet set) {
  switch (set) {
    case ScenarioSet::Training: return "train";
    case ScenarioSet::HeldOut: return "heldout";
    case ScenarioSet::Validation: return "validation";
  }
  return "?";
}

Vec2 polar(double r, double angle) { return {r * std::cos(angle), r * std::sin(angle)}; }

std::string point(Vec2 p) { return fmt::format("[{:.2f}, {:.2f}]", p.x, p.y); }

}  // namespace

// ---------------------------------------------------------------- encounter scenarios

std::string encounterScenarioYaml(std::uint64_t seed, ScenarioSet set, int index, const EncounterGenOptions& o) {
  if (index < 0) throw std::invalid_argument("encounterScenarioYaml: negative index");
  if (!(o.half_size > 50.0) || !(o.time_limit_factor >= 1.0) || !(o.time_limit_margin >= 0.0) || o.min_islands < 0 || o.max_islands < o.min_islands || o.min_ships < 0 ||
      o.max_ships < o.min_ships)
    throw std::invalid_argument("encounterScenarioYaml: bad EncounterGenOptions");
  // One generator per (set, index): the training and held-out streams never share a draw.
  Rng rng = Rng::stream(seed, (static_cast<std::uint64_t>(set) << 32) | static_cast<std::uint64_t>(index));
  const double H = o.half_size;
  const double phi = rng.uniform(0.0, 2.0 * kPi);  // route direction
  const Vec2 dir = polar(1.0, phi), perp{-dir.y, dir.x};
  const double R = H * rng.uniform(0.65, 0.8);
  const Vec2 shift = perp * (H * rng.uniform(-0.15, 0.15));
  const Vec2 start = shift - dir * R, goal = shift + dir * R;
  const double route = 2.0 * R;
  const double t_route = route / kOwnSpeed;
  const auto along = [&](double s, double lateral) { return start + dir * (route * s) + perp * lateral; };

  std::string y;
  y += "format: 1\n";
  y += fmt::format("name: tune-{}-{}-{}\n", setName(set), seed, index);
  y += fmt::format("description: \"usvplan tune encounter scenario ({} set, seed {}, index {})\"\n", setName(set), seed, index);
  y += fmt::format("bounds: [[{0:.0f}, {0:.0f}], [{1:.0f}, {1:.0f}]]\n", -H, H);
  y += fmt::format("start: {{position: {}, heading: {:.4f}}}\n", point(start), wrapAngle(phi));
  y += fmt::format("goal: {{position: {}, tolerance: 10.0}}\n", point(goal));
  y += fmt::format("vessel: {{speed: {:.1f}, max_yaw_rate: 0.8, max_accel: 2.0, max_yaw_accel: 1.6, radius: 3.0}}\n", kOwnSpeed);

  // Optionally one eddy near the route, peak speed 2-5 m/s on its core rim (sqrt(2) a / rc).
  if (rng.chance(o.eddy_probability)) {
    const Vec2 c = along(rng.uniform(0.2, 0.8), rng.uniform(-100.0, 100.0));
    const double rc = rng.uniform(50.0, 100.0);
    const double peak = rng.uniform(2.0, 5.0);
    const double a = peak * rc / std::sqrt(2.0);
    const double turn = rng.chance(0.5) ? 1.0 : -1.0;
    y += fmt::format("current:\n  eddies:\n    - {{center: {}, a: [{:.2f}, {:.2f}], core_radius: {:.2f}}}\n", point(c), a,
                     turn * a, rc);
  }

  // 1-3 ships, each crossing the straight route at a random angle and time, 3-7 m/s, a few
  // metres off a collision course (so the encounter needs action, but not always the same).
  const int ships = o.min_ships + static_cast<int>(rng.below(static_cast<std::uint64_t>(o.max_ships - o.min_ships + 1)));
  std::string ship_lines;
  std::vector<std::pair<Vec2, Vec2>> tracks;  // each ship's track from t = 0 to 30 s past its meeting
  for (int k = 0; k < ships; ++k) {
    const double tc = rng.uniform(8.0, std::max(9.0, t_route - 8.0));
    const Vec2 meet = start + dir * (kOwnSpeed * tc);
    const double psi = phi + rng.uniform(-kPi, kPi);
    const double v = rng.uniform(3.0, 7.0);
    const Vec2 vel = polar(v, psi);
    const Vec2 miss = polar(1.0, psi + kPi / 2.0) * rng.uniform(-15.0, 15.0);
    const Vec2 p0 = meet - vel * tc + miss;
    tracks.emplace_back(p0, p0 + vel * (tc + 30.0));
    ship_lines += fmt::format("  - {{name: TS{}, radius: 5.0, start: {}, velocity: [{:.3f}, {:.3f}]}}\n", k + 1, point(p0),
                              vel.x, vel.y);
  }
  // 0-3 star-shaped islands near the route, clear of the start, the goal, one another
  // and the ships' tracks (the ships do not see islands, so none may sail through one).
  const int islands = o.min_islands + static_cast<int>(rng.below(static_cast<std::uint64_t>(o.max_islands - o.min_islands + 1)));
  std::vector<std::pair<Vec2, double>> placed;
  std::string statics;
  for (int k = 0; k < islands; ++k) {
    for (int attempt = 0; attempt < 30; ++attempt) {
      const Vec2 c = along(rng.uniform(0.2, 0.8), rng.uniform(-70.0, 70.0));
      const double r = rng.uniform(12.0, 35.0);
      const double reach = kInflation * 1.15 * r;  // the inflated outline's largest radius
      bool ok = (c - start).norm() > reach + 30.0 && (c - goal).norm() > reach + 30.0;
      for (const auto& [pc, pr] : placed) ok = ok && (c - pc).norm() > reach + kInflation * 1.15 * pr + 10.0;
      for (const auto& [a, b] : tracks) ok = ok && pointSegmentDistance(c, a, b) > reach + 5.0 + 10.0;
      if (!ok) continue;
      placed.emplace_back(c, r);
      const int n = 7;
      const double a0 = rng.uniform(0.0, 2.0 * kPi);
      std::string poly;
      for (int j = 0; j < n; ++j) {
        const double ang = a0 + 2.0 * kPi * (j + rng.uniform(-0.25, 0.25)) / n;  // sorted: a simple star polygon
        poly += (j ? ", " : "") + point(c + polar(r * rng.uniform(0.75, 1.15), ang));
      }
      statics += "    - polygon: [" + poly + "]\n";
      break;
    }
  }
  if (!statics.empty()) y += fmt::format("obstacles:\n  inflation: {:.1f}\n  static:\n", kInflation) + statics;

  if (!ship_lines.empty()) y += "ships:\n" + ship_lines;
  y += fmt::format("planner:\n  sim_time_limit: {:.0f}\n", o.time_limit_factor * t_route + o.time_limit_margin);
  return y;
}

Scenario encounterScenario(std::uint64_t seed, ScenarioSet set, int index, const EncounterGenOptions& options) {
  return loadScenarioFromString(encounterScenarioYaml(seed, set, index, options), ".",
                                fmt::format("tune-{}-{}-{}", setName(set), seed, index));
}

std::string scenarioFingerprint(const std::string& yaml) {
  std::istringstream in(yaml);
  std::string line, out;
  while (std::getline(in, line))
    if (line.rfind("name:", 0) != 0 && line.rfind("description:", 0) != 0) out += line + '\n';
  return out;
}

std::vector<std::pair<std::size_t, std::size_t>> sharedScenarios(const std::vector<std::string>& training_yaml,
                                                                 const std::vector<std::string>& held_out_yaml) {
  std::map<std::string, std::size_t> train;
  for (std::size_t i = 0; i < training_yaml.size(); ++i) train.emplace(scenarioFingerprint(training_yaml[i]), i);
  std::vector<std::pair<std::size_t, std::size_t>> shared;
  for (std::size_t j = 0; j < held_out_yaml.size(); ++j)
    if (auto it = train.find(scenarioFingerprint(held_out_yaml[j])); it != train.end()) shared.emplace_back(it->second, j);
  return shared;
}

EncounterSets makeEncounterSets(std::uint64_t seed, int train, int test, const EncounterGenOptions& options) {
  EncounterSets s;
  for (int i = 0; i < train; ++i) s.training_yaml.push_back(encounterScenarioYaml(seed, ScenarioSet::Training, i, options));
  for (int i = 0; i < test; ++i) s.held_out_yaml.push_back(encounterScenarioYaml(seed, ScenarioSet::HeldOut, i, options));
  if (const auto shared = sharedScenarios(s.training_yaml, s.held_out_yaml); !shared.empty())
    throw std::logic_error(fmt::format("held-out scenario {} repeats training scenario {}", shared[0].second, shared[0].first));
  for (int i = 0; i < train; ++i)
    s.training.push_back(loadScenarioFromString(s.training_yaml[static_cast<std::size_t>(i)], ".",
                                                fmt::format("tune-train-{}-{}", seed, i)));
  for (int i = 0; i < test; ++i)
    s.held_out.push_back(loadScenarioFromString(s.held_out_yaml[static_cast<std::size_t>(i)], ".",
                                                fmt::format("tune-heldout-{}-{}", seed, i)));
  return s;
}

TuneGenerator parseGenerator(const std::string& name) {
  if (name == "encounters") return TuneGenerator::Encounters;
  if (name == "crossings") return TuneGenerator::Crossings;
  throw InputError("", "--generator", "unknown generator '" + name + "' (encounters, crossings)");
}

const char* generatorName(TuneGenerator g) { return g == TuneGenerator::Encounters ? "encounters" : "crossings"; }

namespace {

/// The benchmark's seeds: held-out = the benchmark's own set, training and validation beside it.
std::uint64_t encounterSeed(std::uint64_t seed, ScenarioSet set) {
  switch (set) {
    case ScenarioSet::HeldOut: return seed;
    case ScenarioSet::Training: return seed + 1000;
    case ScenarioSet::Validation: return seed + 2000;
  }
  return seed;
}

std::string tuneScenarioYaml(std::uint64_t seed, ScenarioSet set, int index, const TuneSetOptions& o) {
  if (o.generator == TuneGenerator::Crossings) return encounterScenarioYaml(seed, set, index, o.crossings);
  const std::uint64_t set_seed = encounterSeed(seed, set);
  const auto i = static_cast<std::uint64_t>(index);
  std::string y = encounterYaml(randomEncounter(set_seed, i));
  // The benchmark's sensing seed of the same encounter (bench/encounters.cpp, sensingSeed).
  if (o.realistic_sensing) y += realisticSensingBlock(splitmix64(set_seed ^ splitmix64(i)));
  return y;
}

}  // namespace

EncounterSets makeTuneSets(std::uint64_t seed, int train, int validation, int test, const TuneSetOptions& o) {
  EncounterSets s;
  for (int i = 0; i < train; ++i) s.training_yaml.push_back(tuneScenarioYaml(seed, ScenarioSet::Training, i, o));
  for (int i = 0; i < validation; ++i) s.validation_yaml.push_back(tuneScenarioYaml(seed, ScenarioSet::Validation, i, o));
  for (int i = 0; i < test; ++i) s.held_out_yaml.push_back(tuneScenarioYaml(seed, ScenarioSet::HeldOut, i, o));
  const std::pair<const std::vector<std::string>*, const std::vector<std::string>*> pairs[] = {
      {&s.training_yaml, &s.held_out_yaml}, {&s.training_yaml, &s.validation_yaml}, {&s.validation_yaml, &s.held_out_yaml}};
  for (const auto& [a, b] : pairs)
    if (const auto shared = sharedScenarios(*a, *b); !shared.empty())
      throw std::logic_error(fmt::format("tune: two sets share a scenario ({} and {})", shared[0].first, shared[0].second));
  const auto load = [&](const std::vector<std::string>& yaml, std::vector<Scenario>& out, ScenarioSet set) {
    for (std::size_t i = 0; i < yaml.size(); ++i) {
      Scenario sc = loadScenarioFromString(yaml[i], ".", fmt::format("tune-{}-{}-{}", setName(set), seed, i));
      sc.vessel.model.enabled = o.model_3dof;  // as `bench --model` does, whatever the text says
      out.push_back(std::move(sc));
    }
  };
  load(s.training_yaml, s.training, ScenarioSet::Training);
  load(s.validation_yaml, s.validation, ScenarioSet::Validation);
  load(s.held_out_yaml, s.held_out, ScenarioSet::HeldOut);
  return s;
}

// ---------------------------------------------------------------- objective

namespace {

Scenario applied(const Scenario& s, const Assignment& a) {
  Scenario out = s;
  for (const auto& [name, value] : a) out = withParameter(out, "planner." + name, value);
  return out;
}

ScenarioOutcome runOne(const Scenario& base, const Assignment& a, const EvalOptions& o, std::size_t index) {
  const Scenario s = applied(base, a);
  SimOptions opt;
  opt.seed = splitmix64(o.seed * 0x100000001B3ull + index);
  opt.global_budget.iterations = o.iterations;
  // The judge reads its own parameters (judge_*), which tuning never touches (tuneParam refuses
  // them): every candidate is judged alike.
  const SimResult sim = simulate(s, o.planner, o.local, opt);
  ScenarioOutcome r;
  r.reached = sim.reached_goal;
  r.sailing_time = sim.reached_goal ? sim.sailing_time : SimParams::from(s.params).sim_time_limit;
  r.path_length = sim.path_length;
  r.collisions = sim.collisions;
  r.encounters = static_cast<int>(sim.encounters.size());
  for (const auto& e : sim.encounters) r.noncompliant += e.compliant ? 0 : 1;
  r.cost = r.sailing_time + o.weights.collision * r.collisions + o.weights.noncompliant * r.noncompliant +
           (r.reached ? 0.0 : o.weights.not_reached);
  return r;
}

}  // namespace

Evaluation evaluate(const std::vector<Scenario>& scenarios, const Assignment& assignment, const EvalOptions& o) {
  Evaluation ev;
  ev.outcomes.resize(scenarios.size());
  std::vector<std::exception_ptr> errors(scenarios.size());
  std::atomic<std::size_t> next{0};
  const auto worker = [&] {
    for (std::size_t i = next++; i < scenarios.size(); i = next++) {
      try {
        ev.outcomes[i] = runOne(scenarios[i], assignment, o, i);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  const std::size_t jobs = std::clamp<std::size_t>(static_cast<std::size_t>(std::max(1, o.jobs)), 1, std::max<std::size_t>(1, scenarios.size()));
  std::vector<std::thread> pool;
  for (std::size_t j = 1; j < jobs; ++j) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);  // the lowest index's, whatever the thread count
  // Combined in index order: the same sums for any `jobs`.
  double sum = 0, reached_time = 0;
  for (const ScenarioOutcome& r : ev.outcomes) {
    sum += r.cost;
    ev.reached += r.reached ? 1 : 0;
    ev.collisions += r.collisions;
    ev.noncompliant += r.noncompliant;
    ev.encounters += r.encounters;
    if (r.reached) reached_time += r.sailing_time;
  }
  ev.objective = scenarios.empty() ? 0.0 : sum / static_cast<double>(scenarios.size());
  ev.mean_time_reached = ev.reached ? reached_time / ev.reached : NAN;
  return ev;
}

// ---------------------------------------------------------------- optimiser

Algorithm parseAlgorithm(const std::string& name) {
  if (name == "neldermead") return Algorithm::NelderMead;
  if (name == "bobyqa") return Algorithm::Bobyqa;
  if (name == "cobyla") return Algorithm::Cobyla;
  if (name == "sbplx") return Algorithm::Sbplx;
  if (name == "crs2") return Algorithm::Crs2;
  if (name == "isres") return Algorithm::Isres;
  if (name == "esch") return Algorithm::Esch;
  throw InputError("", "--algorithm",
                   "unknown algorithm '" + name + "' (neldermead, bobyqa, cobyla, sbplx; global: crs2, isres, esch)");
}

const char* algorithmName(Algorithm a) {
  switch (a) {
    case Algorithm::NelderMead: return "neldermead";
    case Algorithm::Bobyqa: return "bobyqa";
    case Algorithm::Cobyla: return "cobyla";
    case Algorithm::Sbplx: return "sbplx";
    case Algorithm::Crs2: return "crs2";
    case Algorithm::Isres: return "isres";
    case Algorithm::Esch: return "esch";
  }
  return "?";
}

bool globalAlgorithm(Algorithm a) { return a == Algorithm::Crs2 || a == Algorithm::Isres || a == Algorithm::Esch; }

namespace {

struct SearchState {
  const std::function<double(const std::vector<double>&)>* f{nullptr};
  std::vector<double> lo, hi;
  nlopt_opt opt{nullptr};
  int budget{0};
  MinimiseResult result;
  std::exception_ptr error;
};

double nloptObjective(unsigned n, const double* u, double* grad, void* data) {
  (void)grad;  // derivative-free algorithms only
  auto& st = *static_cast<SearchState*>(data);
  if (st.error || static_cast<int>(st.result.history.size()) >= st.budget) {
    nlopt_force_stop(st.opt);
    return HUGE_VAL;
  }
  std::vector<double> x(n);
  for (unsigned i = 0; i < n; ++i) x[i] = st.lo[i] + std::clamp(u[i], 0.0, 1.0) * (st.hi[i] - st.lo[i]);
  double v = HUGE_VAL;
  try {
    v = (*st.f)(x);
  } catch (...) {
    st.error = std::current_exception();
    nlopt_force_stop(st.opt);
    return HUGE_VAL;
  }
  if (!std::isfinite(v)) v = HUGE_VAL;
  st.result.history.push_back(v);
  if (st.result.history.size() == 1 || v < st.result.f) {
    st.result.f = v;
    st.result.x = x;
  }
  return v;
}

}  // namespace

MinimiseResult minimise(const std::function<double(const std::vector<double>&)>& f, const std::vector<double>& x0,
                        const std::vector<double>& lo, const std::vector<double>& hi, int max_evaluations,
                        Algorithm algorithm, double step, std::uint64_t seed) {
  const std::size_t n = x0.size();
  if (n == 0 || lo.size() != n || hi.size() != n) throw std::invalid_argument("minimise: x0, lo, hi must have one size > 0");
  for (std::size_t i = 0; i < n; ++i)
    if (!(lo[i] < hi[i]) || !(x0[i] >= lo[i] && x0[i] <= hi[i]))
      throw std::invalid_argument(fmt::format("minimise: dimension {}: need lo < hi and x0 within", i));
  if (max_evaluations < 1) throw std::invalid_argument("minimise: max_evaluations < 1");
  nlopt_algorithm alg = NLOPT_LN_NELDERMEAD;
  switch (algorithm) {
    case Algorithm::NelderMead: alg = NLOPT_LN_NELDERMEAD; break;
    case Algorithm::Bobyqa: alg = n >= 2 ? NLOPT_LN_BOBYQA : NLOPT_LN_COBYLA; break;  // BOBYQA needs n >= 2
    case Algorithm::Cobyla: alg = NLOPT_LN_COBYLA; break;
    case Algorithm::Sbplx: alg = NLOPT_LN_SBPLX; break;
    case Algorithm::Crs2: alg = NLOPT_GN_CRS2_LM; break;
    case Algorithm::Isres: alg = NLOPT_GN_ISRES; break;
    case Algorithm::Esch: alg = NLOPT_GN_ESCH; break;
  }
  // The global algorithms draw from NLopt's one generator: seed it, for the same search every run.
  if (globalAlgorithm(algorithm)) nlopt_srand(static_cast<unsigned long>(seed));
  SearchState st;
  st.f = &f;
  st.lo = lo;
  st.hi = hi;
  st.budget = max_evaluations;
  st.opt = nlopt_create(alg, static_cast<unsigned>(n));
  if (!st.opt) throw std::runtime_error("nlopt_create failed");
  struct Guard {
    nlopt_opt o;
    ~Guard() { nlopt_destroy(o); }
  } guard{st.opt};
  const std::vector<double> zeros(n, 0.0), ones(n, 1.0), steps(n, step);
  std::vector<double> u(n);
  for (std::size_t i = 0; i < n; ++i) u[i] = (x0[i] - lo[i]) / (hi[i] - lo[i]);
  nlopt_set_lower_bounds(st.opt, zeros.data());
  nlopt_set_upper_bounds(st.opt, ones.data());
  nlopt_set_min_objective(st.opt, &nloptObjective, &st);
  nlopt_set_maxeval(st.opt, max_evaluations);
  nlopt_set_xtol_abs1(st.opt, 1e-7);  // converged in the unit box: stop before the budget
  nlopt_set_initial_step(st.opt, steps.data());
  if (globalAlgorithm(algorithm)) nlopt_set_population(st.opt, static_cast<unsigned>(2 * (n + 1)));
  double fmin = 0;
  const nlopt_result code = nlopt_optimize(st.opt, u.data(), &fmin);
  if (st.error) std::rethrow_exception(st.error);
  if (st.result.history.empty()) throw std::runtime_error(fmt::format("nlopt_optimize failed ({})", nlopt_result_to_string(code)));
  st.result.evaluations = static_cast<int>(st.result.history.size());
  st.result.stop_reason = code == NLOPT_FORCED_STOP ? "budget" : nlopt_result_to_string(code);
  return st.result;
}

// ---------------------------------------------------------------- tune

std::vector<std::string> defaultTuneParamNames() {
  return {"heading_weight", "dist_weight", "velocity_weight", "colregs_dcpa_safe",
          "colregs_tcpa_max", "colregs_range", "current_gain", "obstacle_gain"};
}

std::vector<std::string> defaultTuneParamNames(TuneGenerator generator) {
  std::vector<std::string> names = defaultTuneParamNames();
  if (generator == TuneGenerator::Encounters) names.resize(6);  // no current, no islands: not the gains
  return names;
}

std::string defaultTunePlanner(TuneGenerator generator) {
  return generator == TuneGenerator::Encounters ? "astar" : "coc-rrtstar";
}

TuneParam tuneParam(const std::string& name) {
  const ParamInfo* p = findParameter(name);
  if (!p) throw InputError("", "--params", "unknown planner parameter '" + name + "'");
  if (p->group == JudgeParams::group().name)
    throw InputError("", "--params", "'" + name + "' is the COLREGs judge's: tuning it would move the yardstick");
  // Documented boxes (docs/parameter-studies.md): a few times either side of Table 3's value,
  // inside the parameter's declared range.
  static const std::map<std::string, std::pair<double, double>> boxes = {
      {"heading_weight", {0.0, 0.5}},      {"dist_weight", {0.0, 1.5}},       {"velocity_weight", {0.0, 1.0}},
      {"colregs_dcpa_safe", {10.0, 100.0}}, {"colregs_tcpa_max", {15.0, 150.0}}, {"colregs_range", {60.0, 500.0}},
      {"current_gain", {0.0, 3.0}},        {"obstacle_gain", {0.0, 3.0}}};
  TuneParam t;
  t.name = name;
  t.start = p->default_value;
  if (auto it = boxes.find(name); it != boxes.end()) {
    t.lo = it->second.first;
    t.hi = it->second.second;
  } else if (t.start > 0.0) {
    t.lo = std::max(p->min, t.start / 4.0);
    t.hi = std::min(p->max, t.start * 4.0);
  } else {
    t.lo = std::max(p->min, 0.0);
    t.hi = std::min(p->max, 1.0);
  }
  if (!(t.lo < t.hi)) throw InputError("", "--params", "'" + name + "' has no room to tune");
  t.start = std::clamp(t.start, t.lo, t.hi);
  return t;
}

std::vector<TuneParam> parseTuneParams(const std::string& list) {
  std::vector<TuneParam> out;
  std::set<std::string> seen;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (item.empty()) continue;
    if (!seen.insert(item).second) throw InputError("", "--params", "'" + item + "' given twice");
    out.push_back(tuneParam(item));
  }
  if (out.empty()) throw InputError("", "--params", "no parameter names in '" + list + "'");
  return out;
}

namespace {

Assignment assignmentOf(const std::vector<TuneParam>& params, const std::vector<double>& x) {
  Assignment a;
  for (std::size_t i = 0; i < params.size(); ++i) {
    const ParamInfo* p = findParameter(params[i].name);
    a.emplace_back(params[i].name, p && p->integer() ? std::round(x[i]) : x[i]);
  }
  return a;
}

std::vector<double> valuesOf(const Assignment& a) {
  std::vector<double> v;
  for (const auto& kv : a) v.push_back(kv.second);
  return v;
}

}  // namespace

PairedGain pairedGain(const Evaluation& table3, const Evaluation& tuned, std::uint64_t seed, int resamples) {
  const std::size_t n = table3.outcomes.size();
  if (tuned.outcomes.size() != n) throw std::invalid_argument("pairedGain: the two evaluations cover different sets");
  PairedGain g;
  g.n = static_cast<int>(n);
  g.resamples = resamples;
  if (n == 0) return g;
  const auto means = [&](const auto& index) {
    double a = 0, b = 0;
    for (std::size_t k = 0; k < n; ++k) {
      a += table3.outcomes[index(k)].cost;
      b += tuned.outcomes[index(k)].cost;
    }
    return std::pair{a / static_cast<double>(n), b / static_cast<double>(n)};
  };
  std::tie(g.mean_default, g.mean_tuned) = means([](std::size_t k) { return k; });
  g.gain = g.mean_default - g.mean_tuned;
  g.relative = g.mean_default > 0 ? g.gain / g.mean_default : 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    g.better += tuned.outcomes[k].cost < table3.outcomes[k].cost ? 1 : 0;
    g.worse += tuned.outcomes[k].cost > table3.outcomes[k].cost ? 1 : 0;
  }
  // Percentile bootstrap over scenarios, both costs of a scenario drawn together (paired).
  Rng rng(seed);
  std::vector<std::size_t> draw(n);
  std::vector<double> gains, relatives;
  for (int r = 0; r < resamples; ++r) {
    for (auto& d : draw) d = static_cast<std::size_t>(rng.below(n));
    const auto [a, b] = means([&](std::size_t k) { return draw[k]; });
    gains.push_back(a - b);
    relatives.push_back(a > 0 ? (a - b) / a : 0.0);
  }
  const auto percentile = [&](std::vector<double>& v, double q) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
  };
  g.gain_lo = percentile(gains, 0.025);
  g.gain_hi = percentile(gains, 0.975);
  g.relative_lo = percentile(relatives, 0.025);
  g.relative_hi = percentile(relatives, 0.975);
  return g;
}

TuneResult runTune(const TuneOptions& o) {
  if (o.params.empty()) throw InputError("", "--params", "nothing to tune");
  if (o.train < 1 || o.test < 1) throw InputError("", "--train", "need at least one training and one held-out scenario");
  if (o.validation < 0) throw InputError("", "--validation", "must be >= 0");
  if (o.finalists < 1) throw InputError("", "--finalists", "must be >= 1");
  TuneResult r;
  r.params = o.params;
  TuneSetOptions set_options;
  set_options.generator = o.generator;
  set_options.crossings = o.gen;
  set_options.realistic_sensing = o.realistic_sensing;
  set_options.model_3dof = o.model_3dof;
  const EncounterSets sets = makeTuneSets(o.seed, o.train, o.validation, o.test, set_options);
  r.training_yaml = sets.training_yaml;
  r.held_out_yaml = sets.held_out_yaml;
  r.validation_yaml = sets.validation_yaml;
  std::vector<double> lo, hi;
  for (const TuneParam& p : o.params) {
    r.defaults.push_back(p.start);
    lo.push_back(p.lo);
    hi.push_back(p.hi);
  }
  // Training objective, cached by the (rounded) assignment: the optimiser may revisit a point.
  std::map<std::vector<double>, double> cache;
  int done = 0;
  double best = HUGE_VAL;
  const auto trainObjective = [&](const std::vector<double>& x) {
    const Assignment a = assignmentOf(o.params, x);
    const auto key = valuesOf(a);
    double f = 0;
    if (auto it = cache.find(key); it != cache.end()) {
      f = it->second;
    } else {
      f = evaluate(sets.training, a, o.eval).objective;
      cache.emplace(key, f);
    }
    best = std::min(best, f);
    ++done;
    if (o.progress) o.progress(done, o.evaluations, f, best);
    return f;
  };
  r.search = minimise(trainObjective, r.defaults, lo, hi, o.evaluations, o.algorithm, 0.25, o.seed);
  const Assignment def = assignmentOf(o.params, r.defaults);
  if (auto it = cache.find(valuesOf(def)); it != cache.end())
    r.train_default = it->second;
  else
    r.train_default = cache[valuesOf(def)] = evaluate(sets.training, def, o.eval).objective;
  r.tuned = valuesOf(assignmentOf(o.params, r.search.x));
  r.train_tuned = r.search.f;
  if (!sets.validation.empty()) {
    // The finalists: Table 3 and the best other candidates by training objective (ties by value:
    // deterministic), compared on the validation set. A finalist replaces Table 3 only when its
    // paired gain there is positive with 95 % confidence (the bootstrap interval's lower end
    // above 0), the largest such gain winning: a mean that noise alone could give does not count
    // (the first 100-scenario run returned a finalist 3.7 s better on validation, interval
    // [-7.9, +16.5] s, that was 6.7 s worse held out).
    std::vector<std::pair<double, std::vector<double>>> ranked;
    for (const auto& [values, f] : cache)
      if (values != valuesOf(def)) ranked.emplace_back(f, values);
    std::sort(ranked.begin(), ranked.end());
    r.finalists.push_back({valuesOf(def), r.train_default, 0.0});
    for (std::size_t k = 0; k < ranked.size() && static_cast<int>(r.finalists.size()) < o.finalists + 1; ++k)
      r.finalists.push_back({ranked[k].second, ranked[k].first, 0.0});
    std::size_t chosen = 0;
    double chosen_gain = 0.0;
    std::vector<Evaluation> evaluations;
    for (std::size_t k = 0; k < r.finalists.size(); ++k) {
      evaluations.push_back(evaluate(sets.validation, assignmentOf(o.params, r.finalists[k].values), o.eval));
      r.finalists[k].validation = evaluations.back().objective;
      if (k == 0) continue;
      const PairedGain g = pairedGain(evaluations.front(), evaluations.back(), splitmix64(o.seed ^ (0xA11 + k)));
      r.finalists[k].validation_gain_lo = g.gain_lo;
      if (g.gain_lo > 0.0 && g.gain > chosen_gain) chosen = k, chosen_gain = g.gain;
    }
    r.kept_default = chosen == 0;
    r.tuned = r.finalists[chosen].values;
    r.train_tuned = r.finalists[chosen].train;
    r.validation_default = evaluations.front();
    r.validation_tuned = evaluations[chosen];
  }
  // The reported result: both parameter sets on the held-out scenarios, never seen by the search.
  r.heldout_default = evaluate(sets.held_out, def, o.eval);
  r.heldout_tuned =
      r.tuned == valuesOf(def) ? r.heldout_default : evaluate(sets.held_out, assignmentOf(o.params, r.tuned), o.eval);
  r.heldout_gain = pairedGain(r.heldout_default, r.heldout_tuned, splitmix64(o.seed ^ 0xB007));
  return r;
}

std::string tunedYaml(const TuneResult& r) {
  std::string y = "# usvplan tune: paste this planner block into a scenario (docs/parameter-studies.md).\n";
  y += fmt::format("# held-out objective: Table 3 {:.2f} s, tuned {:.2f} s ({} held-out, {} training scenarios)\n",
                   r.heldout_default.objective, r.heldout_tuned.objective, r.held_out_yaml.size(), r.training_yaml.size());
  y += "planner:\n";
  for (std::size_t i = 0; i < r.params.size(); ++i)
    y += fmt::format("  {}: {}  # Table 3 / default: {:g}\n", r.params[i].name, r.tuned[i], r.defaults[i]);
  return y;
}

namespace {
std::string num(double x, const char* f = "{:.2f}") { return std::isfinite(x) ? fmt::format(fmt::runtime(f), x) : "—"; }
}  // namespace

std::string tuneReport(const TuneResult& r, const TuneOptions& o) {
  std::string s = "# usvplan tune report\n\n";
  s += fmt::format(
      "Seed {}, {} scenarios ({} sensing, {} model): {} training, {} validation and {} held-out, {} + {}, optimiser {} "
      "with a budget of {} evaluations ({} used, stop: {}), jobs {}.\n\n",
      o.seed, generatorName(o.generator), o.realistic_sensing ? "realistic" : "perfect", o.model_3dof ? "3-DOF" : "kinematic",
      o.train, o.validation, o.test, o.eval.planner, o.eval.local, algorithmName(o.algorithm), o.evaluations,
      r.search.evaluations, r.search.stop_reason, o.eval.jobs);
  s += fmt::format(
      "Objective per scenario: sailing time + {:g} s per collision + {:g} s per non-compliant encounter + {:g} s "
      "if the goal is not reached (its time then counts as the time limit); the objective is the mean over the set.\n\n",
      o.eval.weights.collision, o.eval.weights.noncompliant, o.eval.weights.not_reached);
  s += "| parameter | box | Table 3 / default | tuned |\n| --- | --- | --- | --- |\n";
  for (std::size_t i = 0; i < r.params.size(); ++i)
    s += fmt::format("| `{}` | [{:g}, {:g}] | {:g} | {:.4g} |\n", r.params[i].name, r.params[i].lo, r.params[i].hi,
                     r.defaults[i], r.tuned[i]);
  s += "\n| set | parameters | objective (s) | reached | collisions | non-compliant / encounters | mean time of reached (s) |\n";
  s += "| --- | --- | --- | --- | --- | --- | --- |\n";
  const auto row = [&](const char* set, const char* which, const Evaluation& e) {
    s += fmt::format("| {} | {} | {} | {}/{} | {} | {}/{} | {} |\n", set, which, num(e.objective), e.reached,
                     e.outcomes.size(), e.collisions, e.noncompliant, e.encounters, num(e.mean_time_reached));
  };
  if (!r.finalists.empty()) {
    row("validation", "Table 3", r.validation_default);
    row("validation", r.kept_default ? "tuned (= Table 3, kept)" : "tuned", r.validation_tuned);
  }
  row("held-out", "Table 3", r.heldout_default);
  row("held-out", "tuned", r.heldout_tuned);
  const PairedGain& g = r.heldout_gain;
  s += fmt::format(
      "\n**Held-out gain** (Table 3's mean cost minus the tuned one, per scenario, paired; 95 % percentile bootstrap over "
      "{} resamples of the {} scenarios): **{:+.2f} s** [{:+.2f}, {:+.2f}], **{:+.1f} %** [{:+.1f} %, {:+.1f} %]. Tuned costs "
      "less on {} scenarios and more on {}.\n",
      g.resamples, g.n, g.gain, g.gain_lo, g.gain_hi, 100 * g.relative, 100 * g.relative_lo, 100 * g.relative_hi, g.better,
      g.worse);
  if (!r.finalists.empty()) {
    s += "\nFinalists (Table 3 first), their training and validation objectives (s), and the lower end of the 95 % interval "
         "of their validation gain over Table 3 (> 0 is needed to replace it):\n\n| # | values | training | validation | gain, "
         "lower end |\n| --- | --- | --- | --- | --- |\n";
    for (std::size_t k = 0; k < r.finalists.size(); ++k) {
      std::string v;
      for (double x : r.finalists[k].values) v += fmt::format("{}{:.4g}", v.empty() ? "" : ", ", x);
      s += fmt::format("| {} | {} | {} | {} | {} |\n", k, v, num(r.finalists[k].train), num(r.finalists[k].validation),
                       k == 0 ? std::string("—") : fmt::format("{:+.2f}", r.finalists[k].validation_gain_lo));
    }
  }
  s += fmt::format("\nTraining objective (not the result): Table 3 {}, tuned {}.\n\n", num(r.train_default), num(r.train_tuned));
  s += "Held-out scenarios, cost per scenario (s):\n\n| # | Table 3 | tuned |\n| --- | --- | --- |\n";
  for (std::size_t i = 0; i < r.heldout_default.outcomes.size(); ++i) {
    const auto cell = [](const ScenarioOutcome& c) {
      return fmt::format("{:.2f}{}{}{}", c.cost, c.reached ? "" : " (not reached)",
                         c.collisions ? fmt::format(" ({} coll.)", c.collisions) : "",
                         c.noncompliant ? fmt::format(" ({} non-compl.)", c.noncompliant) : "");
    };
    s += fmt::format("| {} | {} | {} |\n", i, cell(r.heldout_default.outcomes[i]), cell(r.heldout_tuned.outcomes[i]));
  }
  s += "\nTraining objective of every evaluation, in order:\n\n";
  for (std::size_t i = 0; i < r.search.history.size(); ++i) s += fmt::format("{}{:.2f}", i ? ", " : "", r.search.history[i]);
  s += "\n";
  return s;
}

}  // namespace usvplan::study
