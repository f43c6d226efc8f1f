#include "usvplan/mission/allocation.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <map>
#include <memory>
#include <numeric>

#include <fmt/format.h>

#include "bounds.hpp"
#include "held_karp.hpp"
#include "local_search.hpp"
#include "path_matrix.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/core/rng.hpp"
#include "usvplan/core/timer.hpp"

namespace usvplan::mission {

using detail::CostMatrix;
using detail::kInf;

double FleetResult::gap() const { return detail::relativeGap(objectiveValue(), lower_bound); }

namespace {

void validateFleet(const FleetProblem& p, const FleetOptions& o) {
  if (p.vessels.empty()) throw InputError("", "vessels", "is empty; a fleet has at least one vessel");
  for (std::size_t v = 0; v < p.vessels.size(); ++v) {
    detail::validateProblem(p.vessels[v], fmt::format("vessels[{}].", v));
    if (p.vessels[v].targets() != p.vessels[0].targets())
      throw InputError("", fmt::format("vessels[{}].times", v),
                       fmt::format("has {} targets; vessels[0] has {} (the targets are shared)",
                                   p.vessels[v].targets(), p.vessels[0].targets()));
  }
  detail::validateBudget(o, kMaxFleetExactTargets);
  if (o.route_exact_limit < 0 || o.route_exact_limit > kMaxExactTargets)
    throw InputError("", "route_exact_limit",
                     fmt::format("is {}; it must be in [0, {}]", o.route_exact_limit, kMaxExactTargets));
}

/// The best order of exactly `targets` (sorted target ids) for a vessel, by Held–Karp.
std::vector<int> exactRoute(const CostMatrix& c, const std::vector<int>& targets) {
  const detail::HeldKarpTable table(detail::subPathMatrix(c, targets));
  std::vector<int> order = table.closedOrder((std::uint32_t{1} << targets.size()) - 1);
  for (int& t : order) t = targets[static_cast<std::size_t>(t - 1)];
  return order;
}

std::vector<int> targetsOf(std::uint32_t subset) {
  std::vector<int> out;
  for (std::uint32_t s = subset; s != 0; s &= s - 1) out.push_back(std::countr_zero(s) + 1);
  return out;
}

/// For every subset S: the min over submasks A of S of combine(prev[S \ A], here[A]), and the
/// A that achieves it (3^k pairs). With only_full, just S = all targets.
void combineStage(const std::vector<double>& prev, const std::vector<double>& here, bool use_max, bool only_full,
                  std::vector<double>& out, std::vector<std::uint32_t>& choice) {
  const auto subsets = static_cast<std::uint32_t>(prev.size());
  out.assign(subsets, kInf);
  choice.assign(subsets, 0);
  for (std::uint32_t s = only_full ? subsets - 1 : 0; s < subsets; ++s) {
    double best = kInf;
    std::uint32_t arg = 0;
    for (std::uint32_t a = s;; a = (a - 1) & s) {
      const double x = prev[s ^ a], y = here[a];
      const double v = use_max ? std::max(x, y) : x + y;
      if (v < best) {
        best = v;
        arg = a;
      }
      if (a == 0) break;
    }
    out[s] = best;
    choice[s] = arg;
  }
}

/// The DP over vessels; returns the value for all targets and fills subset[v].
double subsetDp(const std::vector<std::vector<double>>& best, bool use_max, std::vector<std::uint32_t>& subset) {
  const std::size_t m = best.size();
  const auto subsets = static_cast<std::uint32_t>(best[0].size());
  std::vector<std::vector<std::uint32_t>> choice(m);
  std::vector<double> f = best[0], next;
  choice[0].resize(subsets);
  std::iota(choice[0].begin(), choice[0].end(), 0u);
  for (std::size_t v = 1; v < m; ++v) {
    combineStage(f, best[v], use_max, v + 1 == m, next, choice[v]);
    f.swap(next);
  }
  subset.assign(m, 0);
  std::uint32_t s = subsets - 1;
  for (std::size_t v = m; v-- > 0;) {
    subset[v] = choice[v][s];
    s ^= subset[v];
  }
  return f[subsets - 1];
}

FleetResult exactAllocation(const std::vector<CostMatrix>& cs, FleetObjective objective, int k) {
  FleetResult r;
  r.method = SolveMethod::SubsetDp;
  std::vector<std::vector<double>> best;
  for (const CostMatrix& c : cs) best.push_back(detail::HeldKarpTable(c).closedCosts());
  std::vector<std::uint32_t> subset;
  double value = kInf;
  if (objective == FleetObjective::Makespan) {
    const double makespan = subsetDp(best, true, subset);
    if (makespan < kInf) {
      // Among the allocations with that makespan, the least total: a vessel may not take a
      // subset slower than the makespan.
      for (auto& b : best)
        for (double& x : b)
          if (x > makespan) x = kInf;
      subsetDp(best, false, subset);
    }
    value = makespan;
  } else {
    value = subsetDp(best, false, subset);
  }
  r.proven_optimal = true;
  if (!(value < kInf)) {
    r.status = SolveStatus::Infeasible;
    r.message = fmt::format("no allocation of the {} targets avoids an infeasible leg (subset DP, exact)", k);
    return r;
  }
  for (std::size_t v = 0; v < cs.size(); ++v) r.vessels.push_back({exactRoute(cs[v], targetsOf(subset[v])), 0.0});
  r.message = fmt::format("optimal allocation of {} targets to {} vessels (subset DP)", k, cs.size());
  return r;
}

// ---- Heuristic ---------------------------------------------------------------------------------

/// (objective, tie-break) compared lexicographically: makespan then total, or total alone.
struct Score {
  double primary = kInf, secondary = 0.0;
};

class FleetSearch {
 public:
  FleetSearch(const std::vector<CostMatrix>& penal, FleetObjective objective, const FleetOptions& o, int k)
      : c_(&penal), objective_(objective), o_(&o), k_(k), memo_(std::make_shared<RouteMemo>(penal.size())),
        routes_(penal.size()), time_(penal.size(), 0.0) {
    for (std::size_t v = 0; v < routes_.size(); ++v) {
      routes_[v] = {0, k + 1};
      time_[v] = (*c_)[v](0, k + 1);
    }
  }

