// A mission as a voyage (voyage.hpp): the matrix, the order, the legs.
#include "usvplan/mission/voyage.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <mutex>
#include <thread>

#include "usvplan/core/error.hpp"
#include "usvplan/core/timer.hpp"
#include "usvplan/cost/sailing_time.hpp"
#include "usvplan/global/sailing_times.hpp"
#include "usvplan/mission/order.hpp"

namespace usvplan {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

mission::EndMode endMode(const MissionSpec& m) {
  if (m.end_at_last_target) return mission::EndMode::FreeEnd;
  return m.return_to_start ? mission::EndMode::ReturnToStart : mission::EndMode::Goal;
}

/// The row of departure point `from`: times to every point, leaving at `depart`.
std::vector<double> row(const Scenario& s, const std::vector<VoyagePoint>& points, std::size_t from, double depart,
                        const SailingTimeLattice& lattice) {
  std::vector<Vec2> to;
  for (const VoyagePoint& p : points) to.push_back(p.position);
  std::vector<double> r = sailingTimesFrom(s, points[from].position, depart, to, lattice);
  r[from] = 0.0;
  return r;
}

/// Every departure point's row at t0, the rows shared out over the cores: each row is its own
/// search, so the matrix is the same whatever the number of threads.
/// `cpu`: the CPU seconds of every thread, summed.
std::vector<std::vector<double>> matrixAt(const Scenario& s, const std::vector<VoyagePoint>& points, std::size_t departures,
                                          double t0, const SailingTimeLattice& lattice, double& cpu) {
  std::vector<std::vector<double>> m(points.size(), std::vector<double>(points.size(), kInfinity));
  for (std::size_t i = 0; i < points.size(); ++i) m[i][i] = 0.0;
  const std::size_t threads = std::clamp<std::size_t>(std::thread::hardware_concurrency(), 1, departures);
  std::vector<std::thread> pool;
  std::exception_ptr error;
  std::mutex error_lock;
  std::vector<double> worker_cpu(threads, 0.0);
  for (std::size_t w = 0; w < threads; ++w)
    pool.emplace_back([&, w] {
      const Stopwatch sw;
      try {
        for (std::size_t i = w; i < departures; i += threads) m[i] = row(s, points, i, t0, lattice);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_lock);
        if (!error) error = std::current_exception();
      }
      worker_cpu[w] = sw.cpu();
    });
  for (std::thread& t : pool) t.join();
  for (double c : worker_cpu) cpu += c;
  if (error) std::rethrow_exception(error);
  return m;
}

}  // namespace

std::vector<VoyagePoint> missionPoints(const Scenario& s) {
  if (!s.mission) throw InputError(s.file.string(), "mission", "the scenario has no mission");
  std::vector<VoyagePoint> points{{"start", s.start.position, 0.0, 0.0}};
  for (const MissionTarget& t : s.mission->targets) points.push_back({t.name, t.position, t.tolerance, t.dwell});
  if (!s.mission->return_to_start && !s.mission->end_at_last_target)
    points.push_back({"goal", s.goal.position, s.goal.tolerance, 0.0});
  return points;
}

std::vector<std::vector<double>> missionMatrix(const Scenario& s, double t0, double& cpu) {
  const std::vector<VoyagePoint> points = missionPoints(s);
  const MissionParams params = MissionParams::from(s.params);
  const SailingTimeLattice lattice{params.mission_matrix_resolution, params.mission_matrix_directions};
  return matrixAt(s, points, s.mission->targets.size() + 1, t0, lattice, cpu);
}

