// Time to quality on scene 1, or on any scenario (docs/benchmarks.md): for each global planner,
// the compute (CPU) time until its path sails within 5% and within 2% (or the --bars given) of
// `reference`'s, median over seeds, all planners in one run so the ratios compare like with like.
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
//                              [--pair sx,sy,gx,gy] [--scenario FILE] [--bars 5,2,1]
//                              [--variant LABEL=PLANNER:key=value,key=value ...]
//   --scenario: plan FILE's voyage instead of scene 1's (the archipelago: docs/real-data.md)
//   --bars:     the gaps to time, in percent of the reference's sailing time (default 5,2)
//   --variant:  one more row: PLANNER with these planner parameters over the scenario's (e.g.
//               the quick astar-time of docs/global-planners-grid.md); repeatable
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
#include "usvplan/sim/parameter_catalog.hpp"
#include "usvplan/sim/simulator.hpp"

namespace {

using namespace usvplan;
namespace fs = std::filesystem;

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Options {
  int seeds{5};
  std::uint64_t max_iterations{256000};
  std::vector<std::string> planners;
  std::optional<fs::path> scenes;
  std::optional<std::pair<Vec2, Vec2>> pair;
  std::optional<fs::path> scenario;
  std::vector<double> bars{0.05, 0.02};  ///< fractions, largest first
  struct Variant {
    std::string label, planner;
    std::vector<std::pair<std::string, double>> params;
  };
  std::vector<Variant> variants;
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
    else if (a == "--scenario") o.scenario = value();
    else if (a == "--bars") {
      o.bars.clear();
      for (const std::string& b : split(value(), ',')) o.bars.push_back(std::stod(b) / 100.0);
      std::sort(o.bars.rbegin(), o.bars.rend());
      if (o.bars.empty() || o.bars.back() <= 0.0) throw InputError("", "--bars", "expected positive percentages, e.g. 5,2,1");
    }
    else if (a == "--variant") {
      const std::string v = value();
      const auto eq = v.find('='), colon = v.find(':');
      if (eq == std::string::npos || colon == std::string::npos || colon < eq)
        throw InputError("", "--variant", "expected LABEL=PLANNER:key=value,key=value, got '" + v + "'");
      Options::Variant var{v.substr(0, eq), v.substr(eq + 1, colon - eq - 1), {}};
      for (const std::string& kv : split(v.substr(colon + 1), ',')) {
        const auto k = kv.find('=');
        const std::string key = kv.substr(0, k);
        const ParamInfo* info = findParameter(key);
        if (k == std::string::npos || !info) throw InputError("", "--variant", "unknown planner parameter '" + key + "'");
        const double x = std::stod(kv.substr(k + 1));
        if (const std::string why = paramProblem(*info, x); !why.empty()) throw InputError("", "--variant", key + ": " + why);
        var.params.emplace_back(key, x);
      }
      o.variants.push_back(std::move(var));
    } else if (a == "--pair") {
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
  std::vector<std::vector<BarResult>> per_seed;  ///< per bar, per seed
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
    Scenario scene = loadScenario(o.scenario ? *o.scenario : dir / "scene1-currents.yaml");
    const std::string label = o.scenario ? scene.name : std::string("scene 1");
    const std::size_t nbars = o.bars.size();
    if (o.pair) scene = scene.withStartGoal(o.pair->first, o.pair->second);
    const PlanRequest request = voyagePlanRequest(scene);

    Rng ref_rng(1);
    const PlanResult ref = makeGlobalPlanner("reference", scene.params)->plan(request, ref_rng);
    if (!ref.feasible) throw InfeasibleError("reference found no path: " + ref.message);
    std::printf("%s %s, reference: %.4f s sailing, %.3f s CPU\n", label.c_str(),
                bench::pairLabel({request.start, request.goal}).c_str(), ref.sailing_time, ref.compute_time);
    std::string bar_text;
    for (double b : o.bars) bar_text += fmt::format("{}{:g}% ({:.4f} s)", bar_text.empty() ? "" : ", ", 100.0 * b, ref.sailing_time * (1.0 + b));
    std::printf("bars: within %s of the reference; %d seeds, budgets 250 x 2^k up to %llu\n\n", bar_text.c_str(), o.seeds,
                static_cast<unsigned long long>(o.max_iterations));
    std::fflush(stdout);

    std::map<std::string, PlannerSummary> summaries;
    std::vector<Options::Variant> rows;
    for (const std::string& name : o.planners) rows.push_back({name, name, {}});
    rows.insert(rows.end(), o.variants.begin(), o.variants.end());
    for (const Options::Variant& row : rows) {
      const std::string& name = row.label;
      PlannerSummary sum;
      sum.name = name;
      sum.per_seed.resize(nbars);
      ParamValues params = scene.params;
      for (const auto& [key, x] : row.params) params.set(key, x);
      auto planner = makeGlobalPlanner(row.planner, params);
      if (bench::deterministicPlanner(row.planner)) {
        Rng rng(1);
        const PlanResult r = planner->plan(request, rng);
        const double gap = r.feasible ? r.sailing_time / ref.sailing_time - 1.0 : kInf;
        sum.best_gap = gap;
        sum.largest_budget_time = r.compute_time;
        sum.runs = 1;
        for (std::size_t b = 0; b < nbars; ++b) sum.per_seed[b].push_back(gap <= o.bars[b] ? BarResult{r.compute_time, 0} : BarResult{});
      } else {
        std::vector<double> last_times;
        for (int seed = 1; seed <= o.seeds; ++seed) {
          std::vector<BarResult> found(nbars);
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
            for (std::size_t b = 0; b < nbars; ++b)
              if (!std::isfinite(found[b].seconds) && gap <= o.bars[b]) found[b] = {res.compute_time, budget};
            if (std::isfinite(found.back().seconds)) break;
            // A planner that stopped short of its budget (rrt: first path) will not change with more.
            if (res.iterations < budget) break;
          }
          for (std::size_t b = 0; b < nbars; ++b) sum.per_seed[b].push_back(found[b]);
          last_times.push_back(last_time);
        }
        sum.largest_budget_time = median(last_times);
      }
      std::string line = fmt::format("{:<24}", name);
      for (std::size_t b = 0; b < nbars; ++b) line += fmt::format(" {:g}%: {:<32}", 100.0 * o.bars[b], formatTime(sum.per_seed[b]));
      std::printf("%s best gap %+.2f%%  (%zu runs)\n", line.c_str(), 100.0 * sum.best_gap, sum.runs);
      std::fflush(stdout);
      summaries[name] = std::move(sum);
    }

    std::printf("\nratios (same run, same machine):\n");
    auto medianTime = [&](const std::string& n, int bar) {
      std::vector<double> t;
      for (const BarResult& b : summaries.at(n).per_seed[bar]) t.push_back(b.seconds);
      return median(t);
    };
    const auto barIndex = [&](double bar) -> int {
      for (std::size_t b = 0; b < nbars; ++b)
        if (std::abs(o.bars[b] - bar) < 1e-12) return static_cast<int>(b);
      return -1;
    };
    // Issue 21's bar: the best of usvplan's planners within 1% sooner than OMPL's BIT* within 5%.
    if (const int b1 = barIndex(0.01), b5 = barIndex(0.05); b1 >= 0 && b5 >= 0 && summaries.count("ompl-bitstar")) {
      std::string best;
      double best_time = kInf;
      for (const auto& [n, sum] : summaries) {
        if (n.rfind("ompl-", 0) == 0) continue;
        std::vector<double> t;
        for (const BarResult& r : sum.per_seed[static_cast<std::size_t>(b1)]) t.push_back(r.seconds);
        if (const double m = median(t); m < best_time) best_time = m, best = n;
      }
      std::vector<double> t;
      for (const BarResult& r : summaries.at("ompl-bitstar").per_seed[static_cast<std::size_t>(b5)]) t.push_back(r.seconds);
      const double bit = median(t);
      if (best.empty()) std::printf("  no usvplan planner came within 1%% (ompl-bitstar to 5%%: %.4f s)\n", bit);
      else
        std::printf("  %s to 1%%: %.4f s; ompl-bitstar to 5%%: %s (target: the first sooner)\n", best.c_str(), best_time,
                    std::isfinite(bit) ? fmt::format("{:.4f} s, ratio {:.2f}", bit, bit / best_time).c_str() : "not reached");
    }
    if (barIndex(0.02) == 1 && summaries.count("coc-rrtstar") && summaries.count("ompl-rrtstar")) {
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