  /// Regret-2 insertion: the target whose best vessel beats its second best by the most goes first.
  void construct() {
    std::vector<int> left(static_cast<std::size_t>(k_));
    std::iota(left.begin(), left.end(), 1);
    while (!left.empty()) {
      std::size_t pick = 0;
      std::size_t pick_vessel = 0;
      int pick_pos = 1;
      double pick_regret = -kInf, pick_score = kInf;
      for (std::size_t q = 0; q < left.size(); ++q) {
        double first = kInf, second = kInf;
        std::size_t vessel = 0;
        int pos = 1;
        for (std::size_t v = 0; v < routes_.size(); ++v) {
          const auto [added, where] = detail::cheapestInsertion((*c_)[v], routes_[v], left[q]);
          // Makespan: the vessel that finishes earliest with it; total: the cheapest addition.
          const double score = objective_ == FleetObjective::Makespan ? time_[v] + added : added;
          if (score < first) {
            second = first;
            first = score;
            vessel = v;
            pos = where;
          } else if (score < second) {
            second = score;
          }
        }
        const double regret = routes_.size() > 1 ? second - first : -first;
        if (regret > pick_regret || (regret == pick_regret && first < pick_score)) {
          pick_regret = regret;
          pick_score = first;
          pick = q;
          pick_vessel = vessel;
          pick_pos = pos;
        }
      }
      insert(pick_vessel, left[pick], pick_pos);
      left.erase(left.begin() + static_cast<std::ptrdiff_t>(pick));
    }
  }

