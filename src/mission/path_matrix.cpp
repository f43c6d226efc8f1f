#include "path_matrix.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "usvplan/core/error.hpp"

namespace usvplan::mission {

int OrderProblem::targets() const {
  const int n = static_cast<int>(times.size());
  return std::max(0, end == EndMode::Goal ? n - 2 : n - 1);
}

namespace detail {

void validateBudget(const SearchBudget& b, int max_exact) {
  if (b.exact_limit < 0 || b.exact_limit > max_exact)
    throw InputError("", "exact_limit", fmt::format("is {}; it must be in [0, {}]", b.exact_limit, max_exact));
  if (b.kicks < 0) throw InputError("", "kicks", fmt::format("is {}; it must be >= 0", b.kicks));
  if (b.lagrangian_steps < 0)
    throw InputError("", "lagrangian_steps", fmt::format("is {}; it must be >= 0", b.lagrangian_steps));
}

void validateProblem(const OrderProblem& p, const std::string& key_prefix) {
  const std::string times_key = key_prefix + "times";
  const int n = static_cast<int>(p.times.size());
  const int needed = p.end == EndMode::Goal ? 2 : 1;
  if (n < needed)
    throw InputError("", times_key,
                     fmt::format("has {} points; it needs at least the start{}", n,
                                 p.end == EndMode::Goal ? " and the goal" : ""));
  for (int i = 0; i < n; ++i) {
    const auto& row = p.times[static_cast<std::size_t>(i)];
    if (static_cast<int>(row.size()) != n)
      throw InputError("", fmt::format("{}[{}]", times_key, i),
                       fmt::format("has {} entries; the matrix is {} x {}", row.size(), n, n));
    for (int j = 0; j < n; ++j) {
      const double t = row[static_cast<std::size_t>(j)];
      if (std::isnan(t))
        throw InputError("", fmt::format("{}[{}][{}]", times_key, i, j),
                         "is NaN; a sailing time is seconds >= 0, or +inf for an infeasible leg");
      if (t < 0.0)
        throw InputError("", fmt::format("{}[{}][{}]", times_key, i, j),
                         fmt::format("is negative ({} s); a sailing time is seconds >= 0", t));
    }
  }
  const int k = p.targets();
  if (!p.dwell.empty() && static_cast<int>(p.dwell.size()) != k)
    throw InputError("", key_prefix + "dwell",
                     fmt::format("has {} entries for {} targets (empty means no dwell)", p.dwell.size(), k));
  for (std::size_t t = 0; t < p.dwell.size(); ++t)
    if (!std::isfinite(p.dwell[t]) || p.dwell[t] < 0.0)
      throw InputError("", fmt::format("{}dwell[{}]", key_prefix, t),
                       fmt::format("is {}; a dwell is a finite number of seconds >= 0", p.dwell[t]));
}

CostMatrix pathMatrix(const OrderProblem& p) {
  const int k = p.targets();
  const int end = k + 1;
  const int goal = k + 1;  // the goal's index in p.times (EndMode::Goal only)
  const auto T = [&](int i, int j) { return p.times[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)]; };
  const auto dwell = [&](int t) { return p.dwell.empty() ? 0.0 : p.dwell[static_cast<std::size_t>(t - 1)]; };
  const auto toEnd = [&](int i) {
    switch (p.end) {
      case EndMode::Goal: return T(i, goal);
      case EndMode::ReturnToStart: return i == 0 ? 0.0 : T(i, 0);
      case EndMode::FreeEnd: return 0.0;
    }
    return kInf;
  };
  CostMatrix c(k + 2, kInf);
  for (int t = 1; t <= k; ++t) {
    c(0, t) = T(0, t) + dwell(t);
    for (int u = 1; u <= k; ++u)
      if (u != t) c(t, u) = T(t, u) + dwell(u);
    c(t, end) = toEnd(t);
  }
  c(0, end) = toEnd(0);
  return c;
}

double infeasiblePenalty(const CostMatrix& c, int arcs_per_solution) {
  double largest = 0.0;
  const int n = c.size();
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (std::isfinite(c(i, j))) largest = std::max(largest, c(i, j));
  return 2.0 * (largest + 1.0) * (arcs_per_solution + 1);
}

CostMatrix penalized(const CostMatrix& c, double penalty) {
  CostMatrix out = c;
  const int n = c.size();
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (!std::isfinite(out(i, j))) out(i, j) = penalty;
  return out;
}

double evaluateRoute(const OrderProblem& p, const std::vector<int>& order) {
  const int k = p.targets();
  const auto T = [&](int i, int j) { return p.times[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)]; };
  double legs = 0.0, dwell = 0.0;
  int at = 0;
  for (const int t : order) {
    legs += T(at, t);
    if (!p.dwell.empty()) dwell += p.dwell[static_cast<std::size_t>(t - 1)];
    at = t;
  }
  if (p.end == EndMode::Goal) legs += T(at, k + 1);
  if (p.end == EndMode::ReturnToStart && at != 0) legs += T(at, 0);
  return legs + dwell;
}

CostMatrix subPathMatrix(const CostMatrix& c, const std::vector<int>& targets) {
  std::vector<int> node{0};
  node.insert(node.end(), targets.begin(), targets.end());
  node.push_back(c.size() - 1);
  const int n = static_cast<int>(node.size());
  CostMatrix sub(n, kInf);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) sub(i, j) = c(node[static_cast<std::size_t>(i)], node[static_cast<std::size_t>(j)]);
  return sub;
}

double pathCost(const CostMatrix& c, const std::vector<int>& path) {
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) sum += c(path[i], path[i + 1]);
  return sum;
}

std::vector<int> pathOfOrder(const std::vector<int>& order, int k) {
  std::vector<int> path;
  path.reserve(order.size() + 2);
  path.push_back(0);
  path.insert(path.end(), order.begin(), order.end());
  path.push_back(k + 1);
  return path;
}

double relativeGap(double cost, double lb) {
  if (cost == lb) return 0.0;
  if (!(lb > 0.0)) return kInf;
  return (cost - lb) / lb;
}

}  // namespace detail
}  // namespace usvplan::mission
