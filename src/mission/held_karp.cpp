#include "held_karp.hpp"

#include <bit>

namespace usvplan::mission::detail {

HeldKarpTable::HeldKarpTable(const CostMatrix& c) : k_(c.size() - 2) {
  const int k = k_;
  const int end = k + 1;
  direct_ = c(0, end);
  to_end_.resize(static_cast<std::size_t>(k));
  // into[j * k + i] = C(i + 1, j + 1): the inner loop below reads one target's column.
  std::vector<double> into(static_cast<std::size_t>(k) * static_cast<std::size_t>(k), kInf);
  for (int j = 0; j < k; ++j) {
    to_end_[static_cast<std::size_t>(j)] = c(j + 1, end);
    for (int i = 0; i < k; ++i) into[static_cast<std::size_t>(j * k + i)] = c(i + 1, j + 1);
  }
  const std::uint32_t subsets = std::uint32_t{1} << k;
  best_.assign(static_cast<std::size_t>(subsets) * static_cast<std::size_t>(k), kInf);
  parent_.assign(best_.size(), kFromStart);
  for (int j = 0; j < k; ++j) best_[at(std::uint32_t{1} << j, j)] = c(0, j + 1);
  for (std::uint32_t s = 1; s < subsets; ++s) {
    if ((s & (s - 1)) == 0) continue;  // a single target: filled above
    for (std::uint32_t js = s; js != 0; js &= js - 1) {
      const int j = std::countr_zero(js);
      const std::uint32_t prev = s ^ (std::uint32_t{1} << j);
      const double* from = &best_[at(prev, 0)];
      const double* in = &into[static_cast<std::size_t>(j * k)];
      double best = kInf;
      std::uint8_t arg = kFromStart;
      for (std::uint32_t is = prev; is != 0; is &= is - 1) {
        const int i = std::countr_zero(is);
        const double v = from[i] + in[i];
        if (v < best) {
          best = v;
          arg = static_cast<std::uint8_t>(i);
        }
      }
      best_[at(s, j)] = best;
      parent_[at(s, j)] = arg;
    }
  }
}

double HeldKarpTable::closedCost(std::uint32_t subset, int* last) const {
  *last = -1;
  if (subset == 0) return direct_;
  double best = kInf;
  for (std::uint32_t js = subset; js != 0; js &= js - 1) {
    const int j = std::countr_zero(js);
    const double v = best_[at(subset, j)] + to_end_[static_cast<std::size_t>(j)];
    if (v < best) {
      best = v;
      *last = j;
    }
  }
  return best;
}

double HeldKarpTable::closedCost(std::uint32_t subset) const {
  int last = 0;
  return closedCost(subset, &last);
}

std::vector<double> HeldKarpTable::closedCosts() const {
  const std::uint32_t subsets = std::uint32_t{1} << k_;
  std::vector<double> out(subsets);
  for (std::uint32_t s = 0; s < subsets; ++s) out[s] = closedCost(s);
  return out;
}

std::vector<int> HeldKarpTable::closedOrder(std::uint32_t subset) const {
  int j = -1;
  if (!(closedCost(subset, &j) < kInf)) return {};
  std::vector<int> reversed;
  // Every state on a finite best path has a finite predecessor, so the parents lead back to
  // the start exactly when the subset runs out.
  while (subset != 0) {
    reversed.push_back(j + 1);
    const std::uint8_t p = parent_[at(subset, j)];
    subset ^= std::uint32_t{1} << j;
    j = p == kFromStart ? -1 : p;
  }
  return {reversed.rbegin(), reversed.rend()};
}

}  // namespace usvplan::mission::detail