  /// Intra-vessel search on every route, then relocate and swap moves until none gains.
  void improve() {
    for (std::size_t v = 0; v < routes_.size(); ++v) improveRoute(v);
    // Each move improves the score by more than rounding, so this ends; the cap is a guard.
    const long cap = 100L * (k_ + 1) * static_cast<long>(routes_.size());
    for (long moves = 0; moves < cap; ++moves)
      if (!relocate() && !swap()) break;
  }

  /// Moves 1..k/3 random targets to random other vessels, at their cheapest places.
  void kick(Rng& rng) {
    const std::size_t m = routes_.size();
    if (m < 2 || k_ < 1) return;
    const int count = 1 + static_cast<int>(rng.below(static_cast<std::uint64_t>(std::max(2, k_ / 3))));
    for (int q = 0; q < count; ++q) {
      const int t = 1 + static_cast<int>(rng.below(static_cast<std::uint64_t>(k_)));
      std::size_t from = 0;
      for (std::size_t v = 0; v < m; ++v)
        if (std::find(routes_[v].begin(), routes_[v].end(), t) != routes_[v].end()) from = v;
      std::size_t to = rng.below(m - 1);
      if (to >= from) ++to;
      erase(from, t);
      insert(to, t, detail::cheapestInsertion((*c_)[to], routes_[to], t).second);
    }
  }

  Score score() const { return scoreWith(kNone, 0.0, kNone, 0.0); }
  bool better(const Score& a, const Score& b) const {
    const double tol = 1e-12 * (std::abs(b.primary) + 1.0);
    if (a.primary < b.primary - tol) return true;
    if (a.primary > b.primary + tol) return false;
    return a.secondary < b.secondary - 1e-12 * (std::abs(b.secondary) + 1.0);
  }
  const std::vector<std::vector<int>>& routes() const { return routes_; }

 private:
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);

  /// The score with vessel a's time replaced by ta and b's by tb (kNone: unchanged).
  Score scoreWith(std::size_t a, double ta, std::size_t b, double tb) const {
    double worst = 0.0, sum = 0.0;
    for (std::size_t v = 0; v < time_.size(); ++v) {
      const double t = v == a ? ta : v == b ? tb : time_[v];
      worst = std::max(worst, t);
      sum += t;
    }
    return objective_ == FleetObjective::Makespan ? Score{worst, sum} : Score{sum, 0.0};
  }

  void insert(std::size_t v, int t, int pos) {
    routes_[v].insert(routes_[v].begin() + pos, t);
    time_[v] = detail::pathCost((*c_)[v], routes_[v]);
  }
  void erase(std::size_t v, int t) {
    routes_[v].erase(std::find(routes_[v].begin(), routes_[v].end(), t));
    time_[v] = detail::pathCost((*c_)[v], routes_[v]);
  }

  /// A short route's best order by Held–Karp, remembered per (vessel, target set): the moves
  /// below ask for the same sets again and again. Shared by copies of the search.
  struct ExactRoute {
    double cost = kInf;
    std::vector<int> path;
  };
  using RouteMemo = std::vector<std::map<std::vector<int>, ExactRoute>>;

  bool isShort(std::size_t size) const { return static_cast<int>(size) <= o_->route_exact_limit; }

  const ExactRoute& exact(std::size_t v, std::vector<int> targets) const {
    std::sort(targets.begin(), targets.end());
    auto& memo = (*memo_)[v];
    auto it = memo.find(targets);
    if (it == memo.end()) {
      ExactRoute e;
      e.path = detail::pathOfOrder(exactRoute((*c_)[v], targets), k_);
      e.cost = detail::pathCost((*c_)[v], e.path);
      it = memo.emplace(std::move(targets), std::move(e)).first;
    }
    return it->second;
  }

  /// The route's targets with `drop` left out (0: none) and `add` put in (0: none).
  std::vector<int> targetsWith(std::size_t v, int drop, int add) const {
    std::vector<int> t;
    for (std::size_t i = 1; i + 1 < routes_[v].size(); ++i)
      if (routes_[v][i] != drop) t.push_back(routes_[v][i]);
    if (add != 0) t.push_back(add);
    return t;
  }

