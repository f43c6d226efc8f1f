#include "usvplan/mission/order.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "bounds.hpp"
#include "held_karp.hpp"
#include "local_search.hpp"
#include "path_matrix.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/core/timer.hpp"

namespace usvplan::mission {

using detail::CostMatrix;
using detail::kInf;

const char* methodName(SolveMethod m) {
  switch (m) {
    case SolveMethod::HeldKarp: return "Held-Karp";
    case SolveMethod::LocalSearch: return "local search";
    case SolveMethod::SubsetDp: return "subset DP";
    case SolveMethod::FleetLocalSearch: return "fleet local search";
  }
  return "?";
}

const char* statusName(SolveStatus s) {
  switch (s) {
    case SolveStatus::Solved: return "solved";
    case SolveStatus::Infeasible: return "infeasible";
    case SolveStatus::NoneFound: return "none found";
  }
  return "?";
}

double OrderResult::gap() const { return detail::relativeGap(cost, lower_bound); }

namespace {

void validateOptions(const OrderOptions& o) {
  detail::validateBudget(o, kMaxExactTargets);
  if (o.three_opt_limit < 0)
    throw InputError("", "three_opt_limit", fmt::format("is {}; it must be >= 0", o.three_opt_limit));
}

void validateOrder(const std::vector<int>& order, int k) {
  if (static_cast<int>(order.size()) != k)
    throw InputError("", "order", fmt::format("has {} targets; the problem has {}", order.size(), k));
  std::vector<char> seen(static_cast<std::size_t>(k) + 1, 0);
  for (const int t : order) {
    if (t < 1 || t > k) throw InputError("", "order", fmt::format("has target {}; targets are 1..{}", t, k));
    if (seen[static_cast<std::size_t>(t)]++) throw InputError("", "order", fmt::format("visits target {} twice", t));
  }
}

/// The interior of a path (node ids = target ids).
std::vector<int> orderOfPath(const std::vector<int>& path) { return {path.begin() + 1, path.end() - 1}; }

/// start -> ... -> end when the assignment is one cycle through every node; empty otherwise.
std::vector<int> hamiltonianPathOfAssignment(const std::vector<int>& successor) {
  const int n = static_cast<int>(successor.size());
  std::vector<int> path{0};
  for (int x = successor[0]; x != 0 && static_cast<int>(path.size()) <= n; x = successor[static_cast<std::size_t>(x)])
    path.push_back(x);
  return static_cast<int>(path.size()) == n ? path : std::vector<int>{};
}

/// The path of an arborescence in which every node has one child but the end (none).
std::vector<int> pathOfArborescence(const std::vector<int>& parent) {
  const int n = static_cast<int>(parent.size());
  std::vector<int> child(static_cast<std::size_t>(n), -1);
  for (int v = 1; v < n; ++v) child[static_cast<std::size_t>(parent[static_cast<std::size_t>(v)])] = v;
  std::vector<int> path{0};
  while (static_cast<int>(path.size()) < n && child[static_cast<std::size_t>(path.back())] >= 0)
    path.push_back(child[static_cast<std::size_t>(path.back())]);
  return path;
}

OrderResult exactOrder(const CostMatrix& c) {
  const int k = c.size() - 2;
  OrderResult r;
  r.method = SolveMethod::HeldKarp;
  r.bound_method = "Held-Karp";
  const detail::HeldKarpTable table(c);
  const std::uint32_t all = (std::uint32_t{1} << k) - 1;
  r.order = table.closedOrder(all);
  r.cost = table.closedCost(all);
  r.lower_bound = r.cost;
  r.proven_optimal = true;
  if (!(r.cost < kInf)) {
    r.status = SolveStatus::Infeasible;
    r.message = fmt::format("no order of the {} targets avoids an infeasible leg (Held-Karp, exact)", k);
  } else {
    r.message = fmt::format("optimal order of {} targets (Held-Karp over {} subsets)", k, all + 1);
  }
  return r;
}

OrderResult heuristicOrder(const CostMatrix& c, const OrderOptions& o) {
  const int k = c.size() - 2;
  const int end = k + 1;
  OrderResult r;
  r.method = SolveMethod::LocalSearch;
  // A voyage through every target never sails start -> end, and forbidding that arc tightens
  // both bounds.
  CostMatrix relaxed = c;
  if (k >= 1) relaxed(0, end) = kInf;

  // Assignment bound on the cycle closed by a zero-cost arc end -> start: the start's only
  // predecessor is the end and the end's only successor the start, so a path through all the
  // targets is exactly an assignment that forms one cycle.
  CostMatrix cycle = relaxed;
  cycle(end, 0) = 0.0;
  const detail::AssignmentSolution ap = detail::solveAssignment(cycle);
  if (!(ap.value < kInf)) {
    r.status = SolveStatus::Infeasible;
    r.cost = r.lower_bound = kInf;
    r.proven_optimal = true;
    r.bound_method = "assignment";
    r.message = fmt::format("no order of the {} targets avoids an infeasible leg (the assignment bound is infinite)", k);
    return r;
  }
  const double ap_bound = ap.value * (1.0 - detail::kSumSafety);
  if (auto path = hamiltonianPathOfAssignment(ap.successor); !path.empty()) {
    r.order = orderOfPath(path);
    r.cost = detail::pathCost(c, path);
    r.lower_bound = ap_bound;
    r.bound_method = "assignment";
    return r;
  }

  const double penalty = detail::infeasiblePenalty(c, k + 1);
  const CostMatrix penal = detail::penalized(c, penalty);
  const bool three_opt = k <= o.three_opt_limit;
  // Three starts, each improved: on near-symmetric (geometric) matrices insertion does well, on
  // strongly asymmetric ones the patched assignment is within a few % of optimal (Karp 1979).
  std::vector<int> best = detail::patchedAssignmentPath(detail::penalized(cycle, penalty), ap.successor);
  double best_cost = detail::improvePath(penal, best, three_opt);
  for (std::vector<int> other : {detail::nearestNeighbourPath(penal), detail::cheapestInsertionPath(penal)})
    if (const double cost = detail::improvePath(penal, other, three_opt); cost < best_cost) {
      best_cost = cost;
      best.swap(other);
    }

  std::vector<int> out_degree(static_cast<std::size_t>(k) + 2, 1);
  out_degree[static_cast<std::size_t>(end)] = 0;
  const detail::LagrangianBound lag = detail::lagrangianArborescenceBound(
      relaxed, 0, out_degree, detail::pathCost(c, best), o.lagrangian_steps);
  r.lower_bound = std::max(ap_bound, lag.value);
  r.bound_method = lag.value > ap_bound ? "arborescence" : "assignment";
  if (lag.degrees_met) {
    r.order = orderOfPath(pathOfArborescence(lag.parent));
    r.cost = detail::pathCost(c, detail::pathOfOrder(r.order, k));
    return r;
  }
  const double stop_at = r.lower_bound * (1.0 + detail::kRelTol);
  detail::iteratedLocalSearch(penal, best, o.kicks, three_opt, o.seed, stop_at);
  r.order = orderOfPath(best);
  r.cost = detail::pathCost(c, best);
  return r;
}

/// Final figures: the cost from the problem itself, the bound never above it, the status.
void finish(OrderResult& r, const OrderProblem& p, int k) {
  if (r.status == SolveStatus::Infeasible) {
    r.order.clear();
    r.cost = r.lower_bound = kInf;
    return;
  }
  r.cost = evaluateOrder(p, r.order);
  if (!(r.cost < kInf)) {
    r.status = SolveStatus::NoneFound;
    r.message = fmt::format("local search found no order of the {} targets without an infeasible leg "
                            "(the bound, {:.6g} s, does not prove there is none)", k, r.lower_bound);
    r.order.clear();
    return;
  }
  r.lower_bound = std::min(r.lower_bound, r.cost);
  if (r.cost - r.lower_bound <= detail::kRelTol * r.cost) {
    r.proven_optimal = true;
    r.lower_bound = r.cost;
  }
  if (r.method == SolveMethod::LocalSearch)
    r.message = r.proven_optimal
                    ? fmt::format("order of {} targets by local search, proven optimal by the {} bound", k, r.bound_method)
                    : fmt::format("order of {} targets by local search, within {:.3g}% of optimal ({} bound)", k,
                                  100.0 * r.gap(), r.bound_method);
}

}  // namespace

OrderResult solveOrder(const OrderProblem& problem, const OrderOptions& options) {
  validateOptions(options);
  detail::validateProblem(problem);
  const Stopwatch clock;
  const int k = problem.targets();
  const CostMatrix c = detail::pathMatrix(problem);
  OrderResult r = k <= std::max(1, options.exact_limit) ? exactOrder(c) : heuristicOrder(c, options);
  finish(r, problem, k);
  r.cpu_seconds = clock.cpu();
  return r;
}

double evaluateOrder(const OrderProblem& problem, const std::vector<int>& order) {
  detail::validateProblem(problem);
  validateOrder(order, problem.targets());
  return detail::evaluateRoute(problem, order);
}

// ---- Time-dependent matrices -------------------------------------------------------------------

namespace {

int pointCount(const TimeDependentProblem& p) { return p.targets + (p.end == EndMode::Goal ? 2 : 1); }

void validateTimeDependent(const TimeDependentProblem& p) {
  if (p.targets < 0) throw InputError("", "targets", fmt::format("is {}; it must be >= 0", p.targets));
  if (!p.row) throw InputError("", "row", "is empty; it must give the sailing times from a point");
  if (!std::isfinite(p.t0)) throw InputError("", "t0", fmt::format("is {}; it must be finite", p.t0));
  OrderProblem shape;  // checks the dwells with the same rules as a static problem
  shape.end = p.end;
  shape.times.assign(static_cast<std::size_t>(pointCount(p)),
                     std::vector<double>(static_cast<std::size_t>(pointCount(p)), 0.0));
  shape.dwell = p.dwell;
  detail::validateProblem(shape);
}

/// row(from, depart), checked: the right length, no NaN, no negative time.
std::vector<double> checkedRow(const TimeDependentProblem& p, int from, double depart) {
  std::vector<double> r = p.row(from, depart);
  const int n = pointCount(p);
  const std::string key = fmt::format("row({}, {} s)", from, depart);
  if (static_cast<int>(r.size()) != n)
    throw InputError("", key, fmt::format("has {} entries; there are {} points", r.size(), n));
  for (int j = 0; j < n; ++j) {
    const double t = r[static_cast<std::size_t>(j)];
    if (std::isnan(t) || t < 0.0)
      throw InputError("", fmt::format("{}[{}]", key, j),
                       fmt::format("is {}; a sailing time is seconds >= 0, or +inf for an infeasible leg", t));
  }
  return r;
}

double dwellAt(const TimeDependentProblem& p, int point) {
  if (p.dwell.empty() || point < 1 || point > p.targets) return 0.0;
  return p.dwell[static_cast<std::size_t>(point - 1)];
}

/// The static problem whose row i is row(i, depart[i]) (the goal's row, never sailed: zeros).
OrderProblem matrixAt(const TimeDependentProblem& p, const std::vector<double>& depart) {
  OrderProblem s;
  s.end = p.end;
  s.dwell = p.dwell;
  const int n = pointCount(p);
  s.times.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    s.times[static_cast<std::size_t>(i)] = i <= p.targets ? checkedRow(p, i, depart[static_cast<std::size_t>(i)])
                                                          : std::vector<double>(static_cast<std::size_t>(n), 0.0);
  return s;
}

double retimedCost(const TimeDependentProblem& p, const std::vector<TimedLeg>& legs, std::size_t expected_legs) {
  if (legs.size() < expected_legs || (!legs.empty() && !(legs.back().arrive < kInf))) return kInf;
  double t = p.t0;
  for (const TimedLeg& l : legs) t = l.arrive + dwellAt(p, l.to);
  return t - p.t0;
}

std::size_t legCount(const TimeDependentProblem& p) {
  const auto k = static_cast<std::size_t>(p.targets);
  if (p.end == EndMode::Goal) return k + 1;
  if (p.end == EndMode::ReturnToStart) return k == 0 ? 0 : k + 1;
  return k;
}

}  // namespace

std::vector<TimedLeg> retimeOrder(const TimeDependentProblem& problem, const std::vector<int>& order) {
  validateTimeDependent(problem);
  validateOrder(order, problem.targets);
  std::vector<int> stops = order;
  if (problem.end == EndMode::Goal) stops.push_back(problem.targets + 1);
  if (problem.end == EndMode::ReturnToStart && !order.empty()) stops.push_back(0);
  std::vector<TimedLeg> legs;
  double t = problem.t0;
  int at = 0;
  for (const int to : stops) {
    TimedLeg leg;
    leg.from = at;
    leg.to = to;
    leg.depart = t;
    leg.duration = checkedRow(problem, at, t)[static_cast<std::size_t>(to)];
    leg.arrive = t + leg.duration;
    legs.push_back(leg);
    if (!(leg.arrive < kInf)) break;  // the clock stops: no later departure time exists
    t = leg.arrive + dwellAt(problem, to);
    at = to;
  }
  return legs;
}

TimeDependentResult solveTimeDependentOrder(const TimeDependentProblem& problem, const TimeDependentOptions& options) {
  validateTimeDependent(problem);
  if (options.max_iterations < 1)
    throw InputError("", "max_iterations", fmt::format("is {}; it must be >= 1", options.max_iterations));
  const Stopwatch clock;
  TimeDependentResult best;
  best.cost = kInf;
  best.static_cost = kInf;
  // Departure time of every point under the best schedule so far; t0 until one is known.
  std::vector<double> depart(static_cast<std::size_t>(pointCount(problem)), problem.t0);
  std::vector<std::vector<int>> seen;
  for (int it = 1; it <= options.max_iterations; ++it) {
    best.iterations = it;
    const OrderResult solved = solveOrder(matrixAt(problem, depart), options.order);
    if (solved.status != SolveStatus::Solved) {
      if (it == 1) {
        best.status = solved.status;
        best.message = "with the rows at t0: " + solved.message;
        best.cpu_seconds = clock.cpu();
        return best;
      }
      break;
    }
    if (std::find(seen.begin(), seen.end(), solved.order) != seen.end()) {
      // The best schedule did not change since this order was last re-timed, so the rows and
      // the solve would repeat too.
      best.converged = true;
      break;
    }
    seen.push_back(solved.order);
    std::vector<TimedLeg> legs = retimeOrder(problem, solved.order);
    const double cost = retimedCost(problem, legs, legCount(problem));
    if (it == 1) {
      best.static_order = solved.order;
      best.static_cost = cost;
    }
    if (it == 1 || cost < best.cost) {
      best.order = solved.order;
      best.cost = cost;
      best.legs = std::move(legs);
      for (const TimedLeg& l : best.legs)
        if (l.arrive < kInf && l.to >= 1 && l.to <= problem.targets)
          depart[static_cast<std::size_t>(l.to)] = l.arrive + dwellAt(problem, l.to);
    }
  }
  best.status = best.cost < kInf ? SolveStatus::Solved : SolveStatus::NoneFound;
  best.message = fmt::format("{} order after {} solve(s), {}: re-timed {:.6g} s (the t0 order re-timed: {:.6g} s)",
                             best.cost < kInf ? "best" : "no finite", best.iterations,
                             best.converged ? "an order repeated" : "iteration cap", best.cost, best.static_cost);
  best.cpu_seconds = clock.cpu();
  return best;
}

}  // namespace usvplan::mission
