// The staged simulation loop (docs/simulation.md; simulator.hpp): global plan at t = 0,
// line-of-sight guidance on the global path, the local planner's (u, r) command every control
// step, the vessel model in the live current, swept collision tests, encounter metrics,
// replanning, and the COLREGs judge at the end.
#include "usvplan/sim/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <stdexcept>

#include "usvplan/core/error.hpp"
#include "usvplan/core/timer.hpp"
#include "usvplan/sim/collision.hpp"
#include "usvplan/sim/colregs_judge.hpp"
#include "usvplan/sim/encounter_metrics.hpp"
#include "usvplan/sim/guidance.hpp"
#include "usvplan/sim/sensing.hpp"

namespace usvplan {
namespace {

std::vector<ShipState> shipsAt(const ShipTraffic& ships, double t) {
  std::vector<ShipState> out;
  out.reserve(ships.size());
  for (const Ship& s : ships) out.push_back(s.at(t));
  return out;
}

}  // namespace

PlanRequest voyagePlanRequest(const Scenario& scenario) {
  PlanRequest r = PlanRequest::fromScenario(scenario);
  r.horizon = SimParams::from(scenario.params).sim_time_limit;
  return r;
}

class Simulation::Guidance : public LineOfSight {
 public:
  using LineOfSight::LineOfSight;
};

struct Simulation::Monitors {
  std::vector<ContactLatch> ship_latch, island_latch;
  EncounterTracker encounters;
  /// Both ships at every control step, for the COLREGs judge after the run (type, compliance).
  std::vector<std::vector<EncounterSample>> samples;