  void improveRoute(std::size_t v) {
    auto& route = routes_[v];
    const std::size_t size = route.size() - 2;
    if (size >= 2 && isShort(size))
      route = exact(v, targetsWith(v, 0, 0)).path;
    else if (size >= 2)
      detail::improvePath((*c_)[v], route, size <= 150);
    time_[v] = detail::pathCost((*c_)[v], route);
  }

  /// Vessel v's time without target `drop` (0: none) and with `add` (0: none), and where to put
  /// `add`: exact for a short route (re-ordered), else by removal and cheapest insertion.
  std::pair<double, int> timeWith(std::size_t v, int drop, int add) const {
    const auto& route = routes_[v];
    const std::size_t size = route.size() - 2 - (drop != 0) + (add != 0);
    if (isShort(size)) return {exact(v, targetsWith(v, drop, add)).cost, -1};
    std::vector<int> r;
    r.reserve(route.size() + 1);
    for (const int x : route)
      if (drop == 0 || x != drop) r.push_back(x);  // 0 is also the start's node id
    if (add == 0) return {detail::pathCost((*c_)[v], r), -1};
    const auto [added, pos] = detail::cheapestInsertion((*c_)[v], r, add);
    return {detail::pathCost((*c_)[v], r) + added, pos};
  }

  /// One vessel's part of a move: vessel v loses `drop` and gains `add` (at `pos` of the route
  /// without `drop`); 0 for neither.
  struct Change {
    std::size_t v{0};
    int drop{0}, add{0}, pos{-1};
  };

  /// Applies a change.
  void change(const Change& c) {
    auto& route = routes_[c.v];
    if (c.drop != 0) route.erase(std::find(route.begin(), route.end(), c.drop));
    if (c.add != 0) route.insert(route.begin() + (c.pos > 0 ? c.pos : 1), c.add);
    improveRoute(c.v);
  }

  /// The relocation of one target to another vessel that improves the score most (best, not
  /// first, improvement: with infeasible legs the move that removes one must win over the
  /// moves that merely shorten a route around it).
  bool relocate() {
    Score best = score();
    Change out, in;  // the best move: a target leaves one route and joins another
    for (std::size_t a = 0; a < routes_.size(); ++a)
      for (std::size_t i = 1; i + 1 < routes_[a].size(); ++i) {
        const int t = routes_[a][i];
        const double ta = timeWith(a, t, 0).first;
        for (std::size_t b = 0; b < routes_.size(); ++b) {
          if (b == a) continue;
          const auto [tb, pos] = timeWith(b, 0, t);
          const Score s = scoreWith(a, ta, b, tb);
          if (!better(s, best)) continue;
          best = s;
          out = {a, t, 0, 0};
          in = {b, 0, t, pos};
        }
      }
    if (out.drop == 0) return false;
    change(out);
    change(in);
    return true;
  }

  /// The exchange of two targets between two vessels that improves the score most.
  bool swap() {
    Score best = score();
    Change first, second;  // the best swap: each vessel gives its target for the other's
    for (std::size_t a = 0; a < routes_.size(); ++a)
      for (std::size_t b = a + 1; b < routes_.size(); ++b)
        for (std::size_t i = 1; i + 1 < routes_[a].size(); ++i)
          for (std::size_t j = 1; j + 1 < routes_[b].size(); ++j) {
            const int t = routes_[a][i], u = routes_[b][j];
            const auto [ta, pos_u] = timeWith(a, t, u);
            const auto [tb, pos_t] = timeWith(b, u, t);
            const Score s = scoreWith(a, ta, b, tb);
            if (!better(s, best)) continue;
            best = s;
            first = {a, t, u, pos_u};
            second = {b, u, t, pos_t};
          }
    if (first.drop == 0) return false;
    change(first);
    change(second);
    return true;
  }

