// Time to quality on scene 1 (docs/benchmarks.md): for each global planner, the compute (CPU)
// time until its path sails within 5% and within 2% of `reference`'s, median over seeds, all
// planners in one run so the ratios compare like with like.
//
// Deterministic planners run once: their time is their compute time if their gap meets the bar.
// Sampling planners run fresh plans with budgets 250, 500, 1000, 2000, ... iterations (up to
// --max-iterations); for each seed the first budget whose path meets the bar counts, with that
// run's compute time. A seed that never meets it counts as "not reached" (+inf) and the median
// says so. The ratios the project targets are printed at the end:
//   ompl-rrtstar time / coc-rrtstar time to 2%     (target >= 20)
//   astar-time gap, and its compute time / reference's  (targets <= 0.5%, < 1/10)
//
// usage: bench_time_to_quality [--seeds N] [--max-iterations N] [--planners a,b,...] [--scenes DIR]
//                              [--pair sx,sy,gx,gy]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "bench_main.hpp"
#include "usvplan/bench/tables.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/core/rng.hpp"
#include "usvplan/global/planner.hpp"
#include "usvplan/data/scenario_loader.hpp"
#include "usvplan/sim/simulator.hpp"

namespace {

using namespace usvplan;
namespace fs = std::filesystem;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kBars[] = {0.05, 0.02};

struct Options {
  int seeds{5};
  std::uint64_t max_iterations{256000};
  std::vector<std::string> planners;
  std::optional<fs::path> scenes;
  std::optional<std::pair<Vec2, Vec2>> pair;
};

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, sep);)
    if (!item.empty()) out.push_back(item);
  return out;
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw InputError("", a, "needs a value");
      return argv[++i];
    };
    if (a == "--seeds") o.seeds = std::stoi(value());
    else if (a == "--max-iterations") o.max_iterations = std::stoull(value());
    else if (a == "--planners") o.planners = split(value(), ',');
    else if (a == "--scenes") o.scenes = value();
    else if (a == "--pair") {
      const auto v = split(value(), ',');
      if (v.size() != 4) throw InputError("", "--pair", "expected sx,sy,gx,gy");
      o.pair = std::make_pair(Vec2{std::stod(v[0]), std::stod(v[1])}, Vec2{std::stod(v[2]), std::stod(v[3])});
    } else throw InputError("", a, "unknown option (see the comment at the top of bench_time_to_quality.cpp)");
  }
  if (o.seeds < 1) throw InputError("", "--seeds", "must be >= 1");
  if (o.planners.empty())
    for (const auto& n : globalPlannerNames())
      if (n != "reference") o.planners.push_back(n);
  return o;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct BarResult {
  double seconds{kInf};         ///< compute time of the first run that met the bar
  std::uint64_t budget{0};      ///< its budget (0 for deterministic planners)
};

struct PlannerSummary {
  std::string name;
  std::vector<BarResult> per_seed[2];  ///< per bar
  double best_gap{kInf};               ///< smallest gap seen in any run
  double largest_budget_time{0};       ///< median compute time of the largest budget run (lower bound when not reached)
  std::size_t runs{0};
};

std::string formatTime(const std::vector<BarResult>& r) {
  std::vector<double> t;
  std::vector<double> budgets;
  std::size_t met = 0;
  for (const BarResult& b : r) {
    t.push_back(b.seconds);
    if (std::isfinite(b.seconds)) {
      budgets.push_back(static_cast<double>(b.budget));
      ++met;
    }
  }
  const double m = median(t);
  if (!std::isfinite(m)) return fmt::format("not reached ({}/{} seeds)", met, r.size());
  const double mb = budgets.empty() ? 0.0 : median(budgets);
  return mb > 0 ? fmt::format("{:.4f} s @ {:.0f} it ({}/{})", m, mb, met, r.size())
                : fmt::format("{:.4f} s ({}/{})", m, met, r.size());
}

}  // namespace

