#include "usvplan/bench/tables.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <sstream>

#include <fmt/format.h>

#include "usvplan/core/error.hpp"
#include "usvplan/sim/parameter_catalog.hpp"
#include "usvplan/core/rng.hpp"
#include "usvplan/core/timer.hpp"
#include "usvplan/global/planner.hpp"
#include "usvplan/data/scenario_loader.hpp"
#include "usvplan/sim/simulator.hpp"

namespace usvplan::bench {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ---------------------------------------------------------------------------------------------
// The paper's figures (Tables 4-8 of the paper; docs/benchmarks.md). Planner names are ours:
// "RRT* algorithm" = rrtstar, "A* algorithm" = astar, "A* with B-spline curve" = astar-bspline,
// "COC-RRT* algorithm" / "Proposed algorithm" = coc-rrtstar (Tables 4, 5); Table 6's rows are
// the local planners (global coc-rrtstar); "RRT* with DWA" = rrtstar+dwa, "Proposed algorithm"
// = coc-rrtstar+proposed (Tables 7, 8).

struct PaperRow {
  int table;
  Endpoints pair;
  const char* planner;
  std::vector<std::pair<const char*, double>> figures;
};

const std::vector<PaperRow>& paperRows() {
  static const std::vector<PaperRow> rows = [] {
    const Endpoints t4{{-430, -346}, {355, 400}};
    const Endpoints t5a{{-94, -27}, {347, -451}}, t5b{{181, -419}, {-84, 103}}, t5c{{400, -400}, {-400, 400}};
    const Endpoints t6{{-410, -410}, {370, 370}};
    const Endpoints t7{{-410, -410}, {410, 410}};
    const Endpoints t8a{{-400, 400}, {400, -400}}, t8b{{450, 350}, {-400, -200}}, t8c{{-50, 400}, {50, -400}};
    auto g = [](int table, Endpoints p, const char* planner, double length, double time) {
      return PaperRow{table, p, planner, {{"path_length", length}, {"sailing_time", time}}};
    };
    auto s = [](int table, Endpoints p, const char* planner, double length, double time, double collisions,
                double compute) {
      return PaperRow{table, p, planner,
                      {{"path_length", length}, {"sailing_time", time}, {"collisions", collisions}, {"compute_time", compute}}};
    };
    std::vector<PaperRow> r = {
        g(4, t4, "rrtstar", 1288.1553, 118.5496),
        g(4, t4, "astar", 1375.7496, 101.9204),
        g(4, t4, "astar-bspline", 1310.2377, 97.0671),
        g(4, t4, "coc-rrtstar", 1291.4585, 90.2185),
        g(5, t5a, "rrtstar", 692.4512, 78.8482),
        g(5, t5a, "astar", 750.8269, 88.4003),
        g(5, t5a, "astar-bspline", 715.0733, 84.1908),
        g(5, t5a, "coc-rrtstar", 701.1358, 61.2596),
        g(5, t5b, "rrtstar", 672.1135, 72.2151),
        g(5, t5b, "astar", 724.7819, 71.4705),
        g(5, t5b, "astar-bspline", 690.2685, 68.0671),
        g(5, t5b, "coc-rrtstar", 683.6091, 58.5226),
        g(5, t5c, "rrtstar", 1298.2208, 120.2126),
        g(5, t5c, "astar", 1395.8702, 117.9479),
        g(5, t5c, "astar-bspline", 1329.4002, 112.3314),
        g(5, t5c, "coc-rrtstar", 1302.1548, 91.2158),
        // Table 6 gives planning time, path length and collisions only.
        {6, t6, "coc-rrtstar+dwa", {{"compute_time", 3.8498}, {"path_length", 1391.1518}, {"collisions", 3}}},
        {6, t6, "coc-rrtstar+dwa-colregs", {{"compute_time", 3.1821}, {"path_length", 1273.2949}, {"collisions", 0}}},
        {6, t6, "coc-rrtstar+dwa-dstar", {{"compute_time", 3.2157}, {"path_length", 1324.8153}, {"collisions", 0}}},
        {6, t6, "coc-rrtstar+proposed", {{"compute_time", 2.6543}, {"path_length", 1188.4486}, {"collisions", 0}}},
        s(7, t7, "rrtstar+dwa", 1319.1895, 121.0453, 1, 0.75112),
        s(7, t7, "coc-rrtstar+proposed", 1301.4933, 107.6377, 0, 0.75896),
        s(8, t8a, "rrtstar+dwa", 1277.9765, 67.1244, 1, 0.61845),
        s(8, t8a, "coc-rrtstar+proposed", 1262.1578, 57.0785, 0, 0.62048),
        s(8, t8b, "rrtstar+dwa", 1075.3998, 72.0058, 2, 0.66402),
        s(8, t8b, "coc-rrtstar+proposed", 1062.3233, 65.3064, 0, 0.66506),
        s(8, t8c, "rrtstar+dwa", 847.2039, 52.3108, 1, 0.74848),
        s(8, t8c, "coc-rrtstar+proposed", 830.8113, 42.9518, 0, 0.75201),
    };
    // The Table 4 pair is also a row group of our Table 5, and the Table 7 pair of our Table 8.
    for (const PaperRow& row : std::vector<PaperRow>(r)) {
      if (row.table == 4) r.push_back(PaperRow{5, row.pair, row.planner, row.figures});
      if (row.table == 7) r.push_back(PaperRow{8, row.pair, row.planner, row.figures});
    }
    return r;
  }();
  return rows;
}

bool samePair(const Endpoints& a, const Endpoints& b) { return a.start == b.start && a.goal == b.goal; }

double paperFigure(int table, const Endpoints& pair, const std::string& planner, const std::string& metric) {
  for (const PaperRow& row : paperRows())
    if (row.table == table && samePair(row.pair, pair) && planner == row.planner)
      for (const auto& [name, value] : row.figures)
        if (metric == name) return value;
  return kNaN;
}

// ---------------------------------------------------------------------------------------------
// Table layout

struct SummaryColumn {
  const char* metric;
  const char* title;
  int decimals;
  bool successful_runs_only;  ///< path length and sailing time: over runs that succeeded
  bool show_sd;
  double scale;               ///< printed value = scale * metric (gap as %)
};

const std::vector<SummaryColumn>& summaryColumns(int table) {
  // The columns both kinds of table have, each written once.
  static const SummaryColumn length{"path_length", "path length (m)", 1, true, true, 1.0};
  static const SummaryColumn time{"sailing_time", "sailing time (s)", 2, true, true, 1.0};
  static const SummaryColumn compute{"compute_time", "compute (s)", 3, false, false, 1.0};
  static const std::vector<SummaryColumn> global = {
      length, time, compute,
      {"iterations", "iterations", 0, false, false, 1.0},
      {"gap_to_reference", "gap to ref (%)", 2, true, true, 100.0},
  };
  static const std::vector<SummaryColumn> sim = {
      compute, length, time,
      {"collisions", "collisions", 2, false, true, 1.0},
      {"min_cpa", "min CPA (m)", 1, false, false, 1.0},
      {"compliance", "compliant (%)", 0, false, false, 100.0},
  };
  return simulatedTable(table) ? sim : global;
}

const std::vector<const char*>& paperMetrics(int table) {
  static const std::vector<const char*> global = {"path_length", "sailing_time"};
  static const std::vector<const char*> t6 = {"compute_time", "path_length", "collisions"};
  static const std::vector<const char*> t78 = {"path_length", "sailing_time", "collisions", "compute_time"};
  if (table == 6) return t6;
  return simulatedTable(table) ? t78 : global;
}

const char* paperTitle(const char* metric) {
  const std::string m = metric;
  if (m == "path_length") return "length";
  if (m == "sailing_time") return "time";
  if (m == "collisions") return "coll.";
  return "compute";
}

struct Stat {
  std::size_t n{0};
  double mean{kNaN};
  double sd{kNaN};
};

Stat statistics(const std::vector<double>& v) {
  Stat s;
  s.n = v.size();
  if (v.empty()) return s;
  double sum = 0.0;
  for (double x : v) sum += x;
  s.mean = sum / static_cast<double>(v.size());
  double ss = 0.0;
  for (double x : v) ss += (x - s.mean) * (x - s.mean);
  s.sd = v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : 0.0;  // sample sd; one run: 0
  return s;
}

struct Group {
  std::string pair;
  Endpoints endpoints;
  std::string planner;
  std::vector<const RunRecord*> runs;
};

/// Records grouped by (pair, planner) in job order (records from a merge arrive in any order).
std::vector<Group> groupRecords(int table, const std::vector<RunRecord>& records) {
  std::vector<const RunRecord*> sorted;
  for (const RunRecord& r : records)
    if (r.table == table) sorted.push_back(&r);
  std::stable_sort(sorted.begin(), sorted.end(), [](const RunRecord* a, const RunRecord* b) { return a->job < b->job; });
  std::vector<Group> groups;
  std::map<std::pair<std::string, std::string>, std::size_t> where;
  for (const RunRecord* r : sorted) {
    const auto key = std::make_pair(r->pair, r->planner);
    auto it = where.find(key);
    if (it == where.end()) {
      it = where.emplace(key, groups.size()).first;
      groups.push_back(Group{r->pair, r->endpoints, r->planner, {}});
    }
    groups[it->second].runs.push_back(r);
  }
  return groups;
}

Stat columnStat(const Group& g, const SummaryColumn& c) {
  std::vector<double> v;
  for (const RunRecord* r : g.runs) {
    if (c.successful_runs_only && !r->success) continue;
    const double x = r->metric(c.metric);
    if (std::isfinite(x)) v.push_back(x * c.scale);
  }
  return statistics(v);
}

std::string formatStat(const Stat& s, const SummaryColumn& c) {
  if (s.n == 0) return "-";
  if (!c.show_sd) return fmt::format("{:.{}f}", s.mean, c.decimals);
  return fmt::format("{:.{}f} ± {:.{}f}", s.mean, c.decimals, s.sd, c.decimals);
}

std::string tableTitle(int table) {
  switch (table) {
    case 4: return "Table 4: scene 1, global planners";
    case 5: return "Table 5: scene 1, global planners, four start/goal pairs";
    case 6: return "Table 6: scene 2, local planners (global: coc-rrtstar)";
    case 7: return "Table 7: scene 3, global + local planners";
    default: return "Table 8: scene 3, global + local planners, four start/goal pairs";
  }
}

/// Pads to `width` display columns (the ± sign is one column but two bytes).
std::string pad(const std::string& s, std::size_t width) {
  std::size_t cols = 0;
  for (unsigned char ch : s) cols += (ch & 0xC0) != 0x80;
  return cols >= width ? s + " " : s + std::string(width - cols, ' ');
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char ch : s) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

std::string csvNumber(double v) { return std::isfinite(v) ? fmt::format("{}", v) : std::string(); }

// ---------------------------------------------------------------------------------------------
// Running

std::vector<std::pair<std::string, double>> parameterValues(const ParamValues& values) {
  std::vector<std::pair<std::string, double>> out;
  for (const ParamInfo* info : allParameters()) out.emplace_back(info->name, effectiveValue(*info, values));
  return out;
}

double finiteOrNaN(double v) { return std::isfinite(v) ? v : kNaN; }

std::pair<std::string, std::string> splitGlobalLocal(const std::string& name) {
  const auto plus = name.find('+');
  if (plus == std::string::npos) return {"coc-rrtstar", name};  // table 6 style: a local planner alone
  return {name.substr(0, plus), name.substr(plus + 1)};
}

/// Unknown names: the registries' InputError under --planners.
void checkPlanners(int table, const std::vector<std::string>& planners) {
  for (const std::string& p : planners) {
    try {
      if (!simulatedTable(table)) {
        (void)globalPlannerRegistry().get(p);
        continue;
      }
      const auto [g, l] = splitGlobalLocal(p);
      (void)globalPlannerRegistry().get(g);
      (void)localPlannerRegistry().get(l);
    } catch (const InputError& e) {
      throw InputError("", "--planners", fmt::format("'{}': {}", p, e.problem()));
    }
  }
}

std::vector<std::string> resolvePlanners(int table, const TableOptions& o) {
  std::vector<std::string> planners = o.planners.empty() ? defaultPlanners(table) : o.planners;
  if (!simulatedTable(table) && planners.size() == 1 && planners[0] == "all") planners = globalPlannerNames();
  checkPlanners(table, planners);
  return planners;
}

Scenario loadTableScene(int table, const std::filesystem::path& dir) {
  const auto file = dir / tableScene(table);
  if (!std::filesystem::exists(file))
    throw InputError(file.string(), "", fmt::format("Table {} needs this scene file; pass --scenes DIR", table));
  return loadScenario(file);
}

PlanBudget budgetFor(const std::string& planner, const TableOptions& o) {
  PlanBudget b;
  if (o.iterations && !globalPlannerTraits(planner).deterministic) b.iterations = *o.iterations;
  return b;
}

/// What every record of a job says before its metrics: which table, job, scene, pair, planner
/// and seed, and how it ended.
RunRecord recordOf(int table, const Job& job, const std::string& scene, const Endpoints& e, bool success,
                   const std::string& message) {
  return {.table = table, .job = job.index, .scene = scene, .pair = pairLabel(e), .endpoints = e,
          .planner = job.planner, .seed = job.seed, .success = success, .message = message, .metrics = {},
          .params = {}};
}

/// Tables 4 and 5: the planners plan; `reference` runs once per pair (cached) for the gap.
class GlobalRunner {
 public:
  GlobalRunner(int table, const Scenario& scene, const std::vector<Endpoints>& pairs, const TableOptions& o)
      : table_(table), scene_(scene), pairs_(pairs), options_(o) {}

