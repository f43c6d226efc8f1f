// usvplan bench [--table 4|5|6|7|8|all] [--runs N] [--out DIR] [--planners a,b,...] [--shard i/n]
//               [--iterations N] [--scenes DIR]
// usvplan bench --encounters [--set imazu|random|all] [--count N] [--seed S]
//               [--sensing perfect|realistic|both] [--model kinematic|3dof|both] [--local a,b,...]
//               [--global NAME] [--safety-domain M] [--shard i/n] [--out DIR] [--emit DIR] [--scenes DIR]
// usvplan bench --merge FILE.jsonl|DIR... [--out DIR]
// Reproduces the paper's Tables 4-8 (bench/tables.hpp): prints each table with the paper's own
// figures beside ours, and with --out writes DIR/tableN.{txt,csv,jsonl} (one JSON record per
// run). --shard i/n runs every n-th job and writes DIR/tableN.shard-i-of-n.*; --merge prints the
// tables of JSON Lines files (e.g. the shards') as one run would have; a folder stands for its
// *.shard-*-of-*.jsonl files. --encounters runs the encounter benchmark instead
// (bench/encounters.hpp, docs/encounters.md): DIR/encounters.{jsonl,md,csv,png}, sharded and
// merged the same way. A progress bar goes to stderr when it is a terminal.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <algorithm>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "commands.hpp"
#include "usvplan/bench/encounters.hpp"
#include "usvplan/bench/tables.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/core/timer.hpp"
#include "usvplan/study/encounters.hpp"
#include "usvplan/study/imazu.hpp"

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
  // --encounters
  bool encounters{false};
  std::string set{"imazu"};
  int count{1000};
  std::uint64_t seed{1};
  std::string sensing{"perfect"};
  std::string model{"kinematic"};
  std::string local{"proposed"};
  std::string global{"astar"};
  double safety_domain{50};
  std::string emit;
  std::vector<std::string> planner_params;  ///< --planner-param KEY=VALUE, repeatable
};

/// Options that belong to one mode only; given in the other they would be ignored silently.
const std::vector<std::string> kTableOnly = {"--table", "--runs", "--planners", "--iterations"};
const std::vector<std::string> kEncounterOnly = {"--set",   "--count",  "--seed",          "--sensing",
                                                 "--model", "--local", "--global", "--safety-domain", "--emit",
                                                 "--planner-param"};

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

/// A merge argument: a JSON Lines file, or a folder standing for its shard files.
std::vector<fs::path> mergeFiles(const std::vector<std::string>& args) {
  std::vector<fs::path> files;
  for (const std::string& a : args) {
    if (!fs::is_directory(a)) {
      files.emplace_back(a);
      continue;
    }
    std::vector<fs::path> shards;
    for (const auto& e : fs::directory_iterator(a)) {
      const std::string name = e.path().filename().string();
      if (e.is_regular_file() && name.find(".shard-") != std::string::npos && name.ends_with(".jsonl"))
        shards.push_back(e.path());
    }
    if (shards.empty()) throw InputError(a, "--merge", "the folder holds no *.shard-*-of-*.jsonl files");
    std::sort(shards.begin(), shards.end());
    files.insert(files.end(), shards.begin(), shards.end());
  }
  return files;
}

void writeEncounterOutputs(const fs::path& dir, const std::string& suffix, const std::vector<bench::EncounterRun>& runs,
                           const std::string& markdown) {
  const std::string stem = "encounters" + suffix;
  writeFile(dir / (stem + ".jsonl"), bench::encounterJsonLines(runs));
  writeFile(dir / (stem + ".md"), markdown);
  writeFile(dir / (stem + ".csv"), bench::encounterCsv(runs));
  bench::drawEncounterPicture(runs, (dir / (stem + ".png")).string());
}

int runMerge(const BenchOptions& o) {
  std::vector<bench::RunRecord> records;
  std::vector<bench::EncounterRun> encounter_runs;
  for (const fs::path& file : mergeFiles(o.merge)) {
    // Each line is one record: the paper's tables' or the encounter benchmark's.
    bench::forEachJsonLine(file, [&](const nlohmann::json& j, const std::string& where) {
      if (bench::isEncounterRecord(j))
        encounter_runs.push_back(bench::encounterRunFromJson(j, where));
      else
        records.push_back(bench::recordFromJson(j, where));
    });
  }
  if (records.empty() && encounter_runs.empty()) throw InputError("", "--merge", "the files hold no records");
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
  if (!encounter_runs.empty()) {
    const auto merged = bench::mergeEncounterRuns(std::move(encounter_runs));
    const std::string markdown = bench::encounterMarkdown(merged);
    std::cout << markdown;
    if (dir) writeEncounterOutputs(*dir, "", merged, markdown);
  }
  return 0;
}

/// "both" or a comma list of the known values.
std::vector<std::string> variants(const std::string& text, const std::vector<std::string>& known) {
  if (text == "both" || text == "all") return known;
  return splitList(text);
}