int main(int argc, char** argv) {
  return usvplan::bench_main::guarded("bench_time_to_quality", [&] {
    const Options o = parse(argc, argv);
    std::error_code ec;
    const fs::path dir = bench::findScenesDir(o.scenes, fs::read_symlink("/proc/self/exe", ec));
    Scenario scene = loadScenario(dir / "scene1-currents.yaml");
    if (o.pair) scene = scene.withStartGoal(o.pair->first, o.pair->second);
    const PlanRequest request = voyagePlanRequest(scene);

    Rng ref_rng(1);
    const PlanResult ref = makeGlobalPlanner("reference", scene.params)->plan(request, ref_rng);
    if (!ref.feasible) throw InfeasibleError("reference found no path: " + ref.message);
    std::printf("scene 1 %s, reference: %.4f s sailing, %.3f s CPU\n", bench::pairLabel({request.start, request.goal}).c_str(),
                ref.sailing_time, ref.compute_time);
    std::printf("bars: within 5%% (%.4f s) and 2%% (%.4f s) of the reference; %d seeds, budgets 250 x 2^k up to %llu\n\n",
                ref.sailing_time * 1.05, ref.sailing_time * 1.02, o.seeds,
                static_cast<unsigned long long>(o.max_iterations));
    std::fflush(stdout);

    std::map<std::string, PlannerSummary> summaries;
    for (const std::string& name : o.planners) {
      PlannerSummary sum;
      sum.name = name;
      auto planner = makeGlobalPlanner(name, scene.params);
      if (bench::deterministicPlanner(name)) {
        Rng rng(1);
        const PlanResult r = planner->plan(request, rng);
        const double gap = r.feasible ? r.sailing_time / ref.sailing_time - 1.0 : kInf;
        sum.best_gap = gap;
        sum.largest_budget_time = r.compute_time;
        sum.runs = 1;
        for (int b = 0; b < 2; ++b) sum.per_seed[b].push_back(gap <= kBars[b] ? BarResult{r.compute_time, 0} : BarResult{});
      } else {
        std::vector<double> last_times;
        for (int seed = 1; seed <= o.seeds; ++seed) {
          BarResult found[2];
          double last_time = 0.0;
          for (std::uint64_t budget = 250; budget <= o.max_iterations; budget *= 2) {
            PlanRequest r = request;
            r.budget.iterations = budget;
            Rng rng(static_cast<std::uint64_t>(seed));
            const PlanResult res = planner->plan(r, rng);
            ++sum.runs;
            last_time = res.compute_time;
            const double gap = res.feasible ? res.sailing_time / ref.sailing_time - 1.0 : kInf;
            sum.best_gap = std::min(sum.best_gap, gap);
            for (int b = 0; b < 2; ++b)
              if (!std::isfinite(found[b].seconds) && gap <= kBars[b]) found[b] = {res.compute_time, budget};
            if (std::isfinite(found[1].seconds)) break;
            // A planner that stopped short of its budget (rrt: first path) will not change with more.
            if (res.iterations < budget) break;
          }
          for (int b = 0; b < 2; ++b) sum.per_seed[b].push_back(found[b]);
          last_times.push_back(last_time);
        }
        sum.largest_budget_time = median(last_times);
      }
      std::printf("%-24s 5%%: %-32s 2%%: %-32s best gap %+.2f%%  (%zu runs)\n", name.c_str(), formatTime(sum.per_seed[0]).c_str(),
                  formatTime(sum.per_seed[1]).c_str(), 100.0 * sum.best_gap, sum.runs);
      std::fflush(stdout);
      summaries[name] = std::move(sum);
    }

    std::printf("\nratios (same run, same machine):\n");
    auto medianTime = [&](const std::string& n, int bar) {
      std::vector<double> t;
      for (const BarResult& b : summaries.at(n).per_seed[bar]) t.push_back(b.seconds);
      return median(t);
    };
    if (summaries.count("coc-rrtstar") && summaries.count("ompl-rrtstar")) {
      const double coc = medianTime("coc-rrtstar", 1), ompl = medianTime("ompl-rrtstar", 1);
      if (std::isfinite(coc) && std::isfinite(ompl))
        std::printf("  ompl-rrtstar / coc-rrtstar time to 2%%: %.1fx (target >= 20x)\n", ompl / coc);
      else if (std::isfinite(coc))
        std::printf("  ompl-rrtstar / coc-rrtstar time to 2%%: > %.1fx (ompl-rrtstar did not reach 2%% within %llu iterations; "
                    "its last budget took %.3f s)\n",
                    summaries.at("ompl-rrtstar").largest_budget_time / coc, static_cast<unsigned long long>(o.max_iterations),
                    summaries.at("ompl-rrtstar").largest_budget_time);
      else
        std::printf("  coc-rrtstar did not reach 2%% within %llu iterations (best gap %+.2f%%)\n",
                    static_cast<unsigned long long>(o.max_iterations), 100.0 * summaries.at("coc-rrtstar").best_gap);
    }
    if (summaries.count("astar-time")) {
      const PlannerSummary& a = summaries.at("astar-time");
      std::printf("  astar-time: gap %+.3f%% (target <= 0.5%%), compute %.4f s = %.3f of reference's %.3f s (target < 0.1)\n",
                  100.0 * a.best_gap, a.largest_budget_time, a.largest_budget_time / ref.compute_time, ref.compute_time);
    }
    return 0;
  });
}