  RunRecord run(const Job& job) {
    const Endpoints& e = pairs_[job.pair];
    const Scenario& s = scenarioFor(job.pair);
    PlanResult result;
    if (job.planner == "reference") {
      result = reference(job.pair);
    } else {
      auto planner = makeGlobalPlanner(job.planner, s.params);
      PlanRequest request = voyagePlanRequest(s);
      request.budget = budgetFor(job.planner, options_);
      Rng rng(job.seed);
      result = planner->plan(request, rng);
    }
    const double ref_time = reference(job.pair).sailing_time;
    RunRecord r = recordOf(table_, job, s.name, e, result.feasible, result.message);
    r.metrics = {
        {"path_length", result.feasible ? result.path_length : kNaN},
        {"sailing_time", result.feasible ? finiteOrNaN(result.sailing_time) : kNaN},
        {"compute_time", result.compute_time},
        {"iterations", static_cast<double>(result.iterations)},
        {"tree_size", static_cast<double>(result.tree_size)},
        {"path_vertices", static_cast<double>(result.path.size())},
        {"reference_time", finiteOrNaN(ref_time)},
        {"gap_to_reference", result.feasible ? finiteOrNaN(result.sailing_time / ref_time - 1.0) : kNaN},
    };
    for (const auto& [name, value] : result.extra) r.metrics.emplace_back("extra." + name, finiteOrNaN(value));
    r.params = parameterValues(s.params);
    if (const auto it = budgetFor(job.planner, options_).iterations) r.params.emplace_back("budget.iterations", static_cast<double>(*it));
    return r;
  }

