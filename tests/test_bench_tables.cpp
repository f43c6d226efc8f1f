// The table runner behind `usvplan bench` (bench/tables.hpp) on tiny scenes and budgets: the job
// list, the records' fields, sharding, JSON Lines round trips, merging and the printed table.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>
#include <string>

#include "small_scene.hpp"
#include "usvplan/bench/tables.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/sim/parameter_catalog.hpp"
#include "usvplan/global/planner.hpp"

namespace usvplan::bench {
namespace {

namespace fs = std::filesystem;

// A 300 m scene 1 with coarse grids, so the reference and A* take milliseconds.
const std::string kTinyScene1 = test_support::smallSceneYaml(
    {.name = "tiny-scene1",
     .start = "{position: [-120, -100], heading: 0.7}",
     .goal = "{position: [120, 110], tolerance: 5}",
     .eddy = "{center: [40, -40], a: [150, 150], core_radius: 40}",
     .island = "[[-30, -10], [10, -30], [30, 10], [-10, 30]]",
     .extra = "planner: {grid_resolution: 10, reference_resolution: 10, rrt_iterations: 200}\n"});

// A 300 m scene 3: a time-varying eddy, one island, one crossing ship.
const std::string kTinyScene3 = test_support::smallSceneYaml(
    {.name = "tiny-scene3",
     .start = "{position: [-120, -120], heading: 0.785}",
     .goal = "{position: [120, 120], tolerance: 10}",
     .eddy = "{center: [50, -50], a: [100, 100], core_radius: 40}",
     .island = "[[-60, 20], [-40, 20], [-40, 40], [-60, 40]]",
     .current_extra = "  variation: {center_jitter: 5, peak_speed: [0, 3], period: 5, seed: 3}\n",
     .extra = "ships:\n  - {name: TS1, radius: 5, start: [100, -60], velocity: [-5, 0]}\n"
              "planner: {grid_resolution: 10, reference_resolution: 10, rrt_iterations: 200, sim_time_limit: 120}\n"});

class BenchTablesTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::temp_directory_path() / fs::path("usvplan-bench-tables-" + std::to_string(::getpid())));
    fs::create_directories(*dir_);
    std::ofstream(*dir_ / "scene1-currents.yaml") << kTinyScene1;
    std::ofstream(*dir_ / "scene3-dynamic.yaml") << kTinyScene3;
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
  }
  static TableOptions tiny() {
    TableOptions o;
    o.scenes_dir = *dir_;
    o.runs = 2;
    o.iterations = 150;
    return o;
  }
  static const std::vector<RunRecord>& table4() {
    static const std::vector<RunRecord> records = runTable(4, tiny());
    return records;
  }
  static fs::path* dir_;
};
fs::path* BenchTablesTest::dir_ = nullptr;

bool sameNumber(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

/// Equal in everything a seed determines (compute times depend on the machine).
void expectSameRun(const RunRecord& a, const RunRecord& b) {
  EXPECT_EQ(a.table, b.table);
  EXPECT_EQ(a.job, b.job);
  EXPECT_EQ(a.scene, b.scene);
  EXPECT_EQ(a.pair, b.pair);
  EXPECT_EQ(a.planner, b.planner);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.success, b.success);
  ASSERT_EQ(a.metrics.size(), b.metrics.size()) << a.planner;
  for (std::size_t i = 0; i < a.metrics.size(); ++i) {
    EXPECT_EQ(a.metrics[i].first, b.metrics[i].first);
    if (a.metrics[i].first.find("compute") != std::string::npos) continue;
    EXPECT_TRUE(sameNumber(a.metrics[i].second, b.metrics[i].second))
        << a.planner << " seed " << a.seed << " " << a.metrics[i].first << ": " << a.metrics[i].second << " vs "
        << b.metrics[i].second;
  }
  EXPECT_EQ(a.params, b.params);
}