  const std::vector<CostMatrix>* c_;  // pointers, so that a search state can be copied and assigned
  FleetObjective objective_;
  const FleetOptions* o_;
  int k_;
  std::shared_ptr<RouteMemo> memo_;
  std::vector<std::vector<int>> routes_;  ///< per vessel: 0, targets..., k + 1
  std::vector<double> time_;              ///< per vessel: the penalized cost of its route
};

// ---- Lower bound -------------------------------------------------------------------------------

/// Shortest times between all points of one vessel's matrix (Floyd–Warshall): a leg's time
/// can only be undercut by a detour through other points, so these bound any visit.
std::vector<std::vector<double>> shortestTimes(const OrderProblem& p) {
  auto d = p.times;
  const std::size_t n = d.size();
  for (std::size_t i = 0; i < n; ++i) d[i][i] = 0.0;
  for (std::size_t via = 0; via < n; ++via)
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) d[i][j] = std::min(d[i][j], d[i][via] + d[via][j]);
  return d;
}

/// Least time to end the voyage from point i (shortest), by the end mode.
double shortestToEnd(const OrderProblem& p, const std::vector<std::vector<double>>& d, int i) {
  const auto I = static_cast<std::size_t>(i);
  switch (p.end) {
    case EndMode::Goal: return d[I][static_cast<std::size_t>(p.targets() + 1)];
    case EndMode::ReturnToStart: return d[I][0];
    case EndMode::FreeEnd: return 0.0;
  }
  return 0.0;
}

struct FleetBound {
  double value = 0.0;
  bool infeasible = false;
};

/// Lower bound on the total: the assignment relaxation and the Lagrangian arborescence bound on
/// the graph of every vessel's start, the targets and every vessel's end.
double totalLowerBound(const std::vector<CostMatrix>& cs, int k, double upper, int steps) {
  const int m = static_cast<int>(cs.size());
  const int end = k + 1;
  // Arborescence graph: root 0, starts 1..m, targets m+1..m+k, ends m+k+1..m+k+m.
  const int N = 2 * m + k + 1;
  const auto S = [&](int v) { return 1 + v; };
  const auto T = [&](int t) { return m + t; };
  const auto E = [&](int v) { return m + k + 1 + v; };
  CostMatrix w(N, kInf);
  for (int v = 0; v < m; ++v) {
    const CostMatrix& c = cs[static_cast<std::size_t>(v)];
    w(0, S(v)) = 0.0;
    w(S(v), E(v)) = c(0, end);
    for (int t = 1; t <= k; ++t) {
      w(S(v), T(t)) = c(0, t);
      w(T(t), E(v)) = c(t, end);
      for (int u = 1; u <= k; ++u) w(T(t), T(u)) = std::min(w(T(t), T(u)), c(t, u));
    }
  }
  // Assignment graph: the same without the root, every end closing onto every start.
  CostMatrix a(N - 1, kInf);
  for (int i = 1; i < N; ++i)
    for (int j = 1; j < N; ++j) a(i - 1, j - 1) = w(i, j);
  for (int x = 0; x < m; ++x)
    for (int v = 0; v < m; ++v) a(E(x) - 1, S(v) - 1) = 0.0;
  const double ap = detail::solveAssignment(a).value;
  if (!(ap < kInf)) return kInf;
  std::vector<int> out_degree(static_cast<std::size_t>(N), 1);
  out_degree[0] = -1;
  for (int v = 0; v < m; ++v) out_degree[static_cast<std::size_t>(E(v))] = 0;
  const double lag = detail::lagrangianArborescenceBound(w, 0, out_degree, upper, steps).value;
  return std::max(ap * (1.0 - detail::kSumSafety), lag);
}