 private:
  const Scenario& scenarioFor(std::size_t pair) {
    auto it = scenes_.find(pair);
    if (it == scenes_.end())
      it = scenes_.emplace(pair, std::make_unique<Scenario>(scene_.withStartGoal(pairs_[pair].start, pairs_[pair].goal))).first;
    return *it->second;
  }

  const PlanResult& reference(std::size_t pair) {
    auto it = references_.find(pair);
    if (it == references_.end()) {
      const Scenario& s = scenarioFor(pair);
      auto planner = makeGlobalPlanner("reference", s.params);
      Rng rng(1);  // the reference draws nothing; a fixed generator keeps the cache honest anyway
      it = references_.emplace(pair, planner->plan(voyagePlanRequest(s), rng)).first;
    }
    return it->second;
  }

  int table_;
  const Scenario& scene_;
  const std::vector<Endpoints>& pairs_;
  const TableOptions& options_;
  std::map<std::size_t, std::unique_ptr<Scenario>> scenes_;
  std::map<std::size_t, PlanResult> references_;
};

/// Tables 6-8: one simulated voyage per job.
RunRecord simulateJob(int table, const Scenario& scene, const std::vector<Endpoints>& pairs, const Job& job,
                      const TableOptions& o) {
  const Endpoints& e = pairs[job.pair];
  const Scenario s = scene.withStartGoal(e.start, e.goal);
  const auto [global, local] = splitGlobalLocal(job.planner);
  SimOptions options;
  options.seed = job.seed;
  options.global_budget = budgetFor(global, o);
  const SimResult res = simulate(s, global, local, options);

  double min_cpa = kNaN, min_gap = kNaN;
  std::size_t judged = 0, compliant = 0;
  for (const EncounterRecord& enc : res.encounters) {
    if (!(enc.cpa >= min_cpa)) min_cpa = enc.cpa;
    if (enc.type != "none" && enc.type != "unclassified") {
      ++judged;
      compliant += enc.compliant ? 1 : 0;
    }
  }
  for (const auto& [ship, gap] : res.closest_ship_distance)
    if (!(gap >= min_gap)) min_gap = gap;

  RunRecord r = recordOf(table, job, s.name, e, res.reached_goal, res.message);
  r.metrics = {
      {"path_length", res.path_length},
      {"sailing_time", res.sailing_time},
      {"collisions", static_cast<double>(res.collisions)},
      {"compute_time", res.compute_time},
      {"global_compute_time", res.global_compute_time},
      {"local_compute_time", res.local_compute_time},
      {"min_cpa", min_cpa},
      {"min_gap", min_gap},
      {"encounters", static_cast<double>(judged)},
      {"compliance", judged > 0 ? static_cast<double>(compliant) / static_cast<double>(judged) : kNaN},
      {"replans", static_cast<double>(res.replans)},
      {"plan_sailing_time", finiteOrNaN(res.first_plan.sailing_time)},
  };
  r.params = parameterValues(s.params);
  if (const auto it = options.global_budget.iterations) r.params.emplace_back("budget.iterations", static_cast<double>(*it));
  return r;
}

void checkTable(int table) {
  const auto& known = tableNumbers();
  if (std::find(known.begin(), known.end(), table) == known.end())
    throw InputError("", "--table", fmt::format("unknown table {} (known: 4, 5, 6, 7, 8, all)", table));
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Public API

const std::vector<int>& tableNumbers() {
  static const std::vector<int> t = {4, 5, 6, 7, 8};
  return t;
}

bool simulatedTable(int table) { return table >= 6; }

std::string tableScene(int table) {
  checkTable(table);
  if (table <= 5) return "scene1-currents.yaml";
  if (table == 6) return "scene2-ships.yaml";
  return "scene3-dynamic.yaml";
}

std::vector<std::string> defaultPlanners(int table) {
  checkTable(table);
  if (table == 6) {  // the paper's four local planners, each after COC-RRT*
    std::vector<std::string> variants;
    for (const LocalPlannerEntry& e : localPlannerRegistry().entries())
      if (e.paper) variants.push_back("coc-rrtstar+" + e.name);
    return variants;
  }
  if (table >= 7) return {"rrtstar+dwa", "coc-rrtstar+proposed"};  // the paper's Tables 7-8 pair
  std::vector<std::string> own;  // usvplan's planners; the peers run on request
  for (const GlobalPlannerEntry& e : globalPlannerRegistry().entries())
    if (!e.traits().peer) own.push_back(e.name);
  return own;
}

bool deterministicPlanner(const std::string& name) {
  const auto plus = name.find('+');
  return globalPlannerTraits(plus == std::string::npos ? name : name.substr(0, plus)).deterministic;
}

std::string pairLabel(const Endpoints& e) {
  return fmt::format("({}, {}) -> ({}, {})", e.start.x, e.start.y, e.goal.x, e.goal.y);
}

Shard parseShard(const std::string& text) {
  const auto slash = text.find('/');
  Shard s;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    std::size_t used_i = 0, used_n = 0;
    s.index = std::stoi(text.substr(0, slash), &used_i);
    s.count = std::stoi(text.substr(slash + 1), &used_n);
    if (used_i != slash || used_n != text.size() - slash - 1) throw std::invalid_argument("trailing text");
  } catch (const std::exception&) {
    throw InputError("", "--shard", fmt::format("expected i/n (e.g. 0/4), got '{}'", text));
  }
  if (s.count < 1 || s.index < 0 || s.index >= s.count)
    throw InputError("", "--shard", fmt::format("need 0 <= i < n, got '{}'", text));
  return s;
}

double RunRecord::metric(const std::string& name) const {
  for (const auto& [n, v] : metrics)
    if (n == name) return v;
  return kNaN;
}

std::vector<Endpoints> tablePairs(int table, const std::filesystem::path& scenes_dir) {
  checkTable(table);
  const Scenario s = loadTableScene(table, scenes_dir);
  const Endpoints own{s.start.position, s.goal.position};
  switch (table) {
    case 5: return {{{-94, -27}, {347, -451}}, {{181, -419}, {-84, 103}}, {{400, -400}, {-400, 400}}, own};
    case 8: return {own, {{-400, 400}, {400, -400}}, {{450, 350}, {-400, -200}}, {{-50, 400}, {50, -400}}};
    default: return {own};
  }
}

std::vector<Job> tableJobs(int table, const TableOptions& options) {
  checkTable(table);
  if (options.runs < 1) throw InputError("", "--runs", "must be >= 1");
  const auto planners = resolvePlanners(table, options);
  const auto pairs = tablePairs(table, options.scenes_dir);
  std::vector<Job> jobs;
  for (std::size_t p = 0; p < pairs.size(); ++p)
    for (const std::string& planner : planners) {
      const int seeds = deterministicPlanner(planner) ? 1 : options.runs;
      for (int seed = 1; seed <= seeds; ++seed)
        jobs.push_back(Job{table, jobs.size(), p, planner, static_cast<std::uint64_t>(seed)});
    }
  return jobs;
}

std::vector<RunRecord> runTable(int table, const TableOptions& options) {
  const auto jobs = tableJobs(table, options);
  const auto pairs = tablePairs(table, options.scenes_dir);
  const Scenario scene = loadTableScene(table, options.scenes_dir);
  std::vector<const Job*> mine;
  for (const Job& j : jobs)
    if (static_cast<int>(j.index % static_cast<std::size_t>(options.shard.count)) == options.shard.index) mine.push_back(&j);

  std::vector<RunRecord> records;
  records.reserve(mine.size());
  GlobalRunner global(table, scene, pairs, options);
  for (const Job* j : mine) {
    records.push_back(simulatedTable(table) ? simulateJob(table, scene, pairs, *j, options) : global.run(*j));
    if (options.progress) options.progress(records.size(), mine.size());
  }
  return records;
}

std::string renderTable(int table, const std::vector<RunRecord>& records) {
  checkTable(table);
  const auto groups = groupRecords(table, records);
  const auto& columns = summaryColumns(table);
  const auto& paper = paperMetrics(table);
  std::string scene;
  for (const RunRecord& r : records)
    if (r.table == table) { scene = r.scene; break; }

  std::ostringstream out;
  out << tableTitle(table) << (scene.empty() ? "" : " (" + scene + ")") << '\n';
  if (groups.empty()) return out.str() + "  (no runs)\n";
  constexpr std::size_t kRunsWidth = 7, kColumnWidth = 19, kPaperWidth = 10;
  std::size_t planner_width = 24;  // widened to the longest name ("coc-rrtstar+dwa-colregs")
  for (const Group& g : groups) planner_width = std::max(planner_width, g.planner.size() + 4);
  std::string current_pair;
  for (const Group& g : groups) {
    if (g.pair != current_pair) {
      current_pair = g.pair;
      out << '\n' << g.pair;
      const double ref = g.runs.front()->metric("reference_time");
      if (std::isfinite(ref)) out << fmt::format("   reference {:.2f} s", ref);
      out << '\n' << pad("  planner", planner_width) << pad("ok", kRunsWidth);
      for (const SummaryColumn& c : columns) out << pad(c.title, kColumnWidth);
      for (const char* m : paper) out << pad(fmt::format("paper {}", paperTitle(m)), kPaperWidth + 2);
      out << '\n';
    }
    std::size_t ok = 0;
    for (const RunRecord* r : g.runs) ok += r->success ? 1 : 0;
    out << pad("  " + g.planner, planner_width) << pad(fmt::format("{}/{}", ok, g.runs.size()), kRunsWidth);
    for (const SummaryColumn& c : columns) out << pad(formatStat(columnStat(g, c), c), kColumnWidth);
    for (const char* m : paper) {
      const double v = paperFigure(table, g.endpoints, g.planner, m);
      out << pad(std::isfinite(v) ? fmt::format("{:.4f}", v) : std::string("-"), kPaperWidth + 2);
    }
    out << '\n';
  }
  double cpu = 0.0;
  std::size_t n = 0;
  for (const Group& g : groups)
    for (const RunRecord* r : g.runs) {
      cpu += r->metric("compute_time");
      ++n;
    }
  out << fmt::format("\n{} runs, {:.2f} s of planner CPU time; mean ± sample sd over the runs that succeeded "
                     "(path length, sailing time, gap), mean over all runs otherwise\n",
                     n, cpu);
  return out.str();
}

std::string tableCsv(int table, const std::vector<RunRecord>& records) {
  checkTable(table);
  const auto groups = groupRecords(table, records);
  const auto& columns = summaryColumns(table);
  const auto& paper = paperMetrics(table);
  std::ostringstream out;
  out << "table,scene,pair,planner,runs,successes";
  for (const SummaryColumn& c : columns) out << ',' << c.metric << "_mean," << c.metric << "_sd";
  for (const char* m : paper) out << ",paper_" << m;
  out << '\n';
  for (const Group& g : groups) {
    std::size_t ok = 0;
    for (const RunRecord* r : g.runs) ok += r->success ? 1 : 0;
    out << table << ',' << csvField(g.runs.front()->scene) << ',' << csvField(g.pair) << ',' << csvField(g.planner) << ','
        << g.runs.size() << ',' << ok;
    for (const SummaryColumn& c : columns) {
      // The CSV keeps SI units and fractions: undo the display scale.
      Stat s = columnStat(g, c);
      out << ',' << csvNumber(s.mean / c.scale) << ',' << csvNumber(s.sd / c.scale);
    }
    for (const char* m : paper) out << ',' << csvNumber(paperFigure(table, g.endpoints, g.planner, m));
    out << '\n';
  }
  return out.str();
}

// ---------------------------------------------------------------------------------------------
// JSON Lines

namespace {

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json namedNumbers(const std::vector<std::pair<std::string, double>>& values) {
  // An array of [name, value] keeps the recorded order (a JSON object would sort the keys).
  nlohmann::json a = nlohmann::json::array();
  for (const auto& [n, v] : values) a.push_back(nlohmann::json::array({n, number(v)}));
  return a;
}

}  // namespace

nlohmann::json toJson(const RunRecord& r) {
  nlohmann::json j;
  j["table"] = r.table;
  j["job"] = r.job;
  j["scene"] = r.scene;
  j["pair"] = r.pair;
  j["start"] = {r.endpoints.start.x, r.endpoints.start.y};
  j["goal"] = {r.endpoints.goal.x, r.endpoints.goal.y};
  j["planner"] = r.planner;
  j["seed"] = r.seed;
  j["success"] = r.success;
  j["message"] = r.message;
  j["metrics"] = namedNumbers(r.metrics);
  j["params"] = namedNumbers(r.params);
  return j;
}

RunRecord recordFromJson(const nlohmann::json& j, const std::string& source) {
  auto field = [&](const char* key) -> const nlohmann::json& {
    if (!j.is_object() || !j.contains(key)) throw InputError(source, key, "missing");
    return j.at(key);
  };
  auto vec = [&](const char* key) {
    const auto& v = field(key);
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
      throw InputError(source, key, "expected [x, y]");
    return Vec2{v[0].get<double>(), v[1].get<double>()};
  };
  auto named = [&](const char* key) {
    std::vector<std::pair<std::string, double>> out;
    const auto& a = field(key);
    if (!a.is_array()) throw InputError(source, key, "expected an array of [name, value]");
    for (const auto& e : a) {
      if (!e.is_array() || e.size() != 2 || !e[0].is_string() || !(e[1].is_number() || e[1].is_null()))
        throw InputError(source, key, "expected [name, number or null]");
      out.emplace_back(e[0].get<std::string>(), e[1].is_null() ? kNaN : e[1].get<double>());
    }
    return out;
  };
  try {
    RunRecord r;
    r.table = field("table").get<int>();
    r.job = field("job").get<std::size_t>();
    r.scene = field("scene").get<std::string>();
    r.pair = field("pair").get<std::string>();
    r.endpoints = {vec("start"), vec("goal")};
    r.planner = field("planner").get<std::string>();
    r.seed = field("seed").get<std::uint64_t>();
    r.success = field("success").get<bool>();
    r.message = field("message").get<std::string>();
    r.metrics = named("metrics");
    r.params = named("params");
    checkTable(r.table);
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source, "", std::string("malformed record: ") + e.what());
  }
}

