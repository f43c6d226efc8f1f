#pragma once
// The robustness runner (`usvplan robust`, docs/reliability.md): seeded random scenarios sent
// through every global planner and, for a subset, a simulation with every local planner, each
// result checked against invariants that do not trust the planner: the path joins start and
// goal, no leg enters an inflated outline, the reported length and time are eq. 4 / eq. 6 of the
// path, collisions match a recount from the trajectory, the JSON holds no NaN or infinity, an
// infeasible problem is reported infeasible with a message, and every run keeps to its budget.
//
// Scenario i of seed S is a pure function of (S, i): the same seed regenerates the same
// scenarios, and each scenario is YAML text that the loader reads, so a violation can be
// replayed with `usvplan plan FILE` / `usvplan simulate FILE`.
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "usvplan/global/planner.hpp"
#include "usvplan/scenario/scenario.hpp"
#include "usvplan/sim/simulator.hpp"

namespace usvplan::study {

/// What the generator meant a scenario to be.
enum class ScenarioIntent {
  Valid,        ///< loadable, start and goal placed in free water (the goal may still be walled in)
  Refused,      ///< deliberately malformed: the loader must refuse it with InputError
  Infeasible,   ///< loadable, but a uniform current stronger than the vessel flows from the goal
                ///< side: no leg with a component towards the goal can be sailed, so every
                ///< planner must answer feasible = false with a message
};
const char* intentName(ScenarioIntent intent);

struct GeneratedScenario {
  std::uint64_t seed{0}, index{0};
  ScenarioIntent intent{ScenarioIntent::Valid};
  std::string defect;  ///< for Refused / Infeasible: what was broken on purpose
  std::string yaml;    ///< format-1 scenario text
};

struct GeneratorOptions {
  double refused_share{0.08};     ///< share of deliberately malformed scenarios
  double infeasible_share{0.06};  ///< share of deliberately infeasible ones
  int max_islands{8};
  int max_eddies{3};
  int max_ships{3};
};

/// Scenario `index` of the run seeded `seed` (a pure function of both).
GeneratedScenario generateScenario(std::uint64_t seed, std::uint64_t index, const GeneratorOptions& options = {});

/// One broken invariant.
struct Violation {
  std::string kind;    ///< e.g. "leg-in-island", "length-mismatch" (docs/reliability.md lists them)
  std::string run;     ///< which run: "astar", "sim coc-rrtstar/dwa", "load"
  std::string detail;  ///< one line: what was expected and what was found
};

/// The invariants of a global plan, checked from the path alone (request: what was asked).
std::vector<Violation> checkPlan(const Scenario& scenario, const PlanRequest& request, const PlanResult& result,
                                 const std::string& run);
/// The invariants of a simulation: trajectory, arrival, distance sailed, collision recount.
std::vector<Violation> checkSimulation(const Scenario& scenario, const SimResult& result, const std::string& run);
/// Every number in `j` is finite (a NaN or infinity that reached the writer would print as
/// null where no null is documented; the writers' documented nulls are already null here).
std::vector<Violation> checkJsonFinite(const nlohmann::json& j, const std::string& run);

/// Collisions recounted from the trajectory alone: swept discs between consecutive samples
/// against every ship (its track at the samples' times) and every real island outline, one
/// event per contact as the simulator latches them.
int recountCollisions(const Scenario& scenario, const std::vector<TrajectorySample>& trajectory);

struct RobustOptions {
  std::uint64_t seed{1};
  std::uint64_t count{20};
  std::uint64_t first{0};                 ///< first scenario index (replay one: first = i, count = 1)
  std::vector<std::string> planners;      ///< empty: every global planner except reference
  std::vector<std::string> locals;        ///< empty: every local planner
  std::uint64_t reference_every{10};      ///< also run `reference` on every k-th scenario (0: never)
  std::uint64_t simulate_every{3};        ///< simulate every k-th valid scenario (0: never)
  std::uint64_t sampling_iterations{1500};///< iteration budget of the sampling planners
  std::uint64_t reference_expansions{400000};
  std::size_t max_nodes{200000};          ///< node budget of every planner
  double time_limit{5.0};                 ///< CPU s per plan: a safety net, not the usual stop
  double overrun_slack{2.0};              ///< a plan over time_limit * overrun_slack + 1 s is a violation
  GeneratorOptions generator;
  /// Called after each scenario with (done, total, violations so far).
  std::function<void(std::uint64_t, std::uint64_t, std::size_t)> progress;
};

struct ScenarioViolation {
  std::uint64_t index{0};
  ScenarioIntent intent{ScenarioIntent::Valid};
  std::string yaml;
  Violation violation;
};

struct RobustSummary {
  std::uint64_t scenarios{0};
  std::uint64_t refused{0};          ///< scenarios the loader refused (as intended)
  std::uint64_t plan_runs{0}, sim_runs{0};
  std::uint64_t feasible_plans{0}, infeasible_plans{0}, goals_reached{0};
  std::uint64_t time_limit_stops{0}; ///< plans stopped by the CPU safety net (results then machine-dependent)
  double cpu_seconds{0};
  std::map<std::string, std::uint64_t> by_kind;  ///< violations per kind
  std::map<std::string, double> cpu_by_run;      ///< CPU s per planner ("astar") / simulation ("sim dwa")
  std::vector<ScenarioViolation> violations;
  std::uint64_t runs() const { return plan_runs + sim_runs; }
};

/// Generates options.count scenarios and checks every run. Never throws for what a planner
/// does (an exception from a planner or the simulator is itself a violation "exception").
RobustSummary runRobustness(const RobustOptions& options);

/// One JSON Lines record of a violation (seed, index, intent, kind, run, detail, yaml).
nlohmann::json violationToJson(std::uint64_t seed, const ScenarioViolation& v);

}  // namespace usvplan::study