/// A vessel's typical leg (s): the mean of its finite target -> target arcs (or of all its
/// finite arcs with fewer than two targets). It sets the weights of the makespan bound.
double typicalLeg(const CostMatrix& c) {
  const int n = c.size();
  double sum = 0.0;
  int count = 0;
  for (int pass = 0; pass < 2 && count == 0; ++pass)
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const bool inner = i >= 1 && j >= 1 && i <= n - 2 && j <= n - 2;
        if ((pass == 1 || inner) && i != j && c(i, j) < kInf) {
          sum += c(i, j);
          ++count;
        }
      }
  return count > 0 && sum > 0.0 ? sum / count : 1.0;
}

/// Lower bound on the makespan: for weights w >= 0 summing to 1, makespan >= sum_v w_v time_v,
/// whose minimum over allocations is bounded by the total bound on the matrices scaled by w.
/// Tried: equal weights (the total / m) and weights by speed (1 / typical leg, and its
/// square), so that a fast vessel's share counts as much as a slow one's; plus each vessel's
/// start -> end and each target's cheapest lone visit by shortest times.
FleetBound makespanLowerBound(const FleetProblem& p, const std::vector<CostMatrix>& cs,
                              const std::vector<double>& times, const FleetOptions& o) {
  const int k = p.vessels[0].targets();
  const std::size_t m = cs.size();
  double bound = 0.0;
  std::vector<double> leg(m);
  for (std::size_t v = 0; v < m; ++v) leg[v] = typicalLeg(cs[v]);
  for (const double power : {0.0, 1.0, 2.0}) {
    std::vector<double> w(m);
    double sum = 0.0;
    for (std::size_t v = 0; v < m; ++v) sum += w[v] = std::pow(leg[v], -power);
    std::vector<CostMatrix> scaled = cs;
    double upper = 0.0;
    for (std::size_t v = 0; v < m; ++v) {
      w[v] /= sum;
      for (int i = 0; i < scaled[v].size(); ++i)
        for (int j = 0; j < scaled[v].size(); ++j) scaled[v](i, j) *= w[v];
      upper += w[v] * times[v];
    }
    const double weighted = totalLowerBound(scaled, k, upper, o.lagrangian_steps);
    if (!(weighted < kInf)) return {kInf, true};
    bound = std::max(bound, weighted);
  }
  std::vector<double> lone(static_cast<std::size_t>(k) + 1, kInf);
  for (const OrderProblem& vessel : p.vessels) {
    const auto d = shortestTimes(vessel);
    bound = std::max(bound, shortestToEnd(vessel, d, 0));  // a vessel sails to its goal anyway
    for (int t = 1; t <= k; ++t) {
      const double dwell = vessel.dwell.empty() ? 0.0 : vessel.dwell[static_cast<std::size_t>(t - 1)];
      lone[static_cast<std::size_t>(t)] =
          std::min(lone[static_cast<std::size_t>(t)], d[0][static_cast<std::size_t>(t)] + dwell + shortestToEnd(vessel, d, t));
    }
  }
  for (int t = 1; t <= k; ++t) bound = std::max(bound, lone[static_cast<std::size_t>(t)]);
  if (!(bound < kInf)) return {kInf, true};  // some target no vessel can reach and leave
  return {bound, false};
}

/// The bound on the objective, given the vessels' times of a solution (+inf allowed).
FleetBound fleetLowerBound(const FleetProblem& p, const std::vector<CostMatrix>& cs, const std::vector<double>& times,
                           const FleetOptions& o) {
  if (p.objective == FleetObjective::Makespan) return makespanLowerBound(p, cs, times, o);
  double upper = 0.0;
  for (const double t : times) upper += t;
  const double total = totalLowerBound(cs, p.vessels[0].targets(), upper, o.lagrangian_steps);
  return {total, !(total < kInf)};
}

/// Vessel times of routes (legs + dwells from the problem itself; +inf for an infeasible leg).
std::vector<double> routeTimes(const FleetProblem& p, const std::vector<std::vector<int>>& routes) {
  std::vector<double> t;
  for (std::size_t v = 0; v < routes.size(); ++v)
    t.push_back(detail::evaluateRoute(p.vessels[v], std::vector<int>(routes[v].begin() + 1, routes[v].end() - 1)));
  return t;
}

