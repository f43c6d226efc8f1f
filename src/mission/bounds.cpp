#include "bounds.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace usvplan::mission::detail {

AssignmentSolution solveAssignment(const CostMatrix& a) {
  // Shortest augmenting paths with row potentials u and column potentials v, 1-based with a
  // dummy column 0 (the classic O(n^3) form). +inf entries stay +inf through `cur` and `minv`
  // because the potentials stay finite; a row that reaches no free column through finite arcs
  // proves there is no finite perfect assignment.
  const int n = a.size();
  AssignmentSolution out;
  if (n == 0) {
    out.value = 0.0;
    return out;
  }
  const auto N = static_cast<std::size_t>(n) + 1;
  std::vector<double> u(N, 0.0), v(N, 0.0), minv(N);
  std::vector<int> p(N, 0), way(N, 0);
  std::vector<char> used(N);
  for (int i = 1; i <= n; ++i) {
    p[0] = i;
    int j0 = 0;
    std::fill(minv.begin(), minv.end(), kInf);
    std::fill(used.begin(), used.end(), 0);
    do {
      used[static_cast<std::size_t>(j0)] = 1;
      const int i0 = p[static_cast<std::size_t>(j0)];
      double delta = kInf;
      int j1 = -1;
      for (int j = 1; j <= n; ++j) {
        const auto J = static_cast<std::size_t>(j);
        if (used[J]) continue;
        const double cur = a(i0 - 1, j - 1) - u[static_cast<std::size_t>(i0)] - v[J];
        if (cur < minv[J]) {
          minv[J] = cur;
          way[J] = j0;
        }
        if (minv[J] < delta) {
          delta = minv[J];
          j1 = j;
        }
      }
      if (j1 < 0) return out;  // value stays +inf
      for (std::size_t j = 0; j < N; ++j) {
        if (used[j]) {
          u[static_cast<std::size_t>(p[j])] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[static_cast<std::size_t>(j0)] != 0);
    do {
      const int j1 = way[static_cast<std::size_t>(j0)];
      p[static_cast<std::size_t>(j0)] = p[static_cast<std::size_t>(j1)];
      j0 = j1;
    } while (j0 != 0);
  }
  out.successor.assign(static_cast<std::size_t>(n), -1);
  for (int j = 1; j <= n; ++j) out.successor[static_cast<std::size_t>(p[static_cast<std::size_t>(j)] - 1)] = j - 1;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) sum += a(i, out.successor[static_cast<std::size_t>(i)]);
  out.value = sum;
  return out;
}

namespace {

struct Arc {
  int from = -1, to = -1;
};

/// What one contraction level keeps for the expansion: O(n) per level, so the levels of a
/// deep contraction cost little memory (only the current matrix is n^2).
struct Level {
  int root = 0;
  std::vector<int> new_id;       ///< this level's node -> next level's node
  std::vector<char> in_cycle;
  std::vector<Arc> cycle_arc;    ///< the original arc realising pre[v] -> v, for cycle nodes
  std::vector<int> node_of_orig; ///< original node -> this level's node
};

/// pre[v] for every v: the cheapest arc into it; false when some node has none.
bool cheapestInArcs(const CostMatrix& w, int root, std::vector<int>& pre) {
  const int n = w.size();
  pre.assign(static_cast<std::size_t>(n), -1);
  for (int v = 0; v < n; ++v) {
    if (v == root) continue;
    double best = kInf;
    for (int u = 0; u < n; ++u)
      if (u != v && w(u, v) < best) {
        best = w(u, v);
        pre[static_cast<std::size_t>(v)] = u;
      }
    if (pre[static_cast<std::size_t>(v)] < 0) return false;
  }
  return true;
}

/// Cycle id of every node of the graph v -> pre[v] (-1 off cycles); returns the cycle count.
int findCycles(const std::vector<int>& pre, int root, std::vector<int>& cycle_id) {
  const int n = static_cast<int>(pre.size());
  cycle_id.assign(pre.size(), -1);
  std::vector<int> walk(pre.size(), -1);
  int cycles = 0;
  for (int v = 0; v < n; ++v) {
    int x = v;
    while (x != root && walk[static_cast<std::size_t>(x)] < 0) {
      walk[static_cast<std::size_t>(x)] = v;
      x = pre[static_cast<std::size_t>(x)];
    }
    if (x == root || walk[static_cast<std::size_t>(x)] != v || cycle_id[static_cast<std::size_t>(x)] >= 0) continue;
    int y = x;
    do {
      cycle_id[static_cast<std::size_t>(y)] = cycles;
      y = pre[static_cast<std::size_t>(y)];
    } while (y != x);
    ++cycles;
  }
  return cycles;
}

}  // namespace

std::vector<int> minArborescence(const CostMatrix& w0, int root0) {
  const int n0 = w0.size();
  if (n0 == 0) return {};
  CostMatrix w = w0;
  std::vector<Arc> orig(static_cast<std::size_t>(n0) * static_cast<std::size_t>(n0));
  for (int u = 0; u < n0; ++u)
    for (int v = 0; v < n0; ++v) orig[static_cast<std::size_t>(u * n0 + v)] = {u, v};
  std::vector<int> node_of_orig(static_cast<std::size_t>(n0));
  std::iota(node_of_orig.begin(), node_of_orig.end(), 0);
  std::vector<Level> levels;
  std::vector<Arc> in;  // the chosen in-arc (original) of every node of the current level
  int root = root0;
  for (;;) {
    const int n = w.size();
    std::vector<int> pre, cycle_id;
    if (!cheapestInArcs(w, root, pre)) return {};
    const int cycles = findCycles(pre, root, cycle_id);
    const auto arcOf = [&](int u, int v) { return orig[static_cast<std::size_t>(u * n + v)]; };
    if (cycles == 0) {
      in.assign(static_cast<std::size_t>(n), Arc{});
      for (int v = 0; v < n; ++v)
        if (v != root) in[static_cast<std::size_t>(v)] = arcOf(pre[static_cast<std::size_t>(v)], v);
      break;
    }
    // Contract each cycle into one node; an arc entering cycle node v costs what it saves over
    // v's cycle arc (Edmonds' reduced cost).
    Level level;
    level.root = root;
    level.new_id.assign(static_cast<std::size_t>(n), -1);
    level.in_cycle.assign(static_cast<std::size_t>(n), 0);
    level.cycle_arc.assign(static_cast<std::size_t>(n), Arc{});
    level.node_of_orig = node_of_orig;
    int next = cycles;
    for (int v = 0; v < n; ++v) {
      const auto V = static_cast<std::size_t>(v);
      if (cycle_id[V] >= 0) {
        level.new_id[V] = cycle_id[V];
        level.in_cycle[V] = 1;
        level.cycle_arc[V] = arcOf(pre[V], v);
      } else {
        level.new_id[V] = next++;
      }
    }
    const int m = next;
    CostMatrix wn(m, kInf);
    std::vector<Arc> orig_n(static_cast<std::size_t>(m) * static_cast<std::size_t>(m));
    for (int u = 0; u < n; ++u)
      for (int v = 0; v < n; ++v) {
        const int a = level.new_id[static_cast<std::size_t>(u)], b = level.new_id[static_cast<std::size_t>(v)];
        if (a == b || !(w(u, v) < kInf)) continue;
        const double c = level.in_cycle[static_cast<std::size_t>(v)] ? w(u, v) - w(pre[static_cast<std::size_t>(v)], v) : w(u, v);
        if (c < wn(a, b)) {
          wn(a, b) = c;
          orig_n[static_cast<std::size_t>(a * m + b)] = arcOf(u, v);
        }
      }
    for (auto& x : node_of_orig) x = level.new_id[static_cast<std::size_t>(x)];
    root = level.new_id[static_cast<std::size_t>(root)];
    levels.push_back(std::move(level));
    w = std::move(wn);
    orig = std::move(orig_n);
  }
  // Expand: a cycle keeps all its arcs but the one into the node its entering arc reaches.
  for (auto lv = levels.rbegin(); lv != levels.rend(); ++lv) {
    const int n = static_cast<int>(lv->new_id.size());
    std::vector<Arc> in_level(static_cast<std::size_t>(n), Arc{});
    for (int x = 0; x < n; ++x) {
      const auto X = static_cast<std::size_t>(x);
      if (x == lv->root) continue;
      const Arc e = in[static_cast<std::size_t>(lv->new_id[X])];
      if (!lv->in_cycle[X] || lv->node_of_orig[static_cast<std::size_t>(e.to)] == x)
        in_level[X] = e;
      else
        in_level[X] = lv->cycle_arc[X];
    }
    in = std::move(in_level);
  }
  std::vector<int> parent(static_cast<std::size_t>(n0), -1);
  for (int v = 0; v < n0; ++v)
    if (v != root0) parent[static_cast<std::size_t>(v)] = in[static_cast<std::size_t>(v)].from;
  return parent;
}

LagrangianBound lagrangianArborescenceBound(const CostMatrix& w, int root, const std::vector<int>& out_degree,
                                            double upper, int steps) {
  const int n = w.size();
  const auto N = static_cast<std::size_t>(n);
  LagrangianBound best;
  std::vector<double> pi(N, 0.0), g(N, 0.0);
  std::vector<int> out(N);
  CostMatrix shifted = w;
  double lambda = 2.0;  // Polyak's step factor, halved when the bound stalls
  int stalled = 0;
  bool first = true;
  for (int step = 0; step <= steps; ++step) {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) shifted(i, j) = w(i, j) + pi[static_cast<std::size_t>(i)];
    std::vector<int> parent = minArborescence(shifted, root);
    if (parent.empty()) return LagrangianBound{};  // nothing spans: no solution at all
    std::fill(out.begin(), out.end(), 0);
    double value = 0.0, magnitude = 0.0;
    for (int v = 0; v < n; ++v)
      if (v != root) {
        const int u = parent[static_cast<std::size_t>(v)];
        ++out[static_cast<std::size_t>(u)];
        value += w(u, v);
        magnitude += std::abs(w(u, v));
      }
    double norm2 = 0.0;
    for (std::size_t i = 0; i < N; ++i) {
      g[i] = out_degree[i] < 0 ? 0.0 : static_cast<double>(out[i] - out_degree[i]);
      value += pi[i] * g[i];
      magnitude += std::abs(pi[i] * g[i]);
      norm2 += g[i] * g[i];
    }
    const double safe = value - kSumSafety * magnitude;
    if (first || safe > best.value) {
      best.value = safe;
      best.parent = parent;
      best.degrees_met = norm2 == 0.0;
      stalled = 0;
      first = false;
    } else if (++stalled >= 20) {
      lambda *= 0.5;
      stalled = 0;
    }
    if (norm2 == 0.0) {  // the arborescence is itself a solution: no multiplier can do better
      best.value = safe;
      best.parent = std::move(parent);
      best.degrees_met = true;
      break;
    }
    if (lambda < 1e-6) break;
    const double aim = std::isfinite(upper) ? upper : value + 0.05 * std::max(1.0, std::abs(value));
    if (aim - value <= kSumSafety * magnitude) break;  // the bound has met the solution's cost
    const double t = lambda * (aim - value) / norm2;
    for (std::size_t i = 0; i < N; ++i) pi[i] += t * g[i];
  }
  return best;
}

}  // namespace usvplan::mission::detail