  Monitors(const Scenario& sc)
      : ship_latch(sc.ships.size()), island_latch(sc.islands.size()), encounters(sc.ships, sc.vessel.radius),
        samples(sc.ships.size()) {}
  void sample(double at, const VesselState& o, const std::vector<ShipState>& ships) {
    for (std::size_t i = 0; i < ships.size(); ++i)
      samples[i].push_back({at, o.position, o.heading, o.u, ships[i].position, ships[i].velocity});
  }
};

Simulation::Simulation(const Scenario& sc, GlobalPlanner& global, LocalPlanner& local, SimOptions options)
    : sc_(sc),
      global_(global),
      local_(local),
      options_(std::move(options)),
      params_(SimParams::from(sc.params)),
      judge_params_(JudgeParams::from(sc.params)),
      rng_(options_.seed) {
  if (!sc.fleet.empty())  // one Simulation sails one vessel: a fleet's are its vessels' (sim/fleet.hpp)
    throw InputError(sc.file.string(), "fleet", "a fleet is sailed by simulateFleet (usvplan simulate does so), one Simulation per vessel");
  checkLimits();
  if (sc.sensing) {
    sensed_ = std::make_unique<SensedTraffic>(sc, TrackerParams::from(sc.params));
    res_.sensing = sensed_->summary();
  }
  model_ = makeVesselModel(sc.vessel);
  res_.global_planner = global_.name();
  res_.local_planner = local_.name();
  res_.seed = options_.seed;
  res_.vessel_model = model_->name();

  // --- the global plan at t = 0 ---
  PlanRequest first = voyagePlanRequest(sc);
  first.budget = options_.global_budget;
  if (sc.mission && options_.global_path)
    throw InputError(sc.file.string(), "mission", "a given path cannot be sailed as a mission: plan it instead");
  if (options_.global_path) {
    res_.first_plan.planner = "given";
    res_.first_plan.path = *options_.global_path;
    res_.first_plan.feasible = true;
    finalizePlanResult(res_.first_plan, first);
    if (!res_.first_plan.feasible) res_.first_plan.message = "the given path is infeasible in this current";
  } else if (sc.mission) {
    const Stopwatch sw;
    mission_ = planMission(sc, global_, first, rng_);
    res_.global_compute_time += sw.cpu();
    res_.first_plan = mission_->voyage;
    // A mission's voyage takes longer than one leg: unless the scenario sets the limit, it is
    // three times the planned voyage, dwells included (and at least the default).
    if (!sc.params.find("sim_time_limit") && std::isfinite(mission_->total_time))
      params_.sim_time_limit = std::max(params_.sim_time_limit, 3.0 * mission_->total_time);
    checkLimits();
  } else {
    const Stopwatch sw;
    res_.first_plan = global_.plan(first, rng_);
    res_.global_compute_time += sw.cpu();
  }
  res_.compute_time = res_.global_compute_time;
  if (!res_.first_plan.feasible || res_.first_plan.path.empty()) {
    res_.message = "no feasible global plan: " + res_.first_plan.message;
    finished_ = true;  // nothing to sail, nothing to judge
    return;
  }
  planned_ = true;
  res_.global_paths.push_back(res_.first_plan.path);
  if (mission_) {
    MissionRun run;
    for (std::size_t t : mission_->order.order) run.order.push_back(mission_->points[t + 1].name);
    run.order_method = mission_->order.method;
    run.order_estimate = mission_->order.estimate;
    run.order_lower_bound = mission_->order.lower_bound;
    res_.mission = std::move(run);
    beginLeg(0.0);
  } else {
    guidance_ = std::make_unique<Guidance>(trackedPath(res_.first_plan.path, sc.goal.position), params_.lookahead);
  }

  // The voyage starts underway at service speed on the scenario's heading, as the planners'
  // time model (eq. 6) assumes.
  own_.position = sc.start.position;
  own_.heading = sc.start.heading;
  own_.u = sc.vessel.speed;

  dt_ = 1.0 / params_.control_rate;
  steps_ = static_cast<long>(std::ceil(params_.sim_time_limit / dt_ - 1e-9));
  live_current_ = sc.current->timeVarying();
  blocking_ = blockingOutlines(sc);
  monitors_ = std::make_unique<Monitors>(sc);
  res_.trajectory.push_back({0.0, own_.position.x, own_.position.y, own_.heading, own_.u, own_.r});
  ships_now_ = shipsAt(sc.ships, 0.0);
}

void Simulation::checkLimits() const {
  const SimParams& P = params_;
  const Scenario& sc = sc_;
  if (!(P.control_rate > 0.0 && std::isfinite(P.control_rate)))
    throw InputError(sc.file.string(), "planner.control_rate", "must be a finite number > 0");
  if (!(P.sim_time_limit >= 0.0 && std::isfinite(P.sim_time_limit)))
    throw InputError(sc.file.string(), "planner.sim_time_limit", "must be a finite number >= 0");
  const double n_steps = std::ceil(P.sim_time_limit * P.control_rate - 1e-9);
  if (n_steps > kMaxSimSteps)
    throw InputError(sc.file.string(), "planner.sim_time_limit",
                     fmt::format("{} s at control_rate {} Hz is {:.0f} control steps; at most {:.0f} are allowed",
                                 P.sim_time_limit, P.control_rate, n_steps, kMaxSimSteps));
  if (static_cast<double>(sc.ships.size()) * n_steps > kMaxShipSteps)
    throw InputError(sc.file.string(), "ships",
                     fmt::format("{} ships over {:.0f} control steps is {:.3g} ship-steps; at most {:.0f} are allowed "
                                 "(fewer ships, e.g. ais.max_ships, or a shorter planner.sim_time_limit)",
                                 sc.ships.size(), n_steps, static_cast<double>(sc.ships.size()) * n_steps, kMaxShipSteps));
  if (sc.sensing) {
    // The sensors' reports are generated as the run goes: bound them like the ship-steps.
    const double ais_rate = 1.0 / sc.sensing->ais.interval.value_or(2.0);  // auto: at most every 2 s
    const double radar_rate = sc.sensing->radar ? 1.0 / sc.sensing->radar->sweep : 0.0;
    const double reports = static_cast<double>(sc.ships.size()) * P.sim_time_limit * (ais_rate + radar_rate);
    if (reports > kMaxSensorReports)
      throw InputError(sc.file.string(), sc.sensing->radar && radar_rate > ais_rate ? "sensing.radar.sweep" : "sensing.ais.interval",
                       fmt::format("{} ships over {} s is {:.3g} sensor reports; at most {:.0f} are allowed (a longer "
                                   "interval or sweep, fewer ships, or a shorter planner.sim_time_limit)",
                                   sc.ships.size(), P.sim_time_limit, reports, kMaxSensorReports));
  }
}

Vec2 Simulation::objective() const {
  return mission_ ? mission_->points[mission_->legs[leg_].to].position : sc_.goal.position;
}

double Simulation::objectiveTolerance() const {
  if (!mission_) return sc_.goal.tolerance;
  const std::size_t to = mission_->legs[leg_].to;
  return to == 0 ? sc_.goal.tolerance : mission_->points[to].tolerance;  // back at the start: the goal's
}

void Simulation::beginLeg(double t) {
  const MissionLeg& leg = mission_->legs[leg_];
  guidance_ = std::make_unique<Guidance>(trackedPath(leg.plan.path, objective()), params_.lookahead);
  if (leg_ > 0) guidance_->update(own_.position);
  res_.mission->legs.push_back({mission_->points[leg.from].name, mission_->points[leg.to].name, t});
}

Simulation::~Simulation() = default;

bool Simulation::done() const { return !planned_ || finished_ || res_.reached_goal || k_ >= steps_; }

const std::vector<Vec2>& Simulation::route() const {
  static const std::vector<Vec2> none;
  return guidance_ ? guidance_->path() : none;
}

void Simulation::step() {
  if (done()) return;
  beginStep();
  endStep();
}

void Simulation::setShipStates(std::size_t first, const std::vector<ShipState>& states) {
  std::vector<ShipState>& target = in_step_ ? ships_next_ : ships_now_;
  if (first + states.size() > target.size())
    throw std::out_of_range(fmt::format("setShipStates: ships {}..{} of {}", first, first + states.size(), target.size()));
  std::copy(states.begin(), states.end(), target.begin() + static_cast<std::ptrdiff_t>(first));
}

void Simulation::beginStep() {
  if (done() || in_step_) return;
  const double t = static_cast<double>(k_) * dt_;
  time_ = t;
  if (options_.progress && static_cast<long>(t) != last_progress_) {
    last_progress_ = static_cast<long>(t);
    options_.progress(t, params_.sim_time_limit);
  }
  guidance_->update(own_.position);
  if (!dwell_until_) replan(t);
  sense(t);
  if (dwell_until_)
    decision_ = LocalDecision{};  // holding station at a target
  else
    decide(t);
  advance(t);
  in_step_ = true;
}

void Simulation::endStep() {
  if (!in_step_) return;
  in_step_ = false;
  const double t = static_cast<double>(k_) * dt_;
  monitorCollisions(t);
  checkArrival(t);
  own_ = next_;
  ships_now_ = ships_next_;
  ++k_;
  time_ = static_cast<double>(k_) * dt_;
  res_.trajectory.push_back({time_, own_.position.x, own_.position.y, own_.heading, own_.u, own_.r});
}

// --- replanning: on the live field every replan_period, or when the track ahead is blocked (at
// most once per replan_period; never from inside an inflated outline, where no planner can start)
void Simulation::replan(double t) {
  const SimParams& P = params_;
  const bool can_replan = t - last_replan_ >= P.replan_period - 1e-9 && sc_.placementProblem(own_.position).empty();
  const bool periodic = can_replan && live_current_ && t > 0.0;
  const bool blocked = can_replan && !periodic && trackAheadBlocked(blocking_, *guidance_, own_.position);
  if (!periodic && !blocked) return;
  PlanRequest again = voyagePlanRequest(sc_);
  again.start = own_.position;
  again.goal = objective();
  again.goal_tolerance = objectiveTolerance();
  again.t0 = t;
  again.budget = options_.global_budget;
  if (global_.traits().warm_starts) {
    // Refine the rest of the current route on the live field rather than start afresh: a
    // warm-started replan needs a fraction of the first plan's iterations
    // (docs/simulation.md, "Replanning", has the comparison).
    again.warm_start.push_back(own_.position);
    const std::vector<Vec2>& route = guidance_->path();
    again.warm_start.insert(again.warm_start.end(), route.begin() + static_cast<std::ptrdiff_t>(guidance_->nextVertex()),
                            route.end());
    if (P.replan_iterations > 0) {
      const auto n = static_cast<std::uint64_t>(P.replan_iterations);
      again.budget.iterations = std::min(n, options_.global_budget.iterations.value_or(n));
    }
  }
  const Stopwatch sw;
  PlanResult plan = global_.plan(again, rng_);
  res_.global_compute_time += sw.cpu();
  last_replan_ = t;
  const char* why = periodic ? "live current" : "track ahead blocked";
  if (plan.feasible && !plan.path.empty()) {
    res_.global_paths.push_back(plan.path);
    res_.replan_times.push_back(t);
    ++res_.replans;
    *guidance_ = Guidance(trackedPath(std::move(plan.path), objective()), P.lookahead);
    guidance_->update(own_.position);
    res_.events.push_back({t, fmt::format("replanned ({}): {:.1f} m, {:.2f} s to go", why, plan.path_length, plan.sailing_time)});
  } else {
    ++res_.failed_replans;  // keep the old path
    res_.events.push_back({t, fmt::format("replan ({}) failed, keeping the old path: {}", why, plan.message)});
  }
}

// --- sensing: what the local planner is told of the traffic and of itself (exactly). Without
// `sensing:` every ship's true state; with it, the tracks built from AIS and radar reports.
void Simulation::sense(double t) {
  context_ = LocalContext{};
  context_.scenario = &sc_;
  context_.model = model_.get();
  context_.t = t;
  context_.own = own_;
  if (sensed_) {
    const Stopwatch sw;
    sensed_->sense(t, own_.position, ships_now_, context_.ships, res_.events);
    sensing_compute_time_ += sw.cpu();
  } else {
    context_.ships.reserve(sc_.ships.size());
    for (std::size_t i = 0; i < sc_.ships.size(); ++i)
      context_.ships.push_back({sc_.ships[i].name, sc_.ships[i].radius, ships_now_[i].position, ships_now_[i].velocity});
  }
  context_.global_path = &guidance_->path();
  context_.path_index = guidance_->nextVertex();
  context_.lookahead = guidance_->aim(own_.position);
  context_.goal = objective();
  context_.goal_tolerance = objectiveTolerance();
  context_.dt = dt_;
}

// --- the local planner's command
void Simulation::decide(double t) {
  {
    const Stopwatch sw;
    decision_ = local_.decide(context_);
    res_.local_compute_time += sw.cpu();
  }
  // The local planner's note (encounters latched, constraints relaxed under Rule 2(b), dead
  // ends) into the event log whenever it changes: the log then says why the vessel turned.
  if (decision_.note != last_local_note_) {
    res_.events.push_back({t, "local: " + (decision_.note.empty() ? std::string("no encounter, no dead end") : decision_.note)});
    last_local_note_ = decision_.note;
  }
}

// --- the vessel in the live current, the ships along their tracks
void Simulation::advance(double t) {
  if (dwell_until_) {
    // Station held at a target, idealised: the vessel stays put, its bow into the current and
    // its speed through the water the current's (what holding station takes), so it leaves
    // under way, as a vessel that has been stemming the current does. Where the current is
    // stronger than the vessel, it stems at full speed and still stays put: the dwell is then
    // kept by the rules of the mission, not by the physics (docs/missions.md says so).
    const Vec2 c = sc_.current->at(own_.position, t);
    next_ = own_;
    next_.v = next_.r = 0.0;
    next_.u = std::min(c.norm(), sc_.vessel.speed);
    if (c.norm() > 1e-9) next_.heading = wrapAngle(c.angle() + kPi);
  } else {
    next_ = model_->step(own_, decision_.command, sc_.current->at(own_.position, t), dt_);
  }
  ships_next_ = shipsAt(sc_.ships, static_cast<double>(k_ + 1) * dt_);
}

// --- collisions, judged over the whole step; encounter metrics and the judge's samples
void Simulation::monitorCollisions(double t) {
  Monitors& m = *monitors_;
  for (std::size_t i = 0; i < sc_.ships.size(); ++i) {
    const auto c = discContact(own_.position, next_.position, ships_now_[i].position, ships_next_[i].position,
                               sc_.vessel.radius + sc_.ships[i].radius);
    if (m.ship_latch[i].update(c)) {
      const double f = c->enter;
      res_.collision_events.push_back({t + f * dt_, sc_.ships[i].name, true, own_.position + (next_.position - own_.position) * f});
      res_.events.push_back({t + f * dt_, "collision with " + sc_.ships[i].name});
    }
  }
  std::vector<std::optional<StepInterval>> touching(sc_.islands.size());
  for (const IslandContact& c : islandContacts(sc_.islands, own_.position, next_.position, sc_.vessel.radius))
    touching[static_cast<std::size_t>(c.island)] = c.when;
  for (std::size_t i = 0; i < m.island_latch.size(); ++i) {
    if (m.island_latch[i].update(touching[i])) {
      const double f = touching[i]->enter;
      res_.collision_events.push_back(
          {t + f * dt_, fmt::format("island[{}]", i), false, own_.position + (next_.position - own_.position) * f});
      res_.events.push_back({t + f * dt_, fmt::format("collision with island[{}]", i)});
    }
  }
  m.encounters.update(t, dt_, own_, next_, ships_now_, ships_next_);
  m.sample(t, own_, ships_now_);
}

// --- the goal (or a mission's next point): first entry into its tolerance disc during the step;
// at a target, station is held for its dwell, then the next leg begins
void Simulation::checkArrival(double t) {
  const double t1 = static_cast<double>(k_ + 1) * dt_;
  const double step_len = distance(own_.position, next_.position);
  if (dwell_until_) {
    res_.sailing_time = t1;
    dwell_total_ += dt_;
    if (t1 >= *dwell_until_ - 1e-9) {
      dwell_until_.reset();
      res_.events.push_back({t1, "left " + mission_->points[mission_->legs[leg_].to].name});
      ++leg_;
      beginLeg(t1);
    }
    return;
  }
  const Vec2 goal = objective();
  const auto arrival = discContact(own_.position, next_.position, goal, goal, objectiveTolerance());
  const double sailed = arrival ? step_len * arrival->enter : step_len;
  res_.path_length += sailed;
  if (mission_) res_.mission->legs.back().path_length += sailed;
  if (!arrival) {
    res_.sailing_time = t1;
    return;
  }
  const double at = t + arrival->enter * dt_;
  res_.sailing_time = at;
  if (!mission_ || leg_ + 1 == mission_->legs.size()) {
    res_.reached_goal = true;
    if (mission_) {
      MissionRunLeg& leg = res_.mission->legs.back();
      leg.arrival_time = at;
      leg.sailing_time = at - leg.departure_time;
      res_.mission->total_time = at;
      if (sc_.mission->end_at_last_target) ++res_.mission->targets_reached;  // a fleet vessel's end is a target
    }
    return;
  }
  MissionRunLeg& leg = res_.mission->legs.back();
  leg.arrival_time = at;
  leg.sailing_time = at - leg.departure_time;
  ++res_.mission->targets_reached;
  const VoyagePoint& target = mission_->points[mission_->legs[leg_].to];
  res_.events.push_back({at, fmt::format("arrived at {} (target {} of {})", target.name, res_.mission->targets_reached,
                                         mission_->order.order.size())});
  dwell_until_ = at + target.dwell;
  if (target.dwell <= 0.0) {  // no dwell: on to the next leg at once
    dwell_until_.reset();
    res_.events.push_back({at, "left " + target.name});
    ++leg_;
    beginLeg(at);
  }
}

// --- after the run: each encounter's COLREGs type and verdict (all ships together, so that a
// duty to one ship excuses stand-on course-keeping towards another). The CPA, its time and the
// side stay the tracker's: swept between steps, not sampled.
void Simulation::judge() {
  Monitors& m = *monitors_;
  m.sample(res_.sailing_time, own_, ships_now_);
  res_.encounters = m.encounters.records();
  std::vector<double> radii;
  for (const Ship& ship : sc_.ships) radii.push_back(ship.radius);
  const std::vector<ComplianceVerdict> verdicts = judgeEncounters(m.samples, sc_.vessel.radius, radii, judge_params_);
  for (EncounterRecord& r : res_.encounters) {
    for (std::size_t i = 0; i < sc_.ships.size() && i < verdicts.size(); ++i) {
      if (sc_.ships[i].name != r.ship) continue;
      r.type = verdicts[i].type;
      r.compliant = verdicts[i].compliant;
      r.reason = verdicts[i].reason;
      r.t_latched = verdicts[i].t_latched;
      r.t_released = verdicts[i].t_released;
      r.t_rule17b = verdicts[i].t_rule17b;
    }
  }
  res_.closest_ship_distance = m.encounters.closestGaps();
}

const SimResult& Simulation::finish() {
  if (finished_) return res_;
  finished_ = true;
  if (options_.progress) options_.progress(res_.sailing_time, params_.sim_time_limit);
  res_.collisions = static_cast<int>(res_.collision_events.size());
  if (sensed_) {
    res_.sensing = sensed_->summary();
    res_.sensing->compute_time = sensing_compute_time_;
  }
  judge();
  res_.compute_time = res_.global_compute_time + res_.local_compute_time;
  if (res_.reached_goal) res_.events.push_back({res_.sailing_time, "goal reached"});
  res_.message = res_.reached_goal ? fmt::format("goal reached at t = {:.2f} s", res_.sailing_time)
                                   : fmt::format("time limit {:.0f} s reached {:.1f} m from the {}",
                                                 params_.sim_time_limit, distance(own_.position, objective()),
                                                 mission_ ? mission_->points[mission_->legs[leg_].to].name : "goal");
  if (mission_) res_.sailing_time -= dwell_total_;  // the whole voyage, dwells excluded
  return res_;
}

SimResult Simulation::run() {
  while (!done()) step();
  return finish();
}

SimResult simulate(const Scenario& scenario, GlobalPlanner& global, LocalPlanner& local, const SimOptions& options) {
  Simulation sim(scenario, global, local, options);
  return sim.run();
}

SimResult simulate(const Scenario& scenario, const std::string& global_planner, const std::string& local_planner,
                   const SimOptions& options) {
  const auto global = makeGlobalPlanner(global_planner, scenario.params);
  const auto local = makeLocalPlanner(local_planner, scenario);
  return simulate(scenario, *global, *local, options);
}

}  // namespace usvplan
