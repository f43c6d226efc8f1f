// usvplan robust [--count N] [--seed S] [--first I] [--planners a,b] [--locals x,y] [--out DIR]
// The robustness runner (docs/reliability.md): random scenarios through every planner, each
// result checked against planner-independent invariants. Prints a summary; exits 3 when any
// invariant is violated (a bug in usvplan), 0 otherwise. With --out, DIR/violations.jsonl holds
// one record per violation with the scenario's YAML, and DIR/scenario-<i>.yaml each offending
// scenario, ready for `usvplan plan` / `usvplan simulate`.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "commands.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/study/robust.hpp"

namespace usvplan::cli {
namespace {

struct RobustCliOptions {
  std::uint64_t count{100};
  std::uint64_t seed{1};
  std::uint64_t first{0};
  std::string planners, locals;
  std::uint64_t reference_every{10};
  std::uint64_t simulate_every{3};
  std::uint64_t iterations{1500};
  double time_limit{5.0};
  std::string out;
};

std::vector<std::string> splitList(const std::string& list, const char* option) {
  std::vector<std::string> names;
  if (list.empty()) return names;
  std::stringstream in(list);
  std::string name;
  while (std::getline(in, name, ',')) {
    if (name.empty()) throw InputError("", option, fmt::format("empty name in '{}'", list));
    names.push_back(name);
  }
  return names;
}

int runRobust(const RobustCliOptions& o) {
  if (!(o.time_limit > 0.0 && std::isfinite(o.time_limit)))
    throw InputError("", "--time-limit", "must be a positive number of seconds");
  study::RobustOptions ro;
  ro.seed = o.seed;
  ro.count = o.count;
  ro.first = o.first;
  ro.planners = splitList(o.planners, "--planners");
  ro.locals = splitList(o.locals, "--locals");
  ro.reference_every = o.reference_every;
  ro.simulate_every = o.simulate_every;
  ro.sampling_iterations = o.iterations;
  ro.time_limit = o.time_limit;
  if (isatty(STDERR_FILENO))
    ro.progress = [](std::uint64_t done, std::uint64_t total, std::size_t bad) {
      std::cerr << fmt::format("\r\33[2Krobust: scenario {}/{}, {} violation{}", done, total, bad, bad == 1 ? "" : "s")
                << (done == total ? "\n" : "") << std::flush;
    };
  const study::RobustSummary s = study::runRobustness(ro);

  std::cout << fmt::format("robust: seed {}, scenarios {}..{}\n", o.seed, o.first, o.first + o.count - 1);
  std::cout << fmt::format("  scenarios   {} ({} refused by the loader, as generated)\n", s.scenarios, s.refused);
  std::cout << fmt::format("  runs        {} ({} plans: {} feasible, {} infeasible; {} simulations: {} reached the goal)\n",
                           s.runs(), s.plan_runs, s.feasible_plans, s.infeasible_plans, s.sim_runs, s.goals_reached);
  if (s.time_limit_stops > 0)
    std::cout << fmt::format("  {} plan{} stopped by the {} s CPU safety net: those results depend on this machine\n",
                             s.time_limit_stops, s.time_limit_stops == 1 ? "" : "s", o.time_limit);
  std::cout << fmt::format("  CPU         {:.1f} s:", s.cpu_seconds);
  for (const auto& [run, cpu] : s.cpu_by_run) std::cout << fmt::format(" {} {:.1f}", run, cpu);
  std::cout << '\n';
  std::cout << fmt::format("  violations  {}\n", s.violations.size());
  for (const auto& [kind, n] : s.by_kind) std::cout << fmt::format("    {:<28} {}\n", kind, n);
  std::size_t shown = 0;
  for (const auto& v : s.violations) {
    if (shown++ == 10) {
      std::cout << fmt::format("    ... and {} more\n", s.violations.size() - 10);
      break;
    }
    std::cout << fmt::format("    scenario {} [{}] {}: {}\n", v.index, v.violation.run, v.violation.kind, v.violation.detail);
  }

  if (!o.out.empty()) {
    const std::filesystem::path dir(o.out);
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    std::ofstream jsonl(dir / "violations.jsonl");
    if (!jsonl) throw InputError("", "--out", "cannot write " + (dir / "violations.jsonl").string());
    std::set<std::uint64_t> written;
    for (const auto& v : s.violations) {
      jsonl << study::violationToJson(o.seed, v).dump() << '\n';
      if (written.insert(v.index).second) std::ofstream(dir / fmt::format("scenario-{}.yaml", v.index)) << v.yaml;
    }
    std::cout << fmt::format("wrote {} ({} record{})\n", (dir / "violations.jsonl").string(), s.violations.size(),
                             s.violations.size() == 1 ? "" : "s");
  }
  return s.violations.empty() ? 0 : 3;
}

}  // namespace

Runner registerRobust(CLI::App& app) {
  auto opt = std::make_shared<RobustCliOptions>();
  CLI::App* sub = app.add_subcommand("robust", "Robustness runner: random scenarios through every planner, invariants checked");
  sub->add_option("--count", opt->count, "Number of scenarios")->capture_default_str()->check(CLI::Range(1, 10000000));
  sub->add_option("--seed", opt->seed, "Seed: the same seed generates the same scenarios")->capture_default_str();
  sub->add_option("--first", opt->first, "First scenario index (replay scenario I alone: --first I --count 1)")
      ->capture_default_str();
  sub->add_option("--planners", opt->planners, "Global planners, comma-separated (default: all but reference)");
  sub->add_option("--locals", opt->locals, "Local planners for the simulations, comma-separated (default: all)");
  sub->add_option("--reference-every", opt->reference_every, "Also run reference on every k-th scenario (0: never)")
      ->capture_default_str();
  sub->add_option("--simulate-every", opt->simulate_every, "Simulate every k-th valid scenario (0: never)")
      ->capture_default_str();
  sub->add_option("--iterations", opt->iterations, "Iteration budget of the sampling planners")
      ->capture_default_str()
      ->check(CLI::Range(static_cast<std::uint64_t>(1), static_cast<std::uint64_t>(100000000)));
  sub->add_option("--time-limit", opt->time_limit, "CPU s per plan (a safety net)")->capture_default_str();
  sub->add_option("--out", opt->out, "Write DIR/violations.jsonl and DIR/scenario-<i>.yaml of each offending scenario");
  return [opt] { return runRobust(*opt); };
}

}  // namespace usvplan::cli