TEST_F(BenchTablesTest, JobsRunDeterministicPlannersOnceAndSamplingPlannersPerSeed) {
  TableOptions o = tiny();
  o.planners = {"astar", "rrt", "reference"};
  const auto jobs = tableJobs(4, o);
  ASSERT_EQ(jobs.size(), 4u);  // astar x1, rrt x2, reference x1
  EXPECT_EQ(jobs[0].planner, "astar");
  EXPECT_EQ(jobs[1].planner, "rrt");
  EXPECT_EQ(jobs[1].seed, 1u);
  EXPECT_EQ(jobs[2].seed, 2u);
  EXPECT_EQ(jobs[3].planner, "reference");
  for (std::size_t i = 0; i < jobs.size(); ++i) EXPECT_EQ(jobs[i].index, i);
  EXPECT_TRUE(deterministicPlanner("astar-time"));
  EXPECT_FALSE(deterministicPlanner("coc-rrtstar"));
  EXPECT_FALSE(deterministicPlanner("coc-rrtstar+proposed"));

  o.planners = {"no-such-planner"};
  EXPECT_THROW(tableJobs(4, o), InputError);
  o.planners = {"rrtstar+warp-drive"};
  EXPECT_THROW(tableJobs(7, o), InputError);
  EXPECT_THROW(tableJobs(9, tiny()), InputError);
}

TEST_F(BenchTablesTest, DefaultPlannersAreTheOwnGlobalPlannersAndThePaperPairs) {
  const auto own = defaultPlanners(4);
  for (const auto& n : own) EXPECT_NE(n.rfind("ompl-", 0), 0u) << n;
  for (const char* n : {"astar", "astar-bspline", "astar-time", "rrt", "rrtstar", "coc-rrtstar", "reference"})
    EXPECT_NE(std::find(own.begin(), own.end(), n), own.end()) << n;
  EXPECT_EQ(defaultPlanners(7), (std::vector<std::string>{"rrtstar+dwa", "coc-rrtstar+proposed"}));
  EXPECT_EQ(defaultPlanners(6).size(), 4u);
}

TEST_F(BenchTablesTest, RecordsCarryEveryField) {
  const auto& records = table4();
  const auto expected_jobs = tableJobs(4, tiny()).size();
  ASSERT_EQ(records.size(), expected_jobs);
  std::set<std::string> planners;
  for (const RunRecord& r : records) {
    planners.insert(r.planner);
    EXPECT_EQ(r.table, 4);
    EXPECT_EQ(r.scene, "tiny-scene1");
    EXPECT_EQ(r.pair, "(-120, -100) -> (120, 110)");
    EXPECT_EQ(r.endpoints.start, Vec2(-120, -100));
    EXPECT_GE(r.seed, 1u);
    EXPECT_TRUE(r.success) << r.planner << ": " << r.message;
    for (const char* m : {"path_length", "sailing_time", "compute_time", "iterations", "tree_size", "reference_time",
                          "gap_to_reference"})
      EXPECT_TRUE(std::isfinite(r.metric(m))) << r.planner << " " << m;
    EXPECT_NEAR(r.metric("gap_to_reference"), r.metric("sailing_time") / r.metric("reference_time") - 1.0, 1e-12);
    // Every parameter, under its scenario-file name.
    for (const ParamInfo* info : allParameters()) {
      const bool found = std::any_of(r.params.begin(), r.params.end(), [&](const auto& p) { return p.first == info->name; });
      EXPECT_TRUE(found) << info->name;
    }
    if (!deterministicPlanner(r.planner)) {
      ASSERT_FALSE(r.params.empty());
      EXPECT_EQ(r.params.back(), (std::pair<std::string, double>{"budget.iterations", 150.0}));
    }
    if (r.planner == "reference") {
      EXPECT_EQ(r.metric("gap_to_reference"), 0.0);
    }
  }
  EXPECT_EQ(planners.size(), defaultPlanners(4).size());
  // The scene's `planner:` overrides are what the records report.
  const auto& params = records.front().params;
  const auto grid = std::find_if(params.begin(), params.end(), [](const auto& p) { return p.first == "grid_resolution"; });
  ASSERT_NE(grid, params.end());
  EXPECT_EQ(grid->second, 10.0);
}

