// usvplan bench [--table 4|5|6|7|8|all] [--runs N] [--out DIR] [--planners a,b,...] [--shard i/n]
//               [--iterations N] [--scenes DIR]
// usvplan bench --merge FILE.jsonl... [--out DIR]
// Reproduces the paper's Tables 4-8 (bench/tables.hpp): prints each table with the paper's own
// figures beside ours, and with --out writes DIR/tableN.{txt,csv,jsonl} (one JSON record per
// run). --shard i/n runs every n-th job and writes DIR/tableN.shard-i-of-n.*; --merge prints the
// tables of JSON Lines files (e.g. the shards') as one run would have. A progress bar goes to
// stderr when it is a terminal.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "commands.hpp"
#include "usvplan/bench/tables.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/core/timer.hpp"

namespace usvplan::cli {
namespace {

namespace fs = std::filesystem;

struct BenchOptions {
  std::string table{"all"};
  int runs{20};
  std::string out;
  std::string planners;
  std::string shard{"0/1"};
  std::optional<std::uint64_t> iterations;
  std::string scenes;
  std::vector<std::string> merge;
};

std::vector<int> parseTables(const std::string& text) {
  if (text == "all") return bench::tableNumbers();
  for (int t : bench::tableNumbers())
    if (text == std::to_string(t)) return {t};
  throw InputError("", "--table", fmt::format("expected 4, 5, 6, 7, 8 or all, got '{}'", text));
}

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

void writeFile(const fs::path& file, const std::string& text) {
  std::ofstream out(file);
  if (!out) throw InputError("", "--out", "cannot open " + file.string() + " for writing");
  out << text;
  if (!out) throw InputError("", "--out", "could not write " + file.string());
}

fs::path outputDir(const std::string& out) {
  const fs::path dir(out);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) throw InputError("", "--out", fmt::format("cannot create folder '{}'", out));
  return dir;
}

/// Writes tableN.{txt,csv,jsonl} (with a shard suffix when sharded).
void writeOutputs(const fs::path& dir, int table, const std::string& suffix, const std::string& text,
                  const std::vector<bench::RunRecord>& records) {
  const std::string stem = fmt::format("table{}{}", table, suffix);
  writeFile(dir / (stem + ".txt"), text);
  writeFile(dir / (stem + ".csv"), bench::tableCsv(table, records));
  writeFile(dir / (stem + ".jsonl"), bench::toJsonLines(records));
}

/// "[#########           ] 45/100" on stderr, redrawn in place; only on a terminal.
class ProgressBar {
 public:
  explicit ProgressBar(std::string label) : label_(std::move(label)), enabled_(isatty(STDERR_FILENO) == 1) {}
  ~ProgressBar() {
    if (enabled_ && drawn_) std::cerr << "\r\033[K" << std::flush;
  }
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;
  void update(std::size_t done, std::size_t total) {
    if (!enabled_ || total == 0) return;
    constexpr std::size_t kWidth = 30;
    const std::size_t filled = done * kWidth / total;
    std::cerr << '\r' << label_ << " [" << std::string(filled, '#') << std::string(kWidth - filled, ' ') << "] " << done
              << '/' << total << std::flush;
    drawn_ = true;
  }