/// --emit DIR: the set's scenario files, each the text its runs simulate (with `--sensing
/// realistic` the sensing block and seed, with --planner-param the planner block), so a failed
/// run replays; one file per encounter, so one sensing variant.
int emitScenarios(const BenchOptions& o, const bench::EncounterBenchOptions& options) {
  if (options.sensing.size() != 1)
    throw InputError("", "--sensing", "--emit writes one file per encounter: give one sensing variant, perfect or realistic");
  const fs::path dir = outputDir(o.emit);
  std::size_t written = 0;
  for (const bench::EncounterJob& job : bench::encounterJobs(options)) {
    if (job.local != options.locals.front() || job.model != options.models.front()) continue;  // one per encounter
    const std::string name = job.set == "imazu" ? study::imazuName(static_cast<int>(job.encounter))
                                                : study::randomEncounter(options.seed, job.encounter).name;
    writeFile(dir / (name + ".yaml"), bench::encounterScenarioText(job, options));
    ++written;
  }
  std::cout << fmt::format("wrote {} scenario file(s) to {}{}\n", written, dir.string(),
                           options.sensing.front() == "realistic" ? " (with the realistic sensing block)" : "");
  return 0;
}

int runEncounters(const BenchOptions& o) {
  bench::EncounterBenchOptions options;
  options.set = o.set;
  options.count = o.count;
  options.seed = o.seed;
  options.sensing = variants(o.sensing, bench::sensingVariants());
  options.models = variants(o.model, bench::modelVariants());
  options.locals = splitList(o.local);
  options.global = o.global;
  options.safety_domain = o.safety_domain;
  for (const std::string& kv : o.planner_params) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == kv.size())
      throw InputError("", "--planner-param", fmt::format("expected KEY=VALUE, got '{}'", kv));
    options.planner_params.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
  }
  options.shard = bench::parseShard(o.shard);
  bench::checkEncounterOptions(options);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  options.imazu_dir = bench::findScenesDir(o.scenes.empty() ? std::nullopt : std::optional<fs::path>(o.scenes), exe) / "imazu";
  if (!o.emit.empty()) return emitScenarios(o, options);
  std::optional<fs::path> dir;
  if (!o.out.empty()) dir = outputDir(o.out);
  ProgressBar bar("encounters");
  options.progress = [&bar](std::size_t done, std::size_t total) { bar.update(done, total); };
  const Stopwatch watch;
  const auto runs = bench::runEncounterBench(options);
  const double wall = watch.wall();
  const std::string markdown = bench::encounterMarkdown(runs);
  std::cout << markdown;
  std::cout << fmt::format("\nencounters: {} runs in {:.2f} s wall{}\n", runs.size(), wall,
                           options.shard.count > 1 ? fmt::format(" (shard {})", o.shard) : "");
  const std::string suffix =
      options.shard.count > 1 ? fmt::format(".shard-{}-of-{}", options.shard.index, options.shard.count) : "";
  if (dir) writeEncounterOutputs(*dir, suffix, runs, markdown);
  return 0;
}

int runBench(const BenchOptions& o, const CLI::App& sub) {
  const auto given = [&](const std::vector<std::string>& names) {
    for (const std::string& n : names)
      if (sub.count(n) > 0) return n;
    return std::string();
  };
  if (!o.merge.empty()) {
    // --encounters may stay on the line (the records say which benchmark they are); the run's
    // own settings may not: the records say how they ran.
    if (const std::string n = given(kEncounterOnly); !n.empty())
      throw InputError("", n, "does not apply to --merge (the records say how they ran)");
    return runMerge(o);
  }
  if (o.encounters) {
    if (const std::string n = given(kTableOnly); !n.empty())
      throw InputError("", n, "belongs to the paper's tables, not to --encounters");
    return runEncounters(o);
  }
  if (const std::string n = given(kEncounterOnly); !n.empty()) throw InputError("", n, "needs --encounters");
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
  sub->add_option("--merge", opt->merge,
                  "Print (and with --out write) the tables of these JSON Lines files (a folder: its shard files)")
      ->expected(1, -1);
  sub->add_flag("--encounters", opt->encounters,
                "Run the encounter benchmark instead of the tables: Imazu problems and random encounters "
                "(docs/encounters.md)");
  sub->add_option("--set", opt->set, "Encounters: imazu (the 22 problems), random or all")->capture_default_str();
  sub->add_option("--count", opt->count, "Encounters: how many random encounters")->capture_default_str();
  sub->add_option("--seed", opt->seed, "Encounters: seed of the random encounters")->capture_default_str();
  sub->add_option("--sensing", opt->sensing, "Encounters: perfect, realistic or both")->capture_default_str();
  sub->add_option("--model", opt->model, "Encounters: kinematic, 3dof or both")->capture_default_str();
  sub->add_option("--local", opt->local, "Encounters: comma-separated local planners")->capture_default_str();
  sub->add_option("--global", opt->global, "Encounters: the (deterministic) global planner")->capture_default_str();
  sub->add_option("--safety-domain", opt->safety_domain, "Encounters: a pass closer than this (m, hull to hull) is a near miss")
      ->capture_default_str();
  sub->add_option("--emit", opt->emit, "Encounters: write the set's scenario files to DIR instead of running");
  sub->add_option("--planner-param", opt->planner_params,
                  "Encounters: KEY=VALUE, a planner parameter for every run (the scenario's `planner:` block); repeatable");
  return [opt, sub]() { return runBench(*opt, *sub); };
}

}  // namespace usvplan::cli