std::string toJsonLines(const std::vector<RunRecord>& records) { return jsonLines(records); }

void forEachJsonLine(const std::filesystem::path& file,
                     const std::function<void(const nlohmann::json&, const std::string& where)>& line) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string(), "", "cannot open");
  std::string text;
  for (int n = 1; std::getline(in, text); ++n) {
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string where = fmt::format("{}:{}", file.string(), n);
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {  // parse_error, and out_of_range on a number overflow
      throw InputError(where, "", std::string("not JSON: ") + e.what());
    }
    line(j, where);
  }
}

std::vector<RunRecord> readJsonLines(const std::filesystem::path& file) {
  std::vector<RunRecord> out;
  forEachJsonLine(file, [&](const nlohmann::json& j, const std::string& where) { out.push_back(recordFromJson(j, where)); });
  return out;
}

std::filesystem::path findScenesDir(const std::optional<std::filesystem::path>& explicit_dir,
                                    const std::filesystem::path& executable) {
  namespace fs = std::filesystem;
  const char* probe = "scene1-currents.yaml";
  if (explicit_dir) {
    if (!fs::is_directory(*explicit_dir)) throw InputError("", "--scenes", fmt::format("'{}' is not a folder", explicit_dir->string()));
    if (!fs::exists(*explicit_dir / probe))
      throw InputError("", "--scenes", fmt::format("'{}' holds no {}", explicit_dir->string(), probe));
    return *explicit_dir;
  }
  std::vector<fs::path> candidates = {fs::current_path() / "scenarios"};
  if (!executable.empty()) {
    const fs::path dir = executable.parent_path();
    candidates.push_back(dir / ".." / "scenarios");
    candidates.push_back(dir / ".." / ".." / "scenarios");
    candidates.push_back(dir / ".." / "share" / "usvplan" / "scenarios");
  }
  std::string looked;
  for (const fs::path& c : candidates) {
    if (fs::exists(c / probe)) return c.lexically_normal();
    looked += (looked.empty() ? "" : ", ") + c.lexically_normal().string();
  }
  throw InputError("", "--scenes", fmt::format("no folder with {} found (looked in {}); pass --scenes DIR", probe, looked));
}

}  // namespace usvplan::bench