TEST_F(BenchTablesTest, ShardsMergeIntoTheUnshardedSet) {
  TableOptions o = tiny();
  o.shard = {0, 2};
  auto merged = runTable(4, o);
  o.shard = {1, 2};
  const auto second = runTable(4, o);
  for (const RunRecord& r : merged) EXPECT_EQ(r.job % 2, 0u);
  for (const RunRecord& r : second) EXPECT_EQ(r.job % 2, 1u);
  merged.insert(merged.end(), second.begin(), second.end());
  std::sort(merged.begin(), merged.end(), [](const auto& a, const auto& b) { return a.job < b.job; });
  const auto& whole = table4();
  ASSERT_EQ(merged.size(), whole.size());
  for (std::size_t i = 0; i < whole.size(); ++i) expectSameRun(merged[i], whole[i]);
}

TEST_F(BenchTablesTest, JsonLinesRoundTripAndMergeReproduceTheTable) {
  const auto& records = table4();
  const fs::path a = *dir_ / "part-a.jsonl", b = *dir_ / "part-b.jsonl";
  // Split the records over two files, the second first: a merge must not depend on file order.
  std::vector<RunRecord> odd, even;
  for (const RunRecord& r : records) (r.job % 2 ? odd : even).push_back(r);
  std::ofstream(a) << toJsonLines(odd);
  std::ofstream(b) << "\n" << toJsonLines(even);  // a blank line is skipped
  auto back = readJsonLines(b);
  const auto more = readJsonLines(a);
  back.insert(back.end(), more.begin(), more.end());
  ASSERT_EQ(back.size(), records.size());
  EXPECT_EQ(renderTable(4, back), renderTable(4, records));
  EXPECT_EQ(tableCsv(4, back), tableCsv(4, records));
  for (const RunRecord& r : back) {
    const auto original = std::find_if(records.begin(), records.end(), [&](const auto& x) { return x.job == r.job; });
    ASSERT_NE(original, records.end());
    expectSameRun(r, *original);
    EXPECT_EQ(r.metric("compute_time"), original->metric("compute_time"));  // doubles survive JSON exactly
  }
}

TEST_F(BenchTablesTest, TableShowsEveryPlannerWithMeanAndSd) {
  const std::string text = renderTable(4, table4());
  for (const std::string& p : defaultPlanners(4)) EXPECT_NE(text.find("  " + p + " "), std::string::npos) << p;
  EXPECT_NE(text.find("±"), std::string::npos);
  EXPECT_NE(text.find("paper length"), std::string::npos);
  EXPECT_NE(text.find("reference "), std::string::npos);
  EXPECT_NE(text.find("2/2"), std::string::npos);  // a sampling planner: 2 runs, both feasible
  EXPECT_NE(text.find("1/1"), std::string::npos);  // a deterministic one: run once
  const std::string csv = tableCsv(4, table4());
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), static_cast<long>(defaultPlanners(4).size() + 1));
}