 private:
  std::string label_;
  bool enabled_;
  bool drawn_{false};
};

int runMerge(const BenchOptions& o) {
  std::vector<bench::RunRecord> records;
  for (const std::string& file : o.merge) {
    auto part = bench::readJsonLines(file);
    records.insert(records.end(), part.begin(), part.end());
  }
  // The same job in two files (a shard merged twice) would count twice: refuse it.
  std::map<std::pair<int, std::size_t>, std::string> seen;
  for (const bench::RunRecord& r : records) {
    const auto [it, fresh] = seen.emplace(std::make_pair(r.table, r.job), r.planner);
    if (!fresh) throw InputError("", "--merge", fmt::format("table {} job {} appears twice", r.table, r.job));
  }
  std::optional<fs::path> dir;
  if (!o.out.empty()) dir = outputDir(o.out);
  for (int table : bench::tableNumbers()) {
    std::vector<bench::RunRecord> mine;
    for (const bench::RunRecord& r : records)
      if (r.table == table) mine.push_back(r);
    if (mine.empty()) continue;
    const std::string text = bench::renderTable(table, mine);
    std::cout << text << '\n';
    if (dir) writeOutputs(*dir, table, "", text, mine);
  }
  if (records.empty()) throw InputError("", "--merge", "the files hold no records");
  return 0;
}

int runBench(const BenchOptions& o) {
  if (!o.merge.empty()) return runMerge(o);
  bench::TableOptions options;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  options.scenes_dir = bench::findScenesDir(o.scenes.empty() ? std::nullopt : std::optional<fs::path>(o.scenes), exe);
  options.runs = o.runs;
  options.planners = splitList(o.planners);
  options.iterations = o.iterations;
  options.shard = bench::parseShard(o.shard);
  if (o.iterations && *o.iterations == 0) throw InputError("", "--iterations", "must be > 0");
  const auto tables = parseTables(o.table);
  std::optional<fs::path> dir;
  if (!o.out.empty()) dir = outputDir(o.out);
  const std::string suffix =
      options.shard.count > 1 ? fmt::format(".shard-{}-of-{}", options.shard.index, options.shard.count) : "";
  for (const auto& p : options.planners)
    if (p == "all" && options.planners.size() > 1) throw InputError("", "--planners", "'all' stands alone");

  for (int table : tables) {
    // --planners names global planners for tables 4/5 and global+local pairs for 6-8: with
    // --table all a list meant for one kind is applied only to the tables of that kind.
    bench::TableOptions t = options;
    if (tables.size() > 1 && !t.planners.empty()) {
      const bool sim_names = t.planners.front().find('+') != std::string::npos;
      if (sim_names != bench::simulatedTable(table)) t.planners.clear();
    }
    ProgressBar bar(fmt::format("table {}", table));
    t.progress = [&bar](std::size_t done, std::size_t total) { bar.update(done, total); };
    const Stopwatch watch;
    const auto records = bench::runTable(table, t);
    const double wall = watch.wall();
    const std::string text = bench::renderTable(table, records);
    std::cout << text;
    std::cout << fmt::format("table {}: {} runs in {:.2f} s wall{}\n\n", table, records.size(), wall,
                             options.shard.count > 1 ? fmt::format(" (shard {})", o.shard) : "");
    std::cout << std::flush;
    if (dir) writeOutputs(*dir, table, suffix, text, records);
  }
  return 0;
}

}  // namespace

Runner registerBench(CLI::App& app) {
  auto* sub = app.add_subcommand("bench", "Reproduce the paper's Tables 4-8 (docs/benchmarks.md)");
  auto opt = std::make_shared<BenchOptions>();
  sub->add_option("--table", opt->table, "Which table: 4, 5, 6, 7, 8 or all")->capture_default_str();
  sub->add_option("--runs", opt->runs, "Seeds per (pair, planner); deterministic planners run once")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000000));
  sub->add_option("--out", opt->out, "Write DIR/tableN.txt, .csv (summary) and .jsonl (one record per run)");
  sub->add_option("--planners", opt->planners,
                  "Comma-separated planners instead of the table's (tables 4/5: global planners or 'all'; "
                  "6-8: global+local, e.g. rrtstar+dwa)");
  sub->add_option("--shard", opt->shard, "Run only jobs i, i+n, i+2n, ... (0-based i/n); merge with --merge");
  sub->add_option("--iterations", opt->iterations, "Iteration budget of the sampling planners (default: theirs)");
  sub->add_option("--scenes", opt->scenes, "Folder with scene1-currents.yaml etc. (default: found near the program)");
  sub->add_option("--merge", opt->merge, "Print (and with --out write) the tables of these JSON Lines files")
      ->expected(1, -1);
  return [opt]() { return runBench(*opt); };
}

}  // namespace usvplan::cli
