// Micro-benchmarks of the planners' inner loops on scene 1 (docs/benchmarks.md):
//   BM_LegTime            eq. 6 sailing time of one leg (sub-legs of 2 m), by leg length
//   BM_SegmentFree        a segment against scene 1's inflated islands (R-tree + exact test)
//   BM_NearestNeighbour   nearest node in a 10 000-node planning tree (nanoflann k-d tree)
//   BM_WithinRadius       every node within 60 m (the RRT* neighbourhood cap M)
//   BM_PlannerIteration   one iteration of a sampling planner: a plan with a 500-iteration budget,
//                         divided by 500 (counter "s_per_iteration")
// The scenes are found as `usvplan bench` finds them (./scenarios or beside the build tree), or
// in $USVPLAN_SCENES.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "../src/global/rrt_tree.hpp"
#include "usvplan/bench/tables.hpp"
#include "usvplan/core/rng.hpp"
#include "usvplan/cost/sailing_time.hpp"
#include "usvplan/global/planner.hpp"
#include "usvplan/data/scenario_loader.hpp"
#include "usvplan/sim/simulator.hpp"

namespace {

using namespace usvplan;

const Scenario& scene1() {
  static const Scenario s = [] {
    namespace fs = std::filesystem;
    const char* env = std::getenv("USVPLAN_SCENES");
    std::error_code ec;
    const fs::path dir = bench::findScenesDir(env ? std::optional<fs::path>(env) : std::nullopt,
                                              fs::read_symlink("/proc/self/exe", ec));
    return loadScenario(dir / "scene1-currents.yaml");
  }();
  return s;
}

/// 1024 legs of `length` m with random start and heading, inside the bounds.
std::vector<std::pair<Vec2, Vec2>> randomLegs(double length, std::uint64_t seed) {
  const Scenario& s = scene1();
  Rng rng(seed);
  std::vector<std::pair<Vec2, Vec2>> legs;
  while (legs.size() < 1024) {
    const Vec2 a{rng.uniform(s.bounds.min.x, s.bounds.max.x), rng.uniform(s.bounds.min.y, s.bounds.max.y)};
    const Vec2 b = a + Vec2::polar(length, rng.uniform(-kPi, kPi));
    if (s.bounds.contains(b)) legs.emplace_back(a, b);
  }
  return legs;
}

void BM_LegTime(benchmark::State& state) {
  const Scenario& s = scene1();
  const auto legs = randomLegs(static_cast<double>(state.range(0)), 1);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [a, b] = legs[i++ & 1023];
    benchmark::DoNotOptimize(legTime(*s.current, a, b, s.vessel.speed));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LegTime)->Arg(10)->Arg(30)->Arg(60)->Arg(300);

void BM_SegmentFree(benchmark::State& state) {
  const Scenario& s = scene1();
  const auto legs = randomLegs(static_cast<double>(state.range(0)), 2);
  std::size_t i = 0, blocked = 0;
  for (auto _ : state) {
    const auto& [a, b] = legs[i++ & 1023];
    const bool free = s.inflated_islands.segmentFree(a, b);
    blocked += free ? 0 : 1;
    benchmark::DoNotOptimize(free);
  }
  state.counters["blocked_share"] = static_cast<double>(blocked) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_SegmentFree)->Arg(30)->Arg(300);

/// A 10 000-node tree of uniform points over scene 1's bounds (chained parents; the queries
/// look at positions only).
const detail::PlanningTree& tree10k() {
  static const auto tree = [] {
    auto t = std::make_unique<detail::PlanningTree>();
    const Scenario& s = scene1();
    Rng rng(3);
    t->add(s.start.position, detail::PlanningTree::kNoParent, 0.0);
    while (t->size() < 10000) {
      const Vec2 p{rng.uniform(s.bounds.min.x, s.bounds.max.x), rng.uniform(s.bounds.min.y, s.bounds.max.y)};
      t->add(p, static_cast<int>(t->size()) - 1, 0.0);
    }
    return t;
  }();
  return *tree;
}

std::vector<Vec2> randomQueries() {
  const Scenario& s = scene1();
  Rng rng(4);
  std::vector<Vec2> q(1024);
  for (Vec2& p : q) p = {rng.uniform(s.bounds.min.x, s.bounds.max.x), rng.uniform(s.bounds.min.y, s.bounds.max.y)};
  return q;
}

void BM_NearestNeighbour(benchmark::State& state) {
  const auto& tree = tree10k();
  const auto queries = randomQueries();
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(tree.nearest(queries[i++ & 1023]));
}
BENCHMARK(BM_NearestNeighbour);

void BM_WithinRadius(benchmark::State& state) {
  const auto& tree = tree10k();
  const auto queries = randomQueries();
  std::vector<int> out;
  std::size_t i = 0, found = 0;
  for (auto _ : state) {
    tree.within(queries[i++ & 1023], 60.0, out);
    found += out.size();
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["neighbours"] = static_cast<double>(found) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_WithinRadius);

void BM_PlannerIteration(benchmark::State& state, const char* name) {
  const Scenario& s = scene1();
  constexpr std::uint64_t kBudget = 500;
  auto planner = makeGlobalPlanner(name, s.params);
  PlanRequest request = voyagePlanRequest(s);
  request.budget.iterations = kBudget;
  std::uint64_t seed = 1, iterations = 0;
  for (auto _ : state) {
    Rng rng(seed++);
    const PlanResult r = planner->plan(request, rng);
    iterations += r.iterations;
    benchmark::DoNotOptimize(r.sailing_time);
  }
  state.counters["s_per_iteration"] =
      benchmark::Counter(static_cast<double>(iterations), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK_CAPTURE(BM_PlannerIteration, coc_rrtstar, "coc-rrtstar")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PlannerIteration, rrtstar, "rrtstar")->Unit(benchmark::kMillisecond);
#ifdef USVPLAN_HAVE_OMPL
BENCHMARK_CAPTURE(BM_PlannerIteration, ompl_rrtstar, "ompl-rrtstar")->Unit(benchmark::kMillisecond);
#endif

}  // namespace

BENCHMARK_MAIN();
