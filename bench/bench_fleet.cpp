// A fleet (docs/fleet.md, "Measured"):
//  1. scenarios/fleet-scene1.yaml (scene 1's map, 3 vessels, 12 stations): the allocation's CPU
//     (every vessel's matrix, then the subset DP), the planned makespan, against one vessel
//     (the fleet's A: its start and speed) sailing all 12 in its own best order; planned with
//     astar-time, then sailed with the local planner;
//  2. scenarios/fleet-scene3.yaml (scene 3's islands, time-varying current, four threat ships,
//     3 vessels, 9 stations) over N seeds: collisions, and every encounter's COLREGs verdict.
//
// usage: bench_fleet [--seeds N] [--global NAME] [--local NAME] [--scenes DIR] [--only scene1|scene3]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "bench_main.hpp"
#include "usvplan/bench/tables.hpp"
#include "usvplan/cost/sailing_time.hpp"
#include "usvplan/data/scenario_loader.hpp"
#include "usvplan/mission/fleet.hpp"
#include "usvplan/sim/fleet.hpp"

namespace {

using namespace usvplan;

std::string secs(double v) { return std::isfinite(v) ? fmt::format("{:.2f}", v) : std::string("-"); }

double wallSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void sceneOne(const Scenario& s, const std::string& local) {
  fmt::print("== {}: {} vessels, {} stations, objective {}\n", s.name, s.fleet.size(), s.mission->targets.size(),
             s.mission->objective == MissionObjective::Total ? "total" : "makespan");
  auto w0 = std::chrono::steady_clock::now();
  const FleetAllocation a = allocateFleet(s);
  const double alloc_wall = wallSince(w0);
  const mission::FleetResult& r = a.result;
  fmt::print("allocation: {} ({}), makespan {} s on the matrices, lower bound {} s, gap {:.2f}%{}\n",
             mission::methodName(r.method), r.message, secs(r.makespan), secs(r.lower_bound), 100.0 * r.gap(),
             r.proven_optimal ? ", proven optimal" : "");
  fmt::print("CPU: matrices {:.3f} s ({} lattice searches) + allocation {:.4f} s = {:.3f} s; wall {:.3f} s\n",
             a.matrix_cpu, s.fleet.size() * (s.mission->targets.size() + 1), r.cpu_seconds, a.matrix_cpu + r.cpu_seconds,
             alloc_wall);

  PlanRequest request;
  const FleetPlan plan = planFleet(s, "astar-time", request, 1);
  fmt::print("planned with astar-time: makespan {} s, total {} s\n", secs(plan.makespan), secs(plan.total_time));
  for (const FleetVesselPlan& v : plan.vessels) {
    std::string order;
    for (std::size_t t : v.order) order += (order.empty() ? "" : " ") + s.mission->targets[t].name;
    fmt::print("  {:<3} {:>8} s  {}\n", v.name, secs(v.total_time), order.empty() ? "-" : order);
  }

  // One vessel (A: its start, its speed, its free end) sailing all the stations in its best order.
  std::vector<std::size_t> all(s.mission->targets.size());
  for (std::size_t t = 0; t < all.size(); ++t) all[t] = t;
  Scenario one = vesselScenario(s, 0, all);
  one.mission->optimise = true;
  w0 = std::chrono::steady_clock::now();
  const MissionOrder order = chooseMissionOrder(one);
  const double order_wall = wallSince(w0);
  auto planner = makeGlobalPlanner("astar-time", one.params);
  Rng rng(1);
  PlanRequest single = PlanRequest::fromScenario(one);
  const MissionPlan mp = planMission(one, *planner, single, rng);
  fmt::print("one vessel ({}) sailing all {}: order by {} in {:.3f} s CPU ({:.3f} s wall), planned {} s\n",
             s.fleet[0].name, all.size(), order.method, order.matrix_cpu + order.order_cpu, order_wall, secs(mp.total_time));
  fmt::print("planned makespan: fleet {} s against one vessel {} s: {:.2f}x faster ({:+.1f}%)\n", secs(plan.makespan),
             secs(mp.total_time), mp.total_time / plan.makespan, 100.0 * (plan.makespan / mp.total_time - 1.0));

  // Sailed: astar-time legs, the local planner, the others as traffic.
  FleetSimOptions fo;
  w0 = std::chrono::steady_clock::now();
  const FleetSimResult run = simulateFleet(s, "astar-time", local, fo);
  const double fleet_wall = wallSince(w0);
  const SimResult alone = usvplan::simulate(one, "astar-time", local);
  const double alone_total = alone.reached_goal && alone.mission ? alone.mission->total_time + one.mission->targets.back().dwell : kInfinity;
  fmt::print("sailed ({}): fleet makespan {} s ({} collisions, {}) against one vessel {} s ({} collisions): {:.2f}x; "
             "fleet run {:.1f} s wall\n\n",
             local, secs(run.makespan), run.collisions, run.message, secs(alone_total), alone.collisions,
             alone_total / run.makespan, fleet_wall);
}

void sceneThree(const Scenario& s, int seeds, const std::string& global, const std::string& local) {
  fmt::print("== {}: {} vessels, {} stations, {} threat ships; global {}, local {}, seeds 1..{}\n", s.name, s.fleet.size(),
             s.mission->targets.size(), s.ships.size(), global, local, seeds);
  fmt::print("{:>4} {:>9} {:>6} {:>6} {:>6} {:>9} {:>9} {:>8}  {}\n", "seed", "makespan", "ends", "coll", "fleet", "judged",
             "compliant", "wall s", "not compliant / collisions");
  int collisions = 0, fleet_collisions = 0, judged = 0, compliant = 0, all_ends = 0;
  std::map<std::string, std::pair<int, int>> by_type;           // type -> (judged, compliant)
  std::map<std::string, std::pair<int, int>> between_vessels;   // type -> (judged, compliant), vessel-vessel only
  for (int seed = 1; seed <= seeds; ++seed) {
    FleetSimOptions o;
    o.seed = static_cast<std::uint64_t>(seed);
    const auto w0 = std::chrono::steady_clock::now();
    const FleetSimResult r = simulateFleet(s, global, local, o);
    const double wall = wallSince(w0);
    int j = 0, c = 0, ends = 0;
    std::string bad;
    for (const FleetVesselRun& v : r.vessels) {
      ends += v.result.reached_goal ? 1 : 0;
      for (const EncounterRecord& e : v.result.encounters) {
        if (e.type == "none") continue;
        const bool vessel = std::any_of(s.fleet.begin(), s.fleet.end(), [&](const FleetVessel& f) { return f.name == e.ship; });
        ++j;
        c += e.compliant ? 1 : 0;
        auto& t = by_type[e.type];
        ++t.first;
        t.second += e.compliant ? 1 : 0;
        if (vessel) {
          auto& b = between_vessels[e.type];
          ++b.first;
          b.second += e.compliant ? 1 : 0;
        }
        if (!e.compliant) bad += fmt::format("{}{}-{} {}: {}", bad.empty() ? "" : "; ", v.name, e.ship, e.type, e.reason);
      }
      for (const CollisionEvent& e : v.result.collision_events)
        bad += fmt::format("{}COLLISION {}-{} t={:.1f}", bad.empty() ? "" : "; ", v.name, e.with, e.t);
    }
    collisions += r.collisions;
    fleet_collisions += r.fleet_collisions;
    judged += j;
    compliant += c;
    all_ends += ends == static_cast<int>(r.vessels.size()) ? 1 : 0;
    fmt::print("{:>4} {:>9} {:>3}/{:<2} {:>6} {:>6} {:>9} {:>9} {:>8.1f}  {}\n", seed, secs(r.makespan), ends, r.vessels.size(),
               r.collisions, r.fleet_collisions, j, c, wall, bad.empty() ? "-" : bad);
  }
  fmt::print("\n{} seeds: {} collision(s) ({} between fleet vessels); every vessel at its end in {} of {} runs; "
             "{} of {} judged encounters compliant ({:.1f}%)\n",
             seeds, collisions, fleet_collisions, all_ends, seeds, compliant, judged,
             judged > 0 ? 100.0 * compliant / judged : 100.0);
  fmt::print("by type (all / between fleet vessels): ");
  for (const auto& [type, n] : by_type) {
    const auto b = between_vessels.count(type) ? between_vessels.at(type) : std::pair<int, int>{0, 0};
    fmt::print("{} {}/{} ({}/{}); ", type, n.second, n.first, b.second, b.first);
  }
  fmt::print("\n");
}

}  // namespace

