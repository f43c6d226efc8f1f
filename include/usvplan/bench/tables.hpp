#pragma once
// The paper's Tables 4-8 as library code, so that `usvplan bench`, the benchmark programs and
// the Python module share one runner (docs/benchmarks.md).
//
//   table 4  scene 1, its own start -> goal, every global planner
//   table 5  scene 1, the paper's three Table 5 pairs and the Table 4 pair, every global planner
//   table 6  scene 2, coc-rrtstar + each local planner (dwa, dwa-colregs, dwa-dstar, proposed)
//   table 7  scene 3, its own start -> goal, rrtstar+dwa vs coc-rrtstar+proposed
//   table 8  scene 3, the Table 7 pair and the paper's three Table 8 pairs, the same two
//
// A table is a list of jobs (pair x planner x seed) in a fixed order; a shard i/n runs the jobs
// whose index is i modulo n, so shards run on different machines merge into the unsharded set.
// Every job becomes one RunRecord (one JSON Lines record); the printed table is computed from
// records only, so a merge of JSON Lines files prints what the unsharded run printed.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "usvplan/core/vec2.hpp"

namespace usvplan::bench {

/// The table numbers `usvplan bench --table` knows, in the order `all` runs them.
const std::vector<int>& tableNumbers();
/// True for tables 6-8 (they run the simulator), false for 4-5 (global planning only).
bool simulatedTable(int table);
/// The scene file a table reads (file name inside the scenes folder).
std::string tableScene(int table);
/// The planners a table runs when --planners is not given. Tables 4/5: usvplan's own global
/// planners (the OMPL peers with --planners all); tables 6-8: "global+local" names.
std::vector<std::string> defaultPlanners(int table);
/// Planners whose output does not depend on the seed: run once, reported with sd 0.
bool deterministicPlanner(const std::string& name);

struct Endpoints {
  Vec2 start, goal;
};
/// "(-94, -27) -> (347, -451)": how a pair is named in records and tables.
std::string pairLabel(const Endpoints& e);

struct Shard {
  int index{0};  ///< 0-based
  int count{1};
};
/// Parses "i/n" (0 <= i < n); throws InputError naming --shard otherwise.
Shard parseShard(const std::string& text);

struct TableOptions {
  std::filesystem::path scenes_dir;           ///< folder holding scene1-currents.yaml etc.
  int runs{20};                               ///< seeds 1..runs per (pair, planner)
  std::vector<std::string> planners;          ///< empty: defaultPlanners(table); "all": every registered global planner
  std::optional<std::uint64_t> iterations;    ///< iteration budget of the sampling planners (not the grid ones)
  Shard shard;
  /// Called after each finished job with (done, total) of this shard; for a progress bar.
  std::function<void(std::size_t done, std::size_t total)> progress;
};

struct Job {
  int table{0};
  std::size_t index{0};  ///< position in the unsharded job list
  std::size_t pair{0};   ///< index into the table's pairs
  std::string planner;   ///< global planner (4, 5) or "global+local" (6-8)
  std::uint64_t seed{1};
};

/// One run. Metrics are named numbers (NaN = no value, e.g. the sailing time of an infeasible
/// plan, or the min CPA of a run with no ships); the order is the order they were recorded in.
struct RunRecord {
  int table{0};
  std::size_t job{0};
  std::string scene;
  std::string pair;
  Endpoints endpoints;
  std::string planner;
  std::uint64_t seed{1};
  bool success{false};  ///< feasible plan (4, 5) / goal reached (6-8)
  std::string message;
  std::vector<std::pair<std::string, double>> metrics;
  std::vector<std::pair<std::string, double>> params;  ///< the planner parameters of the run

  /// NaN when the metric is absent.
  double metric(const std::string& name) const;
};

/// The pairs of a table, read from the scenario for its own start -> goal.
std::vector<Endpoints> tablePairs(int table, const std::filesystem::path& scenes_dir);
/// Every job of the table (unsharded), in the fixed order pair, planner, seed.
std::vector<Job> tableJobs(int table, const TableOptions& options);
/// Runs the shard's jobs and returns their records in job order. Throws InputError for an
/// unknown table, planner or a missing scene.
std::vector<RunRecord> runTable(int table, const TableOptions& options);

/// The table as text: per pair and planner mean ± sd of the paper's metrics, compute time,
/// iterations, gap to `reference` (tables 4, 5), and the paper's own figures labelled "paper".
std::string renderTable(int table, const std::vector<RunRecord>& records);
/// The same summary as CSV, one row per (pair, planner).
std::string tableCsv(int table, const std::vector<RunRecord>& records);

nlohmann::json toJson(const RunRecord& record);
/// Throws InputError naming `source` when a field is missing or has the wrong type.
RunRecord recordFromJson(const nlohmann::json& j, const std::string& source);
std::string toJsonLines(const std::vector<RunRecord>& records);
/// Records of any kind with a toJson() overload as JSON Lines: one compact object a line.
template <class Record>
std::string jsonLines(const std::vector<Record>& records) {
  std::string out;
  for (const Record& r : records) out += toJson(r).dump() + '\n';
  return out;
}
/// Calls `line(json, where)` for every non-blank line of a JSON Lines file, `where` being
/// "file:line" for messages; InputError when the file cannot be opened or a line is not JSON.
void forEachJsonLine(const std::filesystem::path& file,
                     const std::function<void(const nlohmann::json&, const std::string& where)>& line);
/// Reads every record of a JSON Lines file (blank lines skipped). Throws InputError with the
/// file name and line number for malformed input.
std::vector<RunRecord> readJsonLines(const std::filesystem::path& file);

/// Where the canonical scenes are: `explicit_dir` when given (must hold scene1-currents.yaml),
/// else the first of ./scenarios, <exe>/../scenarios, <exe>/../../scenarios,
/// <exe>/../share/usvplan/scenarios. Throws InputError listing where it looked.
std::filesystem::path findScenesDir(const std::optional<std::filesystem::path>& explicit_dir,
                                    const std::filesystem::path& executable);

}  // namespace usvplan::bench
