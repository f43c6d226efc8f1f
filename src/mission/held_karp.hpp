#pragma once
// Internal: Held–Karp dynamic programming over subsets of targets (Held & Karp 1962) on a path
// matrix (path_matrix.hpp: node 0 = start, 1..k = targets, k + 1 = end).
//   best(S, j) = least cost of start -> every target of S -> j (j in S, the last one)
//   best(S, j) = min over i in S \ {j} of best(S \ {j}, i) + C(i, j);  best({j}, j) = C(0, j)
// O(2^k k^2) time and 2^k k (double + byte) memory. Subset S has bit t - 1 set for target t.
#include <cstdint>
#include <vector>

#include "path_matrix.hpp"

namespace usvplan::mission::detail {

class HeldKarpTable {
 public:
  /// Fills the table; the matrix's k must be <= kMaxExactTargets.
  explicit HeldKarpTable(const CostMatrix& c);

  int targets() const { return k_; }
  /// Least cost of start -> exactly the targets of S (any order) -> end; C(0, end) for S = 0.
  double closedCost(std::uint32_t subset) const;
  /// closedCost of every subset, indexed by the subset.
  std::vector<double> closedCosts() const;
  /// An order (targets 1..k) achieving closedCost(subset); empty when that is +inf.
  std::vector<int> closedOrder(std::uint32_t subset) const;

 private:
  /// closedCost with the last target of the best order (-1 for the empty subset).
  double closedCost(std::uint32_t subset, int* last) const;
  std::size_t at(std::uint32_t subset, int j) const {
    return static_cast<std::size_t>(subset) * static_cast<std::size_t>(k_) + static_cast<std::size_t>(j);
  }

  int k_ = 0;
  std::vector<double> to_end_;   ///< C(j + 1, end), j = 0..k-1
  double direct_ = kInf;         ///< C(0, end)
  std::vector<double> best_;     ///< best(S, j), target j + 1
  std::vector<std::uint8_t> parent_;  ///< the target before j (0-based), kFromStart for the start
  static constexpr std::uint8_t kFromStart = 255;
};

}  // namespace usvplan::mission::detail
