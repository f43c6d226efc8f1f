#pragma once
// Internal: the one form every mission solver works on. A vessel's problem becomes a path
// problem on n = k + 2 nodes: 0 = start, 1..k = targets, k + 1 = end, where
//   C(0, t)   = T[0][t] + dwell(t)          C(t, u) = T[t][u] + dwell(u)
//   C(t, end) = T[t][goal] | T[t][0] | 0    (Goal | ReturnToStart | FreeEnd)
//   C(0, end) = T[0][goal] | 0 | 0          (the voyage with no target)
// and every other arc (into the start, out of the end, a loop) is +inf. A dwell rides on the
// arc entering its target, so a voyage's time is the plain sum of its path's arcs.
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "usvplan/mission/order.hpp"

namespace usvplan::mission::detail {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Dense n x n matrix of doubles, row-major.
class CostMatrix {
 public:
  CostMatrix() = default;
  CostMatrix(int n, double fill) : n_(n), a_(static_cast<std::size_t>(n) * static_cast<std::size_t>(n), fill) {}
  int size() const { return n_; }
  double operator()(int i, int j) const { return a_[index(i, j)]; }
  double& operator()(int i, int j) { return a_[index(i, j)]; }

 private:
  std::size_t index(int i, int j) const {
    return static_cast<std::size_t>(i) * static_cast<std::size_t>(n_) + static_cast<std::size_t>(j);
  }
  int n_ = 0;
  std::vector<double> a_;
};

/// Throws InputError (keys prefixed by `key_prefix`, e.g. "vessels[1].") unless the matrix is
/// square of the size the end mode needs and free of NaN and negative entries, and the dwells
/// are finite and >= 0.
void validateProblem(const OrderProblem& p, const std::string& key_prefix = "");
/// The budget's own checks: exact_limit in [0, max_exact], kicks and lagrangian_steps >= 0.
void validateBudget(const SearchBudget& b, int max_exact);

/// The path form above (the problem must be valid).
CostMatrix pathMatrix(const OrderProblem& p);

/// A penalty for an infeasible arc larger than any solution of at most `arcs_per_solution`
/// finite arcs of `c` can cost, so that one infinite arc outweighs all of them.
double infeasiblePenalty(const CostMatrix& c, int arcs_per_solution);

/// A copy with +inf replaced by `penalty`: local search can then add and subtract costs (inf -
/// inf is NaN) and still prefers fewer infeasible arcs. A fleet uses one penalty for all
/// vessels, so that an infeasible arc weighs the same in every vessel.
CostMatrix penalized(const CostMatrix& c, double penalty);

/// Legs + dwells (s) of visiting exactly the targets of `order` (distinct, 1..k) and ending as
/// the end mode says; the start -> goal leg (or 0) for an empty order. No validation.
double evaluateRoute(const OrderProblem& p, const std::vector<int>& order);

/// The path matrix restricted to start, the targets of `order` (as nodes 1..size) and end.
CostMatrix subPathMatrix(const CostMatrix& c, const std::vector<int>& targets);

/// Sum of the arcs along `path` (node ids).
double pathCost(const CostMatrix& c, const std::vector<int>& path);

/// start, targets..., end as node ids of the path form.
std::vector<int> pathOfOrder(const std::vector<int>& order, int k);

/// Relative tolerance under which two costs are the same (rounding of sums in another order).
constexpr double kRelTol = 1e-9;

/// (cost - lb) / lb with the conventions of OrderResult::gap().
double relativeGap(double cost, double lb);

}  // namespace usvplan::mission::detail
