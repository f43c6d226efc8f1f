#include "local_search.hpp"

#include <algorithm>
#include <cmath>

namespace usvplan::mission::detail {

namespace {

/// A move must gain more than this to count: rounding of a sum never makes a move.
double improvementTolerance(double cost) { return 1e-12 * (std::abs(cost) + 1.0); }

/// One pass of Or-opt (segments of 1-3 nodes moved, not reversed), applying every improving
/// move it meets; true when it made one.
bool orOptPass(const CostMatrix& c, std::vector<int>& p, double tol, double& cost) {
  const int n = static_cast<int>(p.size());
  const auto P = [&](int i) { return p[static_cast<std::size_t>(i)]; };
  bool improved = false;
  for (int len = 1; len <= 3; ++len)
    for (int i = 1; i + len - 1 <= n - 2; ++i) {
      const int a = P(i - 1), s = P(i), e = P(i + len - 1), b = P(i + len);
      const double removal = c(a, b) - c(a, s) - c(e, b);
      for (int j = 0; j <= n - 2; ++j) {
        if (j >= i - 1 && j <= i + len - 1) continue;  // the edges the segment leaves or spans
        const int x = P(j), y = P(j + 1);
        const double delta = removal + c(x, s) + c(e, y) - c(x, y);
        if (delta < -tol) {
          const auto first = p.begin() + i, last = p.begin() + i + len;
          if (j < i - 1)
            std::rotate(p.begin() + j + 1, first, last);
          else
            std::rotate(first, last, p.begin() + j + 1);
          cost += delta;
          improved = true;
          break;  // the path changed under (a, s, e, b): on to the next segment
        }
      }
    }
  return improved;
}

/// One pass of 2-opt (reverse p[i..j]); the reversed arcs are costed one by one.
bool twoOptPass(const CostMatrix& c, std::vector<int>& p, double tol, double& cost) {
  const int n = static_cast<int>(p.size());
  const auto P = [&](int i) { return p[static_cast<std::size_t>(i)]; };
  // fwd[t] = sum of c(p[s], p[s+1]) for s < t; bwd[t] the same arcs sailed the other way.
  std::vector<double> fwd(static_cast<std::size_t>(n), 0.0), bwd(static_cast<std::size_t>(n), 0.0);
  const auto prefixSums = [&] {
    for (int t = 1; t < n; ++t) {
      fwd[static_cast<std::size_t>(t)] = fwd[static_cast<std::size_t>(t - 1)] + c(P(t - 1), P(t));
      bwd[static_cast<std::size_t>(t)] = bwd[static_cast<std::size_t>(t - 1)] + c(P(t), P(t - 1));
    }
  };
  prefixSums();
  bool improved = false;
  for (int i = 1; i <= n - 3; ++i)
    for (int j = i + 1; j <= n - 2; ++j) {
      const int a = P(i - 1), s = P(i), e = P(j), b = P(j + 1);
      const double inner = (bwd[static_cast<std::size_t>(j)] - bwd[static_cast<std::size_t>(i)]) -
                           (fwd[static_cast<std::size_t>(j)] - fwd[static_cast<std::size_t>(i)]);
      const double delta = c(a, e) + c(s, b) - c(a, s) - c(e, b) + inner;
      if (delta < -tol) {
        std::reverse(p.begin() + i, p.begin() + j + 1);
        cost += delta;
        improved = true;
        prefixSums();
      }
    }
  return improved;
}

/// One pass of the exchange of adjacent segments p[i..j] and p[j+1..l] (no reversal).
bool segmentExchangePass(const CostMatrix& c, std::vector<int>& p, double tol, double& cost) {
  const int n = static_cast<int>(p.size());
  const auto P = [&](int i) { return p[static_cast<std::size_t>(i)]; };
  bool improved = false;
  for (int i = 1; i <= n - 3; ++i) {
    bool moved = false;
    const int a = P(i - 1), s1 = P(i);
    const double a_s1 = c(a, s1);
    for (int j = i; j <= n - 3 && !moved; ++j) {
      const int e1 = P(j), s2 = P(j + 1);
      const double kept = a_s1 + c(e1, s2);
      const double a_s2 = c(a, s2);
      for (int l = j + 1; l <= n - 2; ++l) {
        const int e2 = P(l), b = P(l + 1);
        const double delta = a_s2 + c(e2, s1) + c(e1, b) - kept - c(e2, b);
        if (delta < -tol) {
          std::rotate(p.begin() + i, p.begin() + j + 1, p.begin() + l + 1);
          cost += delta;
          improved = moved = true;
          break;
        }
      }
    }
  }
  return improved;
}

}  // namespace

std::vector<int> nearestNeighbourPath(const CostMatrix& c) {
  const int n = c.size();
  std::vector<char> used(static_cast<std::size_t>(n), 0);
  std::vector<int> path{0};
  for (int step = 1; step <= n - 2; ++step) {
    const int from = path.back();
    int next = -1;
    double best = kInf;
    for (int t = 1; t <= n - 2; ++t)
      if (!used[static_cast<std::size_t>(t)] && (next < 0 || c(from, t) < best)) {
        best = c(from, t);
        next = t;
      }
    used[static_cast<std::size_t>(next)] = 1;
    path.push_back(next);
  }
  path.push_back(n - 1);
  return path;
}

std::vector<int> patchedAssignmentPath(const CostMatrix& c, std::vector<int> succ) {
  const int n = c.size();
  std::vector<int> cycle(static_cast<std::size_t>(n));
  for (;;) {
    std::fill(cycle.begin(), cycle.end(), -1);
    int cycles = 0;
    for (int v = 0; v < n; ++v) {
      if (cycle[static_cast<std::size_t>(v)] >= 0) continue;
      for (int x = v; cycle[static_cast<std::size_t>(x)] < 0; x = succ[static_cast<std::size_t>(x)])
        cycle[static_cast<std::size_t>(x)] = cycles;
      ++cycles;
    }
    if (cycles <= 1) break;
    // The cheapest exchange of successors between two nodes of different cycles merges them.
    double best = kInf;
    int bu = -1, bv = -1;
    for (int u = 0; u < n; ++u)
      for (int v = u + 1; v < n; ++v) {
        if (cycle[static_cast<std::size_t>(u)] == cycle[static_cast<std::size_t>(v)]) continue;
        const int su = succ[static_cast<std::size_t>(u)], sv = succ[static_cast<std::size_t>(v)];
        const double delta = c(u, sv) + c(v, su) - c(u, su) - c(v, sv);
        if (bu < 0 || delta < best) {
          best = delta;
          bu = u;
          bv = v;
        }
      }
    std::swap(succ[static_cast<std::size_t>(bu)], succ[static_cast<std::size_t>(bv)]);
  }
  // One cycle through every node: cut it at the arc into node 0.
  std::vector<int> path{0};
  for (int x = succ[0]; x != 0; x = succ[static_cast<std::size_t>(x)]) path.push_back(x);
  if (path.back() != n - 1) {  // the cycle does not close through end -> start: rotate so it ends at n-1
    const auto at_end = std::find(path.begin(), path.end(), n - 1);
    std::vector<int> rotated{0};
    rotated.insert(rotated.end(), at_end + 1, path.end());
    rotated.insert(rotated.end(), path.begin() + 1, at_end + 1);
    path.swap(rotated);
  }
  return path;
}

std::pair<double, int> cheapestInsertion(const CostMatrix& c, const std::vector<int>& path, int node) {
  double best = kInf;
  int where = 1;
  for (std::size_t pos = 1; pos < path.size(); ++pos) {
    const int a = path[pos - 1], b = path[pos];
    const double added = c(a, node) + c(node, b) - c(a, b);
    if (added < best) {
      best = added;
      where = static_cast<int>(pos);
    }
  }
  return {best, where};
}

std::vector<int> cheapestInsertionPath(const CostMatrix& c) {
  const int n = c.size();
  std::vector<int> path{0, n - 1};
  std::vector<int> left;
  for (int t = 1; t <= n - 2; ++t) left.push_back(t);
  while (!left.empty()) {
    double best = kInf;
    std::size_t pick = 0;
    int where = 1;
    for (std::size_t q = 0; q < left.size(); ++q) {
      const auto [added, pos] = cheapestInsertion(c, path, left[q]);
      if (q == 0 || added < best) {
        best = added;
        pick = q;
        where = pos;
      }
    }
    path.insert(path.begin() + where, left[pick]);
    left.erase(left.begin() + static_cast<std::ptrdiff_t>(pick));
  }
  return path;
}

double improvePath(const CostMatrix& c, std::vector<int>& path, bool three_opt) {
  double cost = pathCost(c, path);
  if (path.size() <= 3) return cost;  // one interior node or none: nothing can move
  // Every pass that changes the path gains more than the tolerance, so the search ends; the cap
  // only guards against a tolerance that rounding defeats.
  const long cap = 1000L * static_cast<long>(path.size());
  for (long passes = 0; passes < cap; ++passes) {
    const double tol = improvementTolerance(cost);
    if (orOptPass(c, path, tol, cost) || twoOptPass(c, path, tol, cost)) continue;
    if (three_opt && segmentExchangePass(c, path, tol, cost)) continue;
    break;
  }
  return pathCost(c, path);
}

void doubleBridgeKick(std::vector<int>& path, Rng& rng) {
  const int interior = static_cast<int>(path.size()) - 2;
  if (interior < 2) return;
  // Three distinct cuts in 1..interior+1 (a cut at q is just before path[q]); the two segments
  // between them change places.
  int cut[3];
  for (;;) {
    for (int& x : cut) x = 1 + static_cast<int>(rng.below(static_cast<std::uint64_t>(interior + 1)));
    std::sort(cut, cut + 3);
    if (cut[0] < cut[1] && cut[1] < cut[2]) break;
  }
  std::rotate(path.begin() + cut[0], path.begin() + cut[1], path.begin() + cut[2]);
}

double iteratedLocalSearch(const CostMatrix& c, std::vector<int>& path, int kicks, bool three_opt,
                           std::uint64_t seed, double good_enough) {
  double best = improvePath(c, path, three_opt);
  if (path.size() <= 3) return best;
  Rng rng(seed);
  std::vector<int> trial;
  for (int r = 0; r < kicks && best > good_enough; ++r) {
    trial = path;
    doubleBridgeKick(trial, rng);
    const double cost = improvePath(c, trial, three_opt);
    if (cost < best - improvementTolerance(best)) {
      best = cost;
      path.swap(trial);
    }
  }
  return best;
}

}  // namespace usvplan::mission::detail
