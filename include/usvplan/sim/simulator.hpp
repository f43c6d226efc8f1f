#pragma once
// The simulator (docs/simulation.md): clock, own ship, traffic, live current, a global and a
// local planner, replanning, swept collision detection, metrics, the COLREGs judge and an event
// log. Replaces the paper's Unity simulation.
//
// A Simulation is a loop over named stages, one control cycle per step() (Gymnasium-style: it
// can be stepped from C++ and from Python):
//
//   replan -> sense -> decide -> advance -> monitor collisions -> check arrival
//
// and, once done(), judge (finish()). It takes planner objects: the caller builds them (by name
// through the registries at the edges: the CLI, the benchmarks, the Python module), or hands in
// its own, e.g. a researcher's local planner, which then runs through the same stages, metrics
// and judge as the paper's.
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "usvplan/core/rng.hpp"
#include "usvplan/global/planner.hpp"
#include "usvplan/local/planner.hpp"
#include "usvplan/mission/voyage.hpp"
#include "usvplan/scenario/scenario.hpp"
#include "usvplan/sim/judge_params.hpp"
#include "usvplan/sim/sim_params.hpp"
#include "usvplan/sim/sim_result.hpp"
#include "usvplan/vessel/model.hpp"

namespace usvplan {

struct SimOptions {
  std::uint64_t seed{1};
  PlanBudget global_budget;  ///< default: the planner's default
  /// When set, sail this path (start ... goal) instead of planning at t = 0: a saved plan, or a
  /// test's exact track. first_plan then reports planner "given" with its eq. 4/eq. 6 figures;
  /// replanning (if any) still uses the global planner.
  std::optional<std::vector<Vec2>> global_path;
  /// Called about once per simulated second with (t, sim_time_limit); for a progress line.
  /// Must not influence the run (it only sees the clock).
  std::function<void(double t, double t_limit)> progress;
};

/// Limits of one run (docs/reliability.md), refused with InputError before anything is
/// allocated: the trajectory holds one sample per control step (sim_time_limit x control_rate),
/// and the COLREGs judge keeps one sample per ship per step.
inline constexpr double kMaxSimSteps = 1.0e7;
inline constexpr double kMaxShipSteps = 1.0e7;
/// With `sensing:`, the sensor reports a run may schedule (ships x time over the AIS interval
/// and the radar sweep).
inline constexpr double kMaxSensorReports = 1.0e7;

/// The request a voyage of `scenario` makes of its global planner at t = 0: the scenario's
/// start, goal and tolerance, with the voyage's time limit as the planning horizon.
PlanRequest voyagePlanRequest(const Scenario& scenario);

class SensedTraffic;  // sim/sensing.hpp

class Simulation {
 public:
  /// Checks the run's limits (InputError) and plans at t = 0 (or takes options.global_path). A
  /// scenario with a mission plans its order and every leg (mission/voyage.hpp), sails them in
  /// turn, holds station for each target's dwell, and logs each arrival and departure.
  /// The planners must outlive the simulation; the local planner serves this run only (it may
  /// keep state between decisions).
  Simulation(const Scenario& scenario, GlobalPlanner& global, LocalPlanner& local, SimOptions options = {});
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// True once the goal is reached, the time limit is up, or the first plan failed.
  bool done() const;
  /// One control cycle through the stages. Does nothing once done(). Same as beginStep() then
  /// endStep().
  void step();
  /// The two halves of step(), for a caller stepping several simulations in lockstep that
  /// must hand each one the others' states between them (a fleet, sim/fleet.hpp):
  /// beginStep() runs replan, sense, decide and advance; endStep() monitors collisions, checks
  /// arrival and moves the clock on. beginStep() does nothing once done(), endStep() nothing
  /// without a step begun.
  void beginStep();
  void endStep();
  /// Fleet hook: overwrites the true states of the scenario's ships [first, first + n) with
  /// `states` (ships whose motion the caller computes: the other vessels of a fleet). Before
  /// beginStep() they are the states at time(), what the sense stage reports; between
  /// beginStep() and endStep(), the states at time() + dt, which the collision sweep, the
  /// encounter metrics and the next cycle use. Throws std::out_of_range past the last ship.
  void setShipStates(std::size_t first, const std::vector<ShipState>& states);
  /// The own state at the end of the step begun (between beginStep() and endStep()).
  const VesselState& nextOwn() const { return next_; }
  /// Steps until done(), then judges; the whole run's result.
  SimResult run();
  /// Judges the encounters and closes the figures (once; later calls return the same result).
  /// Stepping after finish() is not allowed.
  const SimResult& finish();

  // What a stepping caller (a Python loop, a test) may look at between steps.
  double time() const { return time_; }
  const VesselState& own() const { return own_; }
  const std::vector<ShipState>& ships() const { return ships_now_; }
  /// The context the local planner decided on in the last step (empty before the first). With
  /// `sensing:` its ships are the tracks' predictions, not the truth.
  const LocalContext& lastContext() const { return context_; }
  const LocalDecision& lastDecision() const { return decision_; }
  /// The result as it stands (trajectory, events, collisions so far; unjudged until finish()).
  const SimResult& partial() const { return res_; }
  const std::vector<Vec2>& route() const;

 private:
  class Guidance;  // line-of-sight guidance on the current route

  // The stages, in the order step() runs them.
  void replan(double t);
  void sense(double t);
  void decide(double t);
  void advance(double t);
  void monitorCollisions(double t);
  void checkArrival(double t);
  void judge();
  void checkLimits() const;
  /// Where the vessel is making for now: the goal, or the mission's next point.
  Vec2 objective() const;
  double objectiveTolerance() const;
  /// A mission's next leg: its route for the guidance and its record (after a departure).
  void beginLeg(double t);

  const Scenario& sc_;
  GlobalPlanner& global_;
  LocalPlanner& local_;
  SimOptions options_;
  SimParams params_;
  JudgeParams judge_params_;
  std::unique_ptr<VesselModel> model_;
  Rng rng_;
  SimResult res_;
  std::unique_ptr<Guidance> guidance_;
  ObstacleMap blocking_;
  bool live_current_{false};
  double dt_{0.1};
  long steps_{0}, k_{0};
  double time_{0};
  double last_replan_{0};
  long last_progress_{-1};
  bool planned_{false}, finished_{false};
  bool in_step_{false};  ///< between beginStep() and endStep()

  VesselState own_, next_;
  std::vector<ShipState> ships_now_, ships_next_;
  LocalContext context_;
  LocalDecision decision_;
  std::string last_local_note_;
  // A mission (absent: the voyage is one leg, start to goal).
  std::optional<MissionPlan> mission_;
  std::size_t leg_{0};                       ///< the leg being sailed (mission_->legs)
  std::optional<double> dwell_until_;        ///< s: holding station at a target until then
  double dwell_total_{0};                    ///< s spent holding station so far
  struct Monitors;  // collision latches, the encounter tracker, the judge's samples
  std::unique_ptr<Monitors> monitors_;
  std::unique_ptr<SensedTraffic> sensed_;  ///< with `sensing:` only
  double sensing_compute_time_{0};
};

/// Runs one simulation with the given planners to the end.
SimResult simulate(const Scenario& scenario, GlobalPlanner& global, LocalPlanner& local, const SimOptions& options = {});
/// The edges' shorthand: builds both planners by name (the registries; a local planner the
/// scenario defines counts) and runs the simulation. InputError for an unknown name.
SimResult simulate(const Scenario& scenario, const std::string& global_planner, const std::string& local_planner,
                   const SimOptions& options = {});

}  // namespace usvplan