MissionOrder chooseMissionOrder(const Scenario& s, double t0) {
  const std::vector<VoyagePoint> points = missionPoints(s);
  const MissionSpec& spec = *s.mission;
  const std::size_t k = spec.targets.size();
  const MissionParams params = MissionParams::from(s.params);
  const SailingTimeLattice lattice{params.mission_matrix_resolution, params.mission_matrix_directions};
  std::vector<double> dwell;
  for (const MissionTarget& t : spec.targets) dwell.push_back(t.dwell);
  MissionOrder out;
  out.optimised = spec.optimise;

  if (!spec.optimise) {
    // The listed order: no matrix needed to choose it (its estimate is the plan's to give).
    for (std::size_t i = 0; i < k; ++i) out.order.push_back(i);
    out.method = "given";
    out.estimate = kNaN;
    out.lower_bound = kNaN;
    return out;
  }

  const std::size_t departures = k + 1;  // the start and every target; the goal's row is never used
  if (!s.current->timeVarying()) {
    out.matrix = matrixAt(s, points, departures, t0, lattice, out.matrix_cpu);
    mission::OrderProblem problem{out.matrix, dwell, endMode(spec)};
    const mission::OrderResult r = mission::solveOrder(problem);
    out.order_cpu = r.cpu_seconds;
    out.solves = 1;
    out.method = mission::methodName(r.method);
    out.proven_optimal = r.proven_optimal;
    out.lower_bound = r.lower_bound;
    out.estimate = r.status == mission::SolveStatus::Solved ? r.cost : kInfinity;
    for (int t : r.order) out.order.push_back(static_cast<std::size_t>(t - 1));
    if (r.status != mission::SolveStatus::Solved) out.method += ": " + r.message;
    return out;
  }

  // A time-varying current: a leg's time depends on when it departs. Solve on the rows at t0,
  // re-time the order with the clock, solve again on the rows at the departures it implies,
  // until an order repeats (mission/order.hpp, solveTimeDependentOrder).
  double row_cpu = 0.0;
  mission::TimeDependentProblem problem;
  problem.targets = static_cast<int>(k);
  problem.end = endMode(spec);
  problem.dwell = dwell;
  problem.t0 = t0;
  problem.row = [&](int from, double depart) {
    const Stopwatch sw;
    std::vector<double> r = row(s, points, static_cast<std::size_t>(from), depart, lattice);
    row_cpu += sw.cpu();
    return r;
  };
  mission::TimeDependentOptions options;
  options.max_iterations = params.mission_retime_iterations;
  const mission::TimeDependentResult r = mission::solveTimeDependentOrder(problem, options);
  out.matrix_cpu = row_cpu;
  out.order_cpu = std::max(0.0, r.cpu_seconds - row_cpu);
  out.solves = r.iterations;
  out.method = std::string("re-timed with the clock (") + (r.converged ? "converged" : "iteration cap") + ")";
  out.estimate = r.status == mission::SolveStatus::Solved ? r.cost : kInfinity;
  out.lower_bound = kNaN;  // no bound holds for the re-timed problem
  for (int t : r.order) out.order.push_back(static_cast<std::size_t>(t - 1));
  if (r.status != mission::SolveStatus::Solved) out.method += ": " + r.message;
  return out;
}

MissionPlan planMission(const Scenario& s, GlobalPlanner& planner, const PlanRequest& request, Rng& rng) {
  MissionPlan mp;
  mp.points = missionPoints(s);
  mp.order = chooseMissionOrder(s, request.t0);
  PlanResult& v = mp.voyage;
  v.planner = planner.name();
  v.compute_time = mp.order.matrix_cpu + mp.order.order_cpu;
  if (!std::isfinite(mp.order.estimate) && mp.order.optimised) {
    v.feasible = false;
    v.sailing_time = kInfinity;
    v.message = "no order of the mission's targets can be sailed: " + mp.order.method;
    return mp;
  }
  std::vector<std::size_t> sequence{0};
  for (std::size_t t : mp.order.order) sequence.push_back(t + 1);
  if (!s.mission->end_at_last_target) sequence.push_back(s.mission->return_to_start ? 0 : mp.points.size() - 1);

  Vec2 at = request.start;
  double clock = request.t0;
  v.feasible = true;
  v.sailing_time = 0.0;
  for (std::size_t i = 0; i + 1 < sequence.size(); ++i) {
    const VoyagePoint& to = mp.points[sequence[i + 1]];
    PlanRequest leg = request;
    leg.start = at;
    leg.goal = to.position;
    leg.goal_tolerance = sequence[i + 1] == 0 ? s.goal.tolerance : to.tolerance;
    leg.t0 = clock;
    leg.warm_start.clear();
    MissionLeg out{sequence[i], sequence[i + 1], planner.plan(leg, rng), clock, clock};
    v.compute_time += out.plan.compute_time;
    v.iterations += out.plan.iterations;
    v.tree_size += out.plan.tree_size;
    if (!out.plan.feasible || out.plan.path.empty()) {
      v.feasible = false;
      v.sailing_time = kInfinity;
      v.message = fmt::format("leg {} -> {}: {}", mp.points[out.from].name, to.name, out.plan.message);
      mp.legs.push_back(std::move(out));
      break;
    }
    out.arrive = clock + out.plan.sailing_time;
    v.sailing_time += out.plan.sailing_time;
    const auto& path = out.plan.path;
    v.path.insert(v.path.end(), path.begin() + (v.path.empty() ? 0 : 1), path.end());
    at = path.back();
    clock = out.arrive + to.dwell;
    mp.legs.push_back(std::move(out));
  }
  v.path_length = pathLength(v.path);
  mp.total_time = v.feasible ? mp.legs.back().arrive - request.t0 : kInfinity;
  // Ending at the last target, the voyage ends when its dwell does (as the order solver counts it).
  if (v.feasible && s.mission->end_at_last_target) mp.total_time += mp.points[mp.legs.back().to].dwell;
  return mp;
}

}  // namespace usvplan
