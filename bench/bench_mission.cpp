// Missions on scene 1's map (docs/missions.md, "Measured"): 12 targets drawn in free water per
// seed, the sailing-time matrix (one time-aware lattice search per point, rows over the cores)
// and the exact order (Held-Karp), with each one's CPU share and the wall time; then the
// voyage planned leg by leg with astar-time in three orders, the optimised one against the
// listed order and against a nearest-neighbour order on the same matrix, as the peers.
//
// usage: bench_mission [--seeds N] [--targets K] [--scenes DIR]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "usvplan/bench/tables.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/core/rng.hpp"
#include "usvplan/core/timer.hpp"
#include "usvplan/cost/sailing_time.hpp"
#include "usvplan/data/scenario_loader.hpp"
#include "usvplan/mission/voyage.hpp"
#include "usvplan/sim/simulator.hpp"

namespace {

using namespace usvplan;

/// k targets in free water of the scene, at least 60 m from the start, the goal and each other.
Scenario withTargets(const Scenario& scene, int k, std::uint64_t seed) {
  Scenario s = scene;
  MissionSpec m;
  m.optimise = true;
  Rng rng(seed);
  std::vector<Vec2> taken{s.start.position, s.goal.position};
  while (static_cast<int>(m.targets.size()) < k) {
    const Vec2 p{rng.uniform(s.bounds.min.x + 40, s.bounds.max.x - 40), rng.uniform(s.bounds.min.y + 40, s.bounds.max.y - 40)};
    if (!s.placementProblem(p).empty()) continue;
    if (std::any_of(taken.begin(), taken.end(), [&](Vec2 q) { return distance(p, q) < 60.0; })) continue;
    taken.push_back(p);
    m.targets.push_back({fmt::format("T{}", m.targets.size() + 1), p, 10.0, 0.0});
  }
  s.mission = std::move(m);
  return s;
}

/// Greedy on the matrix: from where the vessel is, always the nearest unvisited target in time.
std::vector<std::size_t> nearestNeighbour(const std::vector<std::vector<double>>& m, std::size_t k) {
  std::vector<std::size_t> order;
  std::vector<bool> done(k + 1, false);
  std::size_t at = 0;
  for (std::size_t n = 0; n < k; ++n) {
    std::size_t best = 0;
    for (std::size_t j = 1; j <= k; ++j)
      if (!done[j] && (best == 0 || m[at][j] < m[at][best])) best = j;
    done[best] = true;
    order.push_back(best - 1);
    at = best;
  }
  return order;
}

/// The voyage planned by astar-time along `order` (listed: `order: given` on that order).
double plannedTotal(Scenario s, const std::vector<std::size_t>& order) {
  MissionSpec m = *s.mission;
  m.optimise = false;
  m.targets.clear();
  for (std::size_t t : order) m.targets.push_back(s.mission->targets[t]);
  s.mission = std::move(m);
  auto planner = makeGlobalPlanner("astar-time", s.params);
  Rng rng(1);
  const MissionPlan p = planMission(s, *planner, voyagePlanRequest(s), rng);
  return p.voyage.feasible ? p.total_time : kInfinity;
}

}  // namespace

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  int seeds = 5, targets = 12;
  std::optional<fs::path> scenes;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--seeds" && i + 1 < argc) seeds = std::stoi(argv[++i]);
    else if (a == "--targets" && i + 1 < argc) targets = std::stoi(argv[++i]);
    else if (a == "--scenes" && i + 1 < argc) scenes = argv[++i];
    else {
      std::fprintf(stderr, "usage: bench_mission [--seeds N] [--targets K] [--scenes DIR]\n");
      return 2;
    }
  }
  try {
    std::error_code ec;
    const fs::path dir = usvplan::bench::findScenesDir(scenes, fs::read_symlink("/proc/self/exe", ec));
    const Scenario scene = loadScenario(dir / "scene1-currents.yaml");
    fmt::print("scene 1's map, {} targets in free water per seed; matrix: one lattice search per point "
               "(mission_matrix_resolution 10 m, 16 directions); order: Held-Karp\n", targets);
    fmt::print("{:>5} {:>9} {:>9} {:>7} {:>9} {:>8} {:>10} {:>10} {:>10} {:>9} {:>9}\n", "seed", "matrix s", "order s",
               "matrix%", "CPU s", "wall s", "optimised", "listed", "nearest", "vs list", "vs NN");
    std::vector<double> cpus, walls, vs_list, vs_nn;
    for (int seed = 1; seed <= seeds; ++seed) {
      const Scenario s = withTargets(scene, targets, static_cast<std::uint64_t>(seed));
      const auto w0 = std::chrono::steady_clock::now();
      const MissionOrder o = chooseMissionOrder(s);
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
      const double cpu = o.matrix_cpu + o.order_cpu;
      std::vector<std::size_t> listed(static_cast<std::size_t>(targets));
      for (std::size_t i = 0; i < listed.size(); ++i) listed[i] = i;
      const double best = plannedTotal(s, o.order), given = plannedTotal(s, listed),
                   nn = plannedTotal(s, nearestNeighbour(o.matrix, static_cast<std::size_t>(targets)));
      cpus.push_back(cpu);
      walls.push_back(wall);
      vs_list.push_back(best / given - 1.0);
      vs_nn.push_back(best / nn - 1.0);
      fmt::print("{:>5} {:>9.3f} {:>9.4f} {:>6.1f}% {:>9.3f} {:>8.3f} {:>10.2f} {:>10.2f} {:>10.2f} {:>+8.1f}% {:>+8.1f}%\n",
                 seed, o.matrix_cpu, o.order_cpu, 100.0 * o.matrix_cpu / cpu, cpu, wall, best, given, nn,
                 100.0 * vs_list.back(), 100.0 * vs_nn.back());
    }
    auto median = [](std::vector<double> v) {
      std::sort(v.begin(), v.end());
      return v[v.size() / 2];
    };
    fmt::print("\nmedian: matrix + order {:.3f} s CPU, {:.3f} s wall (goal: < 2 s on 2 cores); the optimised order's "
               "planned voyage {:+.1f}% against the listed order, {:+.1f}% against nearest neighbour\n",
               median(cpus), median(walls), 100.0 * median(vs_list), 100.0 * median(vs_nn));
  } catch (const usvplan::Error& e) {
    std::fprintf(stderr, "bench_mission: %s\n", e.what());
    return 2;
  }
  return 0;
}
