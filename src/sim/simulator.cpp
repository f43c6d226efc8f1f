// The simulation loop (docs/simulation.md): global plan at t = 0, line-of-sight guidance on
// the global path, the local planner's (u, r) command every control step, the vessel model in
// the live current, swept collision tests, encounter metrics, replanning.
#include "usvplan/sim/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

#include "usvplan/core/error.hpp"
#include "usvplan/core/timer.hpp"
#include "usvplan/local/colregs.hpp"
#include "usvplan/sim/collision.hpp"
#include "usvplan/sim/encounter_metrics.hpp"

namespace usvplan {
namespace {

/// Fills in each encounter's COLREGs type and verdict (local/colregs.hpp's judge, all ships
/// together so that a duty to one ship excuses stand-on course-keeping towards another). The
/// CPA, its time and the side stay the tracker's: swept between steps, not sampled.
void judgeCompliance(std::vector<EncounterRecord>& records, const std::vector<std::vector<EncounterSample>>& samples,
                     const Scenario& sc, const PlannerParams& judge) {
  std::vector<double> radii;
  for (const Ship& ship : sc.ships) radii.push_back(ship.radius);
  const std::vector<ComplianceVerdict> verdicts =
      judgeEncounters(samples, sc.vessel.radius, radii, colregsThresholds(judge));
  for (EncounterRecord& r : records) {
    for (std::size_t i = 0; i < sc.ships.size() && i < verdicts.size(); ++i) {
      if (sc.ships[i].name != r.ship) continue;
      r.type = verdicts[i].type;
      r.compliant = verdicts[i].compliant;
      r.reason = verdicts[i].reason;
    }
  }
}

/// Line-of-sight guidance on a polyline: tracks which leg the vessel is on (searching only a
/// few legs ahead, so a path that doubles back cannot capture it) and puts the aim point
/// `lookahead` metres of path ahead of the vessel's projection on that leg.
class LineOfSight {
 public:
  static constexpr std::size_t kSearchLegs = 3;

  LineOfSight(std::vector<Vec2> path, double lookahead) : path_(std::move(path)), lookahead_(lookahead) {}

  void update(Vec2 p) {
    if (path_.size() < 2) return;
    const std::size_t last_leg = path_.size() - 2;
    double best = std::numeric_limits<double>::infinity();
    std::size_t best_leg = leg_;
    for (std::size_t j = leg_; j <= std::min(leg_ + kSearchLegs, last_leg); ++j) {
      const double d = pointSegmentDistance(p, path_[j], path_[j + 1]);
      if (d < best) {
        best = d;
        best_leg = j;
      }
    }
    leg_ = best_leg;
  }

  /// Aim point: `lookahead` m of path beyond the projection of p on the current leg.
  Vec2 aim(Vec2 p) const {
    if (path_.size() < 2) return path_.empty() ? p : path_.front();
    const Vec2 a = path_[leg_], b = path_[leg_ + 1];
    const Vec2 ab = b - a;
    const double l2 = ab.squaredNorm();
    const double f = l2 > 0.0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 1.0;
    Vec2 from = a + ab * f;
    double left = lookahead_;
    for (std::size_t j = leg_ + 1; j < path_.size(); ++j) {
      const double d = distance(from, path_[j]);
      if (d >= left) return from + (path_[j] - from) * (left / d);
      left -= d;
      from = path_[j];
    }
    return path_.back();
  }

  /// Index of the next path vertex ahead of the vessel.
  std::size_t nextVertex() const { return std::min(leg_ + 1, path_.empty() ? 0 : path_.size() - 1); }
  const std::vector<Vec2>& path() const { return path_; }