TEST(BenchTables, PrintsThePapersFiguresBesideOurs) {
  // Synthetic records on the paper's own pairs: the table shows Table 4's and Table 5's figures.
  auto record = [](int table, std::size_t job, Endpoints e, const char* planner, double length, double time) {
    RunRecord r;
    r.table = table;
    r.job = job;
    r.scene = "scene1-currents";
    r.pair = pairLabel(e);
    r.endpoints = e;
    r.planner = planner;
    r.success = true;
    r.metrics = {{"path_length", length}, {"sailing_time", time}, {"compute_time", 0.5}, {"iterations", 10},
                 {"reference_time", 100.0}, {"gap_to_reference", time / 100.0 - 1.0}};
    return r;
  };
  const Endpoints t4{{-430, -346}, {355, 400}}, t5{{181, -419}, {-84, 103}};
  std::vector<RunRecord> records = {record(4, 0, t4, "astar", 1400, 104), record(4, 1, t4, "coc-rrtstar", 1300, 101),
                                    record(4, 2, t4, "coc-rrtstar", 1310, 103)};
  const std::string text = renderTable(4, records);
  EXPECT_NE(text.find("1375.7496"), std::string::npos);  // paper A*: path length
  EXPECT_NE(text.find("90.2185"), std::string::npos);    // paper COC-RRT*: sailing time
  EXPECT_NE(text.find("1305.0 ± 7.1"), std::string::npos) << text;  // ours: mean ± sample sd
  EXPECT_NE(text.find("102.00 ± 1.41"), std::string::npos) << text;
  EXPECT_NE(text.find("2.00 ± 1.41"), std::string::npos) << text;  // gap in %

  const std::string t5_text = renderTable(5, {record(5, 0, t5, "rrtstar", 700, 80), record(5, 1, t4, "astar", 1400, 104)});
  EXPECT_NE(t5_text.find("72.2151"), std::string::npos);    // Table 5, second pair, RRT*
  EXPECT_NE(t5_text.find("101.9204"), std::string::npos);   // the Table 4 pair inside Table 5
  EXPECT_EQ(renderTable(6, {}).find("(no runs)") != std::string::npos, true);
}

TEST_F(BenchTablesTest, SimulatedTableRecordsCarrySimulationMetrics) {
  TableOptions o = tiny();
  o.runs = 1;
  o.planners = {"rrt+dwa"};
  const auto records = runTable(7, o);
  ASSERT_EQ(records.size(), 1u);
  const RunRecord& r = records.front();
  EXPECT_EQ(r.planner, "rrt+dwa");
  EXPECT_EQ(r.scene, "tiny-scene3");
  for (const char* m : {"path_length", "sailing_time", "collisions", "compute_time", "global_compute_time",
                        "local_compute_time", "replans"})
    EXPECT_TRUE(std::isfinite(r.metric(m))) << m;
  EXPECT_GE(r.metric("collisions"), 0.0);
  // The crossing ship is seen, so the run has a closest approach.
  EXPECT_TRUE(std::isfinite(r.metric("min_cpa")));
  const std::string text = renderTable(7, records);
  EXPECT_NE(text.find("rrt+dwa"), std::string::npos);
  EXPECT_NE(text.find("min CPA"), std::string::npos);
  EXPECT_EQ(readJsonLines([&] {
              const fs::path f = *dir_ / "sim.jsonl";
              std::ofstream(f) << toJsonLines(records);
              return f;
            }())
                .size(),
            1u);
}

TEST(BenchTables, ParseShardAcceptsIOverNOnly) {
  EXPECT_EQ(parseShard("1/4").index, 1);
  EXPECT_EQ(parseShard("1/4").count, 4);
  for (const char* bad : {"4/4", "-1/2", "1", "1/0", "a/b", "1/2x", ""}) EXPECT_THROW(parseShard(bad), InputError) << bad;
}