int main(int argc, char** argv) {
  return usvplan::bench_main::guarded("bench_fleet", [&] {
    namespace fs = std::filesystem;
    int seeds = 20;
    std::string global = "coc-rrtstar", local = "proposed", only;
    std::optional<fs::path> scenes;
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--seeds" && i + 1 < argc) seeds = std::max(1, std::stoi(argv[++i]));
      else if (a == "--global" && i + 1 < argc) global = argv[++i];
      else if (a == "--local" && i + 1 < argc) local = argv[++i];
      else if (a == "--scenes" && i + 1 < argc) scenes = argv[++i];
      else if (a == "--only" && i + 1 < argc) only = argv[++i];
      else {
        std::fprintf(stderr, "usage: bench_fleet [--seeds N] [--global NAME] [--local NAME] [--scenes DIR] [--only scene1|scene3]\n");
        return 2;
      }
    }
    std::error_code ec;
    const fs::path dir = usvplan::bench::findScenesDir(scenes, fs::read_symlink("/proc/self/exe", ec));
    if (only.empty() || only == "scene1") sceneOne(loadScenario(dir / "fleet-scene1.yaml"), local);
    if (only.empty() || only == "scene3") sceneThree(loadScenario(dir / "fleet-scene3.yaml"), seeds, global, local);
    return 0;
  });
}
