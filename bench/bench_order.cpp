// Mission order and fleet allocation figures (docs/missions.md): a plain program that prints
// tables, no timed assertions.
//   1. Held–Karp CPU time and table memory at 8..16 targets (and 18, 20);
//   2. the heuristic at 20, 50, 100 targets: its cost, lower bound, worst-case gap, CPU time;
//   3. bound tightness against Held–Karp at 10..14 targets: lower bound / optimum (assignment
//      alone, the Lagrangian arborescence alone, and their max) and heuristic cost / optimum;
//   4. the fleet subset DP at 3 x 8 .. 3 x 16 targets;
//   5. the fleet heuristic at 3 x 30 targets, both objectives, its gap, and against the DP at 3 x 10, 3 x 12.
// Instances: "uniform" (times drawn in [10, 1000] s) and "geometric" (points in a 10 km square,
// 2 m/s through the water in a uniform current: near-symmetric, as sailing times are).
//
// usage: bench_order [--seeds N]   (default 10 instances per row)
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "../src/mission/bounds.hpp"
#include "../src/mission/path_matrix.hpp"
#include "../tests/mission_support.hpp"
#include "usvplan/core/timer.hpp"
#include "usvplan/mission/allocation.hpp"
#include "usvplan/mission/order.hpp"

namespace {

using namespace usvplan;
using namespace usvplan::mission;
using namespace usvplan::mission_test;

OrderProblem instance(std::uint64_t seed, int k, EndMode end, bool geometric) {
  Rng rng(seed * 1009 + static_cast<std::uint64_t>(k));
  OrderProblem p;
  p.end = end;
  p.times = geometric ? geometricTimes(rng, pointsFor(k, end)) : randomTimes(rng, pointsFor(k, end));
  return p;
}

/// Three vessels sharing k targets in one square and one current, each with its own start and
/// speed (1.5-3 m/s); vessel 0 and 2 end at their own goal, vessel 1 at its last target.
FleetProblem fleet(std::uint64_t seed, int k, FleetObjective objective) {
  Rng rng(seed * 7 + static_cast<std::uint64_t>(k));
  return geometricFleet(rng, 3, k, objective, {EndMode::Goal, EndMode::FreeEnd}, 600.0);
}

struct Stats {
  std::vector<double> x;
  void add(double v) { x.push_back(v); }
  double quantile(double q) {
    std::sort(x.begin(), x.end());
    if (x.empty()) return 0.0;
    return x[static_cast<std::size_t>(q * static_cast<double>(x.size() - 1) + 0.5)];
  }
  double mean() const {
    double s = 0.0;
    for (double v : x) s += v;
    return x.empty() ? 0.0 : s / static_cast<double>(x.size());
  }
  std::string summary() {
    return fmt::format("min {:.4f}  p10 {:.4f}  median {:.4f}  mean {:.4f}  max {:.4f}", quantile(0.0), quantile(0.1),
                       quantile(0.5), mean(), quantile(1.0));
  }
};

const char* family(bool geometric) { return geometric ? "geometric" : "uniform"; }

void heldKarpTimes() {
  fmt::print("\n## 1. Held-Karp (exact), geometric, goal end: CPU s (median of 3)\n");
  fmt::print("| targets | CPU s | table MB |\n| --- | --- | --- |\n");
  for (const int k : {8, 10, 12, 14, 16, 18, 20}) {
    Stats cpu;
    OrderOptions o;
    o.exact_limit = std::max(k, o.exact_limit);
    for (std::uint64_t s = 1; s <= 3; ++s) cpu.add(solveOrder(instance(s, k, EndMode::Goal, true), o).cpu_seconds);
    const double mb = static_cast<double>((std::size_t{1} << k) * static_cast<std::size_t>(k) * 9) / 1e6;
    fmt::print("| {} | {:.4f} | {:.1f} |\n", k, cpu.quantile(0.5), mb);
  }
}

void heuristicRows(int seeds) {
  fmt::print("\n## 2. Heuristic beyond the limit (default options), goal end, {} instances per row\n", seeds);
  fmt::print("| targets | family | gap median | gap max | proven optimal | CPU s median | CPU s max |\n");
  fmt::print("| --- | --- | --- | --- | --- | --- | --- |\n");
  for (const int k : {20, 50, 100})
    for (const bool geometric : {false, true}) {
      Stats gap, cpu;
      int proven = 0;
      for (std::uint64_t s = 1; s <= static_cast<std::uint64_t>(seeds); ++s) {
        const OrderResult r = solveOrder(instance(s, k, EndMode::Goal, geometric));
        gap.add(r.gap());
        cpu.add(r.cpu_seconds);
        proven += r.proven_optimal;
      }
      fmt::print("| {} | {} | {:.2f}% | {:.2f}% | {}/{} | {:.3f} | {:.3f} |\n", k, family(geometric),
                 100 * gap.quantile(0.5), 100 * gap.quantile(1.0), proven, seeds, cpu.quantile(0.5), cpu.quantile(1.0));
    }
}

/// The assignment bound alone, as order.cpp builds it.
double assignmentOnly(const OrderProblem& p) {
  detail::CostMatrix c = detail::pathMatrix(p);
  const int end = c.size() - 1;
  if (end > 1) c(0, end) = detail::kInf;
  c(end, 0) = 0.0;
  return detail::solveAssignment(c).value;
}

double lagrangianOnly(const OrderProblem& p, double upper) {
  detail::CostMatrix c = detail::pathMatrix(p);
  const int end = c.size() - 1;
  if (end > 1) c(0, end) = detail::kInf;
  std::vector<int> b(static_cast<std::size_t>(end) + 1, 1);
  b.back() = 0;
  return detail::lagrangianArborescenceBound(c, 0, b, upper, OrderOptions{}.lagrangian_steps).value;
}

void boundTightness(int seeds) {
  fmt::print("\n## 3. Bound tightness against Held-Karp: lower bound / optimum, {} instances x 3 end modes per row\n",
             seeds);
  OrderOptions heuristic;
  heuristic.exact_limit = 0;
  for (const int k : {10, 12, 14})
    for (const bool geometric : {false, true}) {
      Stats ap, lag, both, cost;
      for (const EndMode end : kEndModes)
        for (std::uint64_t s = 1; s <= static_cast<std::uint64_t>(seeds); ++s) {
          const OrderProblem p = instance(s + 500, k, end, geometric);
          const double opt = solveOrder(p).cost;
          const OrderResult r = solveOrder(p, heuristic);
          ap.add(assignmentOnly(p) / opt);
          lag.add(lagrangianOnly(p, opt) / opt);
          both.add(r.lower_bound / opt);
          cost.add(r.cost / opt);
        }
      fmt::print("k = {} {}:\n  assignment   {}\n  arborescence {}\n  reported lb  {}\n  heuristic cost / optimum {}\n",
                 k, family(geometric), ap.summary(), lag.summary(), both.summary(), cost.summary());
    }
}

void fleetExact() {
  fmt::print("\n## 4. Fleet subset DP (exact), 3 vessels sharing geometric targets, dwell 600 s: CPU s (median of 3)\n");
  fmt::print("| vessels x targets | makespan CPU s | total CPU s |\n| --- | --- | --- |\n");
  for (const int k : {8, 10, 12, 14, 16}) {
    FleetOptions o;
    o.exact_limit = std::max(k, o.exact_limit);
    Stats a, b;
    for (std::uint64_t s = 1; s <= 3; ++s) {
      a.add(allocateTargets(fleet(s, k, FleetObjective::Makespan), o).cpu_seconds);
      b.add(allocateTargets(fleet(s, k, FleetObjective::Total), o).cpu_seconds);
    }
    fmt::print("| 3 x {} | {:.4f} | {:.4f} |\n", k, a.quantile(0.5), b.quantile(0.5));
  }
}

void fleetHeuristic(int seeds) {
  fmt::print("\n## 5. Fleet heuristic (default options), 3 vessels sharing geometric targets, dwell 600 s, {} instances per row\n", seeds);
  fmt::print("| vessels x targets | objective | gap to bound median | max | vs DP optimum median | max | CPU s median |\n");
  fmt::print("| --- | --- | --- | --- | --- | --- | --- |\n");
  for (const int k : {10, 12, 30})
    for (const FleetObjective obj : {FleetObjective::Makespan, FleetObjective::Total}) {
      Stats gap, vs, cpu;
      for (std::uint64_t s = 1; s <= static_cast<std::uint64_t>(seeds); ++s) {
        const FleetProblem f = fleet(s + 100, k, obj);
        FleetOptions o;
        o.exact_limit = 0;
        const FleetResult r = allocateTargets(f, o);
        gap.add(r.gap());
        cpu.add(r.cpu_seconds);
        if (k <= 12) vs.add(r.objectiveValue() / allocateTargets(f).objectiveValue() - 1.0);
      }
      const std::string vs_text =
          vs.x.empty() ? "-" : fmt::format("{:.2f}% | {:.2f}%", 100 * vs.quantile(0.5), 100 * vs.quantile(1.0));
      fmt::print("| 3 x {} | {} | {:.2f}% | {:.2f}% | {} | {:.3f} |\n", k,
                 obj == FleetObjective::Makespan ? "makespan" : "total", 100 * gap.quantile(0.5),
                 100 * gap.quantile(1.0), vs.x.empty() ? "- | -" : vs_text, cpu.quantile(0.5));
    }
}

}  // namespace

int main(int argc, char** argv) {
  int seeds = 10;
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--seeds") == 0 && i + 1 < argc) seeds = std::max(1, std::atoi(argv[++i]));
  heldKarpTimes();
  heuristicRows(seeds);
  boundTightness(seeds);
  fleetExact();
  fleetHeuristic(seeds);
  return 0;
}
