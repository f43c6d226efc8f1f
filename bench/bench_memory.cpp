// Memory of a 100 000-node coc-rrtstar tree on scene 1 (docs/benchmarks.md; target < 32 MB).
// Two measures:
//   heap    a counting allocator (this program replaces operator new/delete): the peak of live
//           heap bytes during the plan, above what was live before it
//   RSS     getrusage's ru_maxrss (peak resident set) before and after the plan
// The tree grows until budget.max_nodes = N nodes (iterations unbounded). ompl-rrtstar's tree of
// the same size is measured the same way for comparison (heap only: RSS peaks never go down).
//
// usage: bench_memory [--nodes N] [--planners a,b] [--scenes DIR]
#include <malloc.h>
#include <sys/resource.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <new>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "bench_main.hpp"
#include "usvplan/bench/tables.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/core/rng.hpp"
#include "usvplan/global/planner.hpp"
#include "usvplan/data/scenario_loader.hpp"
#include "usvplan/sim/simulator.hpp"

// ---- counting allocator ------------------------------------------------------------------------
namespace {
std::atomic<std::size_t> g_live{0}, g_peak{0};

void* counted(std::size_t n, std::size_t align = 0) {
  void* p = align > alignof(std::max_align_t) ? std::aligned_alloc(align, (n + align - 1) / align * align) : std::malloc(n ? n : 1);
  if (p == nullptr) throw std::bad_alloc();
  const std::size_t live = g_live.fetch_add(malloc_usable_size(p)) + malloc_usable_size(p);
  std::size_t peak = g_peak.load();
  while (live > peak && !g_peak.compare_exchange_weak(peak, live)) {
  }
  return p;
}
void uncounted(void* p) noexcept {
  if (p == nullptr) return;
  g_live.fetch_sub(malloc_usable_size(p));
  std::free(p);
}
}  // namespace

void* operator new(std::size_t n) { return counted(n); }
void* operator new[](std::size_t n) { return counted(n); }
void* operator new(std::size_t n, std::align_val_t a) { return counted(n, static_cast<std::size_t>(a)); }
void* operator new[](std::size_t n, std::align_val_t a) { return counted(n, static_cast<std::size_t>(a)); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  try { return counted(n); } catch (...) { return nullptr; }
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  try { return counted(n); } catch (...) { return nullptr; }
}
void operator delete(void* p) noexcept { uncounted(p); }
void operator delete[](void* p) noexcept { uncounted(p); }
void operator delete(void* p, std::size_t) noexcept { uncounted(p); }
void operator delete[](void* p, std::size_t) noexcept { uncounted(p); }
void operator delete(void* p, std::align_val_t) noexcept { uncounted(p); }
void operator delete[](void* p, std::align_val_t) noexcept { uncounted(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { uncounted(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { uncounted(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { uncounted(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { uncounted(p); }

// ---- the measurement ---------------------------------------------------------------------------
namespace {

using namespace usvplan;
namespace fs = std::filesystem;

double maxRssMb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // KiB on Linux
}

constexpr double kMb = 1024.0 * 1024.0;

}  // namespace

int main(int argc, char** argv) {
  return usvplan::bench_main::guarded("bench_memory", [&] {
    std::size_t nodes = 100000;
    std::vector<std::string> planners = {"coc-rrtstar"};
#ifdef USVPLAN_HAVE_OMPL
    planners.push_back("ompl-rrtstar");
#endif
    std::optional<fs::path> scenes;
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (i + 1 >= argc) throw InputError("", a, "needs a value");
      const std::string v = argv[++i];
      if (a == "--nodes") nodes = std::stoull(v);
      else if (a == "--scenes") scenes = v;
      else if (a == "--planners") {
        planners.clear();
        std::stringstream ss(v);
        for (std::string p; std::getline(ss, p, ',');) planners.push_back(p);
      } else throw InputError("", a, "unknown option (--nodes N, --planners a,b, --scenes DIR)");
    }
    std::error_code ec;
    const fs::path dir = bench::findScenesDir(scenes, fs::read_symlink("/proc/self/exe", ec));
    const Scenario scene = loadScenario(dir / "scene1-currents.yaml");
    std::printf("tree of %zu nodes on scene 1 (target < 32 MB)\n", nodes);
    for (const std::string& name : planners) {
      auto planner = makeGlobalPlanner(name, scene.params);
      PlanRequest request = voyagePlanRequest(scene);
      request.budget.max_nodes = nodes;
      request.budget.iterations = 100 * static_cast<std::uint64_t>(nodes);  // the node cap ends the run
      Rng rng(1);
      const double rss0 = maxRssMb();
      const std::size_t live0 = g_live.load();
      g_peak.store(live0);
      const PlanResult r = planner->plan(request, rng);
      const double peak_heap = static_cast<double>(g_peak.load() - live0) / kMb;
      const double rss1 = maxRssMb();
      std::printf("%-14s %zu nodes, %llu iterations, %.2f s CPU: peak heap %.2f MB (%.0f B/node)",
                  name.c_str(), r.tree_size, static_cast<unsigned long long>(r.iterations), r.compute_time, peak_heap,
                  peak_heap * kMb / static_cast<double>(std::max<std::size_t>(r.tree_size, 1)));
      if (name == planners.front())
        std::printf(", max RSS %.1f -> %.1f MB (+%.1f MB)", rss0, rss1, rss1 - rss0);
      std::printf("  %s\n", peak_heap < 32.0 ? "under 32 MB" : "OVER 32 MB");
      if (r.tree_size < nodes) std::printf("  note: the tree stopped at %zu nodes: %s\n", r.tree_size, r.message.c_str());
      std::fflush(stdout);
    }
    return 0;
  });
}