 private:
  std::vector<Vec2> path_;
  double lookahead_;
  std::size_t leg_{0};
};

/// The outlines that "block" the track ahead: the islands scaled by half the eq. 2 margin,
/// 1 + (inflation - 1)/2. Planned paths may hug the inflated outline and line-of-sight guidance
/// cuts their corners by a metre or two, which alone would "block" them against the full
/// inflated outline and trigger a pointless replan; crossing the inner half of the margin is a
/// real departure from safe water.
ObstacleMap blockingOutlines(const Scenario& s) {
  return s.inflation > 1.0 ? s.islands.inflated(1.0 + 0.5 * (s.inflation - 1.0)) : s.islands;
}

/// The track the vessel is about to sail: from where it is to the next vertex, then the leg
/// after. Blocked when either crosses a blocking outline.
bool trackAheadBlocked(const ObstacleMap& blocking, const LineOfSight& los, Vec2 p) {
  const auto& path = los.path();
  const std::size_t k = los.nextVertex();
  if (k >= path.size()) return false;
  if (!blocking.segmentFree(p, path[k])) return true;
  return k + 1 < path.size() && !blocking.segmentFree(path[k], path[k + 1]);
}

/// The planned path, ending on the goal itself (planners stop within the tolerance; the last
/// leg this adds is at most that long, and the run ends on entering the tolerance anyway).
std::vector<Vec2> trackedPath(std::vector<Vec2> path, Vec2 goal) {
  if (path.empty() || distance(path.back(), goal) > 1e-9) path.push_back(goal);
  return path;
}

std::vector<ShipState> shipsAt(const ShipTraffic& ships, double t) {
  std::vector<ShipState> out;
  out.reserve(ships.size());
  for (const Ship& s : ships) out.push_back(s.at(t));
  return out;
}

}  // namespace

SimResult simulate(const SimRequest& request) {
  if (request.scenario == nullptr) throw InputError("", "scenario", "simulate() needs a scenario");
  const Scenario& sc = *request.scenario;
  const PlannerParams& P = sc.params;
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

  auto global = makeGlobalPlanner(request.global_planner, P);
  auto local = makeLocalPlanner(request.local_planner, P);
  auto model = makeVesselModel(sc.vessel);

  SimResult res;
  res.global_planner = request.global_planner;
  res.local_planner = request.local_planner;
  res.seed = request.seed;
  res.vessel_model = model->name();
  Rng rng(request.seed);

  // --- the global plan at t = 0 ---
  PlanRequest first = PlanRequest::fromScenario(sc);
  first.budget = request.global_budget;
  if (request.global_path) {
    res.first_plan.planner = "given";
    res.first_plan.path = *request.global_path;
    res.first_plan.feasible = true;
    finalizePlanResult(res.first_plan, first);
    if (!res.first_plan.feasible) res.first_plan.message = "the given path is infeasible in this current";
  } else {
    const Stopwatch sw;
    res.first_plan = global->plan(first, rng);
    res.global_compute_time += sw.cpu();
  }
  res.compute_time = res.global_compute_time;
  if (!res.first_plan.feasible || res.first_plan.path.empty()) {
    res.message = "no feasible global plan: " + res.first_plan.message;
    return res;
  }
  res.global_paths.push_back(res.first_plan.path);
  LineOfSight los(trackedPath(res.first_plan.path, sc.goal.position), P.lookahead);

  // The voyage starts underway at service speed on the scenario's heading, as the planners'
  // time model (eq. 6) assumes.
  VesselState own;
  own.position = sc.start.position;
  own.heading = sc.start.heading;
  own.u = sc.vessel.speed;

  const double dt = 1.0 / P.control_rate;
  const auto steps = static_cast<long>(std::ceil(P.sim_time_limit / dt - 1e-9));
  const bool live_current = sc.current->timeVarying();
  const ObstacleMap blocking = blockingOutlines(sc);
  double last_replan = 0.0;

  std::vector<ContactLatch> ship_latch(sc.ships.size()), island_latch(sc.islands.size());
  EncounterTracker encounters(sc.ships, sc.vessel.radius);
  // Both ships at every control step, for the COLREGs judge after the run (type, compliance).
  std::vector<std::vector<EncounterSample>> encounter_samples(sc.ships.size());
  const auto sampleEncounters = [&](double at, const VesselState& o, const std::vector<ShipState>& ships) {
    for (std::size_t i = 0; i < ships.size(); ++i)
      encounter_samples[i].push_back({at, o.position, o.heading, o.u, ships[i].position, ships[i].velocity});
  };
  res.trajectory.push_back({0.0, own.position.x, own.position.y, own.heading, own.u, own.r});
  std::vector<ShipState> ships_now = shipsAt(sc.ships, 0.0);
  long last_progress = -1;
  std::string last_local_note;

  for (long k = 0; k < steps; ++k) {
    const double t = static_cast<double>(k) * dt;
    if (request.progress && static_cast<long>(t) != last_progress) {
      last_progress = static_cast<long>(t);
      request.progress(t, P.sim_time_limit);
    }
    los.update(own.position);

    // --- replanning: on the live field every replan_period, or when the track ahead is blocked
    // (at most once per replan_period; never from inside an inflated outline, where no planner
    // can start) ---
    const bool can_replan = t - last_replan >= P.replan_period - 1e-9 && sc.placementProblem(own.position).empty();
    const bool periodic = can_replan && live_current && t > 0.0;
    const bool blocked = can_replan && !periodic && trackAheadBlocked(blocking, los, own.position);
    if (periodic || blocked) {
      PlanRequest again = PlanRequest::fromScenario(sc);
      again.start = own.position;
      again.t0 = t;
      again.budget = request.global_budget;
      if (global->warmStarts()) {
        // Refine the rest of the current route on the live field rather than start afresh: a
        // warm-started replan needs a fraction of the first plan's iterations
        // (docs/simulation.md, "Replanning", has the comparison).
        again.warm_start.push_back(own.position);
        const std::vector<Vec2>& route = los.path();
        again.warm_start.insert(again.warm_start.end(), route.begin() + static_cast<std::ptrdiff_t>(los.nextVertex()),
                                route.end());
        if (P.replan_iterations > 0) {
          const auto n = static_cast<std::uint64_t>(std::llround(P.replan_iterations));
          again.budget.iterations = std::min(n, request.global_budget.iterations.value_or(n));
        }
      }
      const Stopwatch sw;
      PlanResult plan = global->plan(again, rng);
      res.global_compute_time += sw.cpu();
      last_replan = t;
      if (plan.feasible && !plan.path.empty()) {
        res.global_paths.push_back(plan.path);
        res.replan_times.push_back(t);
        ++res.replans;
        los = LineOfSight(trackedPath(std::move(plan.path), sc.goal.position), P.lookahead);
        los.update(own.position);
        res.events.push_back(
            {t, fmt::format("replanned ({}): {:.1f} m, {:.2f} s to go",
                            periodic ? "live current" : "track ahead blocked", plan.path_length, plan.sailing_time)});
      } else {
        ++res.failed_replans;  // keep the old path
        res.events.push_back({t, fmt::format("replan ({}) failed, keeping the old path: {}",
                                             periodic ? "live current" : "track ahead blocked", plan.message)});
      }
    }

    // --- the local planner's command ---
    LocalContext ctx;
    ctx.scenario = &sc;
    ctx.model = model.get();
    ctx.t = t;
    ctx.own = own;
    ctx.ships.reserve(sc.ships.size());
    for (std::size_t i = 0; i < sc.ships.size(); ++i)
      ctx.ships.push_back({sc.ships[i].name, sc.ships[i].radius, ships_now[i].position, ships_now[i].velocity});
    ctx.global_path = &los.path();
    ctx.path_index = los.nextVertex();
    ctx.lookahead = los.aim(own.position);
    ctx.goal = sc.goal.position;
    ctx.dt = dt;
    LocalDecision decision;
    {
      const Stopwatch sw;
      decision = local->decide(ctx);
      res.local_compute_time += sw.cpu();
    }
    // The local planner's note (encounters latched, constraints relaxed under Rule 2(b), dead
    // ends) into the event log whenever it changes: the log then says why the vessel turned.
    if (decision.note != last_local_note) {
      res.events.push_back({t, "local: " + (decision.note.empty() ? std::string("no encounter, no dead end") : decision.note)});
      last_local_note = decision.note;
    }

    // --- the vessel in the live current ---
    const VesselState next = model->step(own, decision.command, sc.current->at(own.position, t), dt);
    const double t1 = static_cast<double>(k + 1) * dt;
    const std::vector<ShipState> ships_next = shipsAt(sc.ships, t1);

    // --- collisions, judged over the whole step ---
    for (std::size_t i = 0; i < sc.ships.size(); ++i) {
      const auto c = discContact(own.position, next.position, ships_now[i].position, ships_next[i].position,
                                 sc.vessel.radius + sc.ships[i].radius);
      if (ship_latch[i].update(c)) {
        const double f = c->enter;
        res.collision_events.push_back(
            {t + f * dt, sc.ships[i].name, true, own.position + (next.position - own.position) * f});
        res.events.push_back({t + f * dt, "collision with " + sc.ships[i].name});
      }
    }
    std::vector<std::optional<StepInterval>> touching(sc.islands.size());
    for (const IslandContact& c : islandContacts(sc.islands, own.position, next.position, sc.vessel.radius))
      touching[static_cast<std::size_t>(c.island)] = c.when;
    for (std::size_t i = 0; i < island_latch.size(); ++i) {
      if (island_latch[i].update(touching[i])) {
        const double f = touching[i]->enter;
        res.collision_events.push_back(
            {t + f * dt, fmt::format("island[{}]", i), false, own.position + (next.position - own.position) * f});
        res.events.push_back({t + f * dt, fmt::format("collision with island[{}]", i)});
      }
    }
    encounters.update(t, dt, own, next, ships_now, ships_next);
    sampleEncounters(t, own, ships_now);

    // --- the goal: first entry into the tolerance disc during the step ---
    const double step_len = distance(own.position, next.position);
    const auto arrival =
        discContact(own.position, next.position, sc.goal.position, sc.goal.position, sc.goal.tolerance);
    if (arrival) {
      res.path_length += step_len * arrival->enter;
      res.sailing_time = t + arrival->enter * dt;
      res.reached_goal = true;
    } else {
      res.path_length += step_len;
      res.sailing_time = t1;
    }
    own = next;
    ships_now = ships_next;
    res.trajectory.push_back({t1, own.position.x, own.position.y, own.heading, own.u, own.r});
    if (res.reached_goal) break;
  }
  sampleEncounters(res.sailing_time, own, ships_now);

  if (request.progress) request.progress(res.sailing_time, P.sim_time_limit);
  res.collisions = static_cast<int>(res.collision_events.size());
  res.encounters = encounters.records();
  judgeCompliance(res.encounters, encounter_samples, sc, request.judge_params ? *request.judge_params : sc.params);
  res.closest_ship_distance = encounters.closestGaps();
  res.compute_time = res.global_compute_time + res.local_compute_time;
  if (res.reached_goal) res.events.push_back({res.sailing_time, "goal reached"});
  res.message = res.reached_goal ? fmt::format("goal reached at t = {:.2f} s", res.sailing_time)
                                 : fmt::format("time limit {:.0f} s reached {:.1f} m from the goal", P.sim_time_limit,
                                               distance(own.position, sc.goal.position));
  return res;
}

}  // namespace usvplan