FleetResult heuristicAllocation(const FleetProblem& p, const std::vector<CostMatrix>& cs, const FleetOptions& o,
                                FleetBound& bound) {
  const int k = p.vessels[0].targets();
  const int m = static_cast<int>(cs.size());
  FleetResult r;
  r.method = SolveMethod::FleetLocalSearch;
  std::vector<CostMatrix> penal;
  double penalty = 0.0;
  for (const CostMatrix& c : cs) penalty = std::max(penalty, detail::infeasiblePenalty(c, k + m));
  for (const CostMatrix& c : cs) penal.push_back(detail::penalized(c, penalty));
  FleetSearch best(penal, p.objective, o, k);
  best.construct();
  best.improve();
  // The bound first: the kicks stop once the search meets it.
  bound = fleetLowerBound(p, cs, routeTimes(p, best.routes()), o);
  const double stop_at = bound.value * (1.0 + detail::kRelTol);
  Rng rng(o.seed);
  for (int q = 0; q < o.kicks && best.score().primary > stop_at; ++q) {
    FleetSearch trial = best;
    trial.kick(rng);
    trial.improve();
    if (trial.better(trial.score(), best.score())) best = trial;
  }
  for (const auto& route : best.routes()) r.vessels.push_back({std::vector<int>(route.begin() + 1, route.end() - 1), 0.0});
  return r;
}

}  // namespace

FleetResult allocateTargets(const FleetProblem& problem, const FleetOptions& options) {
  validateFleet(problem, options);
  const Stopwatch clock;
  const int k = problem.vessels[0].targets();
  const int m = static_cast<int>(problem.vessels.size());
  std::vector<CostMatrix> cs;
  for (const OrderProblem& v : problem.vessels) cs.push_back(detail::pathMatrix(v));
  const bool exact = k <= std::max(1, options.exact_limit);
  FleetBound bound;
  FleetResult r = exact ? exactAllocation(cs, problem.objective, k) : heuristicAllocation(problem, cs, options, bound);
  r.objective = problem.objective;
  if (r.status == SolveStatus::Solved) {
    r.makespan = r.total = 0.0;
    for (std::size_t v = 0; v < r.vessels.size(); ++v) {
      r.vessels[v].time = detail::evaluateRoute(problem.vessels[v], r.vessels[v].order);
      r.makespan = std::max(r.makespan, r.vessels[v].time);
      r.total += r.vessels[v].time;
    }
  }
  if (exact) {
    r.lower_bound = r.status == SolveStatus::Solved ? r.objectiveValue() : kInf;
  } else {
    const FleetBound& b = bound;
    r.lower_bound = b.value;
    if (!(r.objectiveValue() < kInf)) {
      r.status = b.infeasible ? SolveStatus::Infeasible : SolveStatus::NoneFound;
      r.message = b.infeasible
                      ? fmt::format("no allocation of the {} targets avoids an infeasible leg (the bound is infinite)", k)
                      : fmt::format("local search found no allocation of the {} targets without an infeasible leg "
                                    "(the bound, {:.6g} s, does not prove there is none)", k, b.value);
    } else {
      r.lower_bound = std::min(r.lower_bound, r.objectiveValue());
      r.proven_optimal = r.objectiveValue() - r.lower_bound <= detail::kRelTol * r.objectiveValue();
      if (r.proven_optimal) r.lower_bound = r.objectiveValue();
      r.message = fmt::format("allocation of {} targets to {} vessels by local search, within {:.3g}% of optimal", k, m,
                              100.0 * r.gap());
    }
  }
  if (r.status != SolveStatus::Solved) {
    r.vessels.clear();
    r.makespan = r.total = kInf;
    r.proven_optimal = r.status == SolveStatus::Infeasible;
  }
  r.cpu_seconds = clock.cpu();
  return r;
}

}  // namespace usvplan::mission
