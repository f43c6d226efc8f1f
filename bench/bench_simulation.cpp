// Whole-scene simulation speed (docs/benchmarks.md): scene 3 (islands, four threat ships, the
// time-varying current), coc-rrtstar + proposed, as `usvplan simulate` runs it. Prints, per
// seed, simulated seconds over process CPU seconds (the real-time factor; target >= 100), the
// global and local shares, and as the peer in the same process the same run with every replan
// at the first plan's full budget (replan_iterations = 0; still warm-started).
//
// usage: bench_simulation [--seeds N] [--scenes DIR]
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "usvplan/bench/tables.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/core/timer.hpp"
#include "usvplan/data/scenario_loader.hpp"
#include "usvplan/sim/simulator.hpp"

namespace {

using namespace usvplan;
namespace fs = std::filesystem;

struct Figures {
  double sim_time{0}, cpu{0}, global{0}, local{0}, sailing{0};
  int replans{0}, collisions{0};
  bool reached{false};
};

Figures runOnce(const Scenario& scene, std::uint64_t seed) {
  SimOptions options;
  options.seed = seed;
  const Stopwatch sw;
  const SimResult r = simulate(scene, "coc-rrtstar", "proposed", options);
  return {.sim_time = r.trajectory.empty() ? 0.0 : r.trajectory.back().t, .cpu = sw.cpu(), .global = r.global_compute_time,
          .local = r.local_compute_time, .sailing = r.sailing_time, .replans = r.replans, .collisions = r.collisions,
          .reached = r.reached_goal};
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0.0 : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

}  // namespace

int main(int argc, char** argv) try {
  int seeds = 5;
  std::optional<fs::path> scenes;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--seeds" && i + 1 < argc) seeds = std::max(1, std::stoi(argv[++i]));
    else if (a == "--scenes" && i + 1 < argc) scenes = argv[++i];
    else {
      std::fprintf(stderr, "usage: bench_simulation [--seeds N] [--scenes DIR]\n");
      return 2;
    }
  }
  std::error_code ec;
  const fs::path dir = bench::findScenesDir(scenes, fs::read_symlink("/proc/self/exe", ec));
  const Scenario scene = loadScenario(dir / "scene3-dynamic.yaml");
  Scenario full = scene;
  full.params.set("replan_iterations", 0);

  fmt::print("scene 3, coc-rrtstar + proposed; CPU seconds of the whole simulate() call\n");
  fmt::print("{:>5} {:>22} {:>10} {:>9} {:>9} {:>8} {:>12} {:>9}   {:>22} {:>12}\n", "seed", "config", "sim (s)",
             "CPU (s)", "global", "local", "real-time ×", "replans", "peer: full replans ×", "sailing (s)");
  std::vector<double> factor, peer_factor, ratio;
  for (int s = 1; s <= seeds; ++s) {
    const Figures a = runOnce(scene, static_cast<std::uint64_t>(s));
    const Figures b = runOnce(full, static_cast<std::uint64_t>(s));
    const double fa = a.sim_time / a.cpu, fb = b.sim_time / b.cpu;
    factor.push_back(fa);
    peer_factor.push_back(fb);
    ratio.push_back(fa / fb);
    fmt::print("{:>5} {:>22} {:>10.2f} {:>9.3f} {:>9.3f} {:>8.3f} {:>12.1f} {:>9}   {:>22.1f} {:>6.2f} / {:.2f}{}\n", s,
               "replan_iterations 1000", a.sim_time, a.cpu, a.global, a.local, fa, a.replans, fb, a.sailing,
               b.sailing, a.reached && b.reached && a.collisions == 0 && b.collisions == 0 ? "" : "  (goal missed or collision)");
  }
  fmt::print("\nmedian real-time factor: {:.1f}× (target >= 100×); peer with full-budget replans {:.1f}×; "
             "ratio {:.2f}\n",
             median(factor), median(peer_factor), median(ratio));
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "bench_simulation: %s\n", e.what());
  return 1;
}