TEST(BenchTables, MalformedJsonLinesNameTheFileAndLine) {
  const fs::path f = fs::temp_directory_path() / ("usvplan-bad-" + std::to_string(::getpid()) + ".jsonl");
  std::ofstream(f) << R"({"table": 4})" << "\n";
  try {
    readJsonLines(f);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(f.string() + ":1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("missing"), std::string::npos) << e.what();
  }
  std::ofstream(f) << "not json\n";
  EXPECT_THROW(readJsonLines(f), InputError);
  fs::remove(f);
  EXPECT_THROW(readJsonLines(f), InputError);  // gone
}

TEST(BenchTables, FindsTheRepositoryScenes) {
  const fs::path repo = USVPLAN_SOURCE_DIR;
  EXPECT_TRUE(fs::equivalent(findScenesDir(repo / "scenarios", {}), repo / "scenarios"));
  // From the program's location: build/usvplan -> ../scenarios.
  EXPECT_TRUE(fs::equivalent(findScenesDir(std::nullopt, fs::path(USVPLAN_CLI)), repo / "scenarios")) << USVPLAN_CLI;
  EXPECT_THROW(findScenesDir(repo / "docs", {}), InputError);
  EXPECT_THROW(findScenesDir(repo / "no-such-dir", {}), InputError);
}

// --- the CLI ---------------------------------------------------------------------------------

int run(const std::string& command, std::string* out = nullptr) {
  std::array<char, 4096> buf{};
  std::string text;
  FILE* pipe = ::popen((command + " 2>/dev/null").c_str(), "r");
  if (pipe == nullptr) return -1;
  while (std::fgets(buf.data(), buf.size(), pipe) != nullptr) text += buf.data();
  const int status = ::pclose(pipe);
  if (out) *out = text;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string slurp(const fs::path& f) {
  std::ifstream in(f);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST_F(BenchTablesTest, CliWritesFilesAndMergesShards) {
  const std::string cli = USVPLAN_CLI;
  const fs::path out = *dir_ / "cli-out";
  const std::string common = fmt::format(" bench --table 4 --runs 2 --iterations 100 --planners astar,rrt --scenes {}", dir_->string());
  std::string printed;
  ASSERT_EQ(run(cli + common + " --out " + out.string(), &printed), 0);
  for (const char* f : {"table4.txt", "table4.csv", "table4.jsonl"}) EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_NE(printed.find("Table 4"), std::string::npos);
  EXPECT_EQ(readJsonLines(out / "table4.jsonl").size(), 3u);  // astar once, rrt twice

  // --merge of the written records prints exactly the table the run wrote.
  std::string merged;
  ASSERT_EQ(run(cli + " bench --merge " + (out / "table4.jsonl").string(), &merged), 0);
  EXPECT_EQ(merged, slurp(out / "table4.txt") + "\n");

  // Two shards, merged: the same three runs.
  const fs::path shards = *dir_ / "cli-shards";
  ASSERT_EQ(run(cli + common + " --shard 0/2 --out " + shards.string()), 0);
  ASSERT_EQ(run(cli + common + " --shard 1/2 --out " + shards.string()), 0);
  EXPECT_EQ(readJsonLines(shards / "table4.shard-0-of-2.jsonl").size(), 2u);
  EXPECT_EQ(readJsonLines(shards / "table4.shard-1-of-2.jsonl").size(), 1u);
  ASSERT_EQ(run(cli + " bench --merge " + (shards / "table4.shard-0-of-2.jsonl").string() + " " +
                    (shards / "table4.shard-1-of-2.jsonl").string() + " --out " + (shards / "merged").string()),
            0);
  EXPECT_EQ(readJsonLines(shards / "merged" / "table4.jsonl").size(), 3u);
  // The same shard twice is refused rather than counted twice.
  EXPECT_EQ(run(cli + " bench --merge " + (shards / "table4.shard-1-of-2.jsonl").string() + " " +
                (shards / "table4.shard-1-of-2.jsonl").string()),
            2);
}

TEST_F(BenchTablesTest, CliRefusesBadInputWithExitCode2) {
  const std::string cli = USVPLAN_CLI;
  const std::string scenes = " --scenes " + dir_->string();
  EXPECT_EQ(run(cli + " bench --table 9" + scenes), 2);
  EXPECT_EQ(run(cli + " bench --table 4 --shard 2/2" + scenes), 2);
  EXPECT_EQ(run(cli + " bench --table 4 --planners warp-drive" + scenes), 2);
  EXPECT_EQ(run(cli + " bench --table 4 --runs 0" + scenes), 2);
  EXPECT_EQ(run(cli + " bench --table 4 --scenes /no/such/dir"), 2);
  EXPECT_EQ(run(cli + " bench --merge /no/such/file.jsonl"), 2);
}

}  // namespace
}  // namespace usvplan::bench
