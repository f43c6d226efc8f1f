// The encounter benchmark (docs/encounters.md): the Imazu problems as committed files checked
// against their geometry and the literature's encounter types, the random generator's
// determinism and coverage, shard + merge equal to one process byte for byte, and the summary's
// counts recounted from the JSON Lines records.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "usvplan/bench/encounters.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/core/rng.hpp"
#include "usvplan/data/scenario_loader.hpp"
#include "usvplan/global/planner.hpp"
#include "usvplan/sim/simulator.hpp"
#include "usvplan/study/encounters.hpp"
#include "usvplan/study/imazu.hpp"

namespace usvplan {
namespace {

namespace fs = std::filesystem;
using bench::EncounterBenchOptions;
using bench::EncounterRun;
using cli_test::runCli;
using cli_test::scratchDir;
using cli_test::slurp;

const fs::path kImazuDir = fs::path(USVPLAN_SOURCE_DIR) / "scenarios" / "imazu";

fs::path imazuFile(int n) { return kImazuDir / (study::imazuName(n) + ".yaml"); }

// ---------------------------------------------------------------------------------------------
// The Imazu problems

TEST(Encounters, ImazuFilesAreTheGeneratedDesigns) {
  // The committed files are what `usvplan bench --encounters --emit` writes from the table, so
  // neither can drift from the other.
  for (int n = 1; n <= study::kImazuProblems; ++n)
    EXPECT_EQ(slurp(imazuFile(n)), study::encounterYaml(study::imazuProblem(n))) << imazuFile(n);
  EXPECT_EQ(std::distance(fs::directory_iterator(kImazuDir), fs::directory_iterator{}), study::kImazuProblems);
}

TEST(Encounters, ImazuShipsMeetTheOwnShipAtTheDesignedPointAndTime) {
  std::size_t ships = 0;
  for (int n = 1; n <= study::kImazuProblems; ++n) {
    SCOPED_TRACE(study::imazuName(n));
    const Scenario s = loadScenario(imazuFile(n));
    const Vec2 leg = s.goal.position - s.start.position;
    const Vec2 own_velocity = leg.normalized() * s.vessel.speed;
    EXPECT_EQ(s.start.position, Vec2(0, -1000));
    EXPECT_EQ(s.goal.position, Vec2(0, 1000));
    EXPECT_DOUBLE_EQ(s.vessel.speed, 10.0);
    EXPECT_NEAR(s.start.heading, kPi / 2, 1e-12);  // north
    const Vec2 own_at_cpa = s.start.position + own_velocity * study::kImazuCpaTime;
    EXPECT_NEAR(own_at_cpa.norm(), 0.0, 1e-9);
    for (const Ship& ship : s.ships) {
      ++ships;
      // If nobody altered, every ship is at (0, 0) at t = 100 s, exactly when the own ship is,
      // and nowhere closer to it before or after.
      EXPECT_LT(ship.at(study::kImazuCpaTime).position.norm(), 0.01) << ship.name;
      const ShipState at0 = ship.at(0);
      const ClosestApproach cpa = closestApproach(at0.position - s.start.position, at0.velocity - own_velocity);
      EXPECT_NEAR(cpa.tcpa, study::kImazuCpaTime, 0.01) << ship.name;
      EXPECT_LT(cpa.dcpa, 0.01) << ship.name;
      // The source's ratios: the own ship's speed, or 0.7 of it for a ship it overtakes.
      const double ratio = at0.velocity.norm() / s.vessel.speed;
      EXPECT_TRUE(std::abs(ratio - 1.0) < 1e-4 || std::abs(ratio - 0.7) < 1e-4) << ship.name << " " << ratio;
    }
  }
  EXPECT_EQ(ships, 51u);  // 4 one-ship, 7 two-ship and 11 three-ship problems
}

TEST(Encounters, ImazuShipsStartWhereTheSourceTablePutsThem) {
  // Positions are computed from each ship's course and speed; the table's own X, Y (NM, north
  // and east, rounded to 0.001 NM) must agree, which checks the transcription of the courses.
  constexpr double kMetresPerNm = study::kImazuRange / 6.0;
  for (const study::ImazuProblem& p : study::imazuTable()) {
    const study::EncounterDesign d = study::imazuProblem(p.number);
    ASSERT_EQ(d.ships.size(), p.ships.size());
    for (std::size_t i = 0; i < p.ships.size(); ++i) {
      const Vec2 table{p.ships[i].east_nm * kMetresPerNm, p.ships[i].north_nm * kMetresPerNm};
      EXPECT_LT(distance(d.ships[i].start, table), 0.1) << "problem " << p.number << " ship " << i + 1;
    }
  }
}

TEST(Encounters, ImazuProblemsHaveTheLiteratureEncounterTypes) {
  // Read off the geometry of each problem (own ship northbound; the source's courses): what
  // Rules 13-15 make of each ship. H head-on, G crossing give-way (from starboard), S crossing
  // stand-on (from port), O we overtake it.
  const std::map<int, std::string> expected = {
      {1, "H"},    {2, "G"},    {3, "O"},    {4, "S"},    {5, "HG"},   {6, "GG"},   {7, "OG"},   {8, "HG"},
      {9, "GG"},   {10, "GS"},  {11, "SG"},  {12, "HGG"}, {13, "HSS"}, {14, "GGG"}, {15, "OGG"}, {16, "SSG"},
      {17, "OSG"}, {18, "GGG"}, {19, "SGG"}, {20, "OGG"}, {21, "GSG"}, {22, "OGG"}};
  const std::map<EncounterType, char> letter = {{EncounterType::HeadOn, 'H'},
                                                {EncounterType::CrossingGiveWay, 'G'},
                                                {EncounterType::CrossingStandOn, 'S'},
                                                {EncounterType::Overtaking, 'O'},
                                                {EncounterType::Overtaken, 'T'},
                                                {EncounterType::None, '-'}};
  for (int n = 1; n <= study::kImazuProblems; ++n) {
    const Scenario s = loadScenario(imazuFile(n));
    std::string got;
    for (const Ship& ship : s.ships) {
      double t_latch = -1;
      got += letter.at(study::expectedEncounterType(s, ship, &t_latch));
      EXPECT_GT(t_latch, 0.0) << study::imazuName(n) << " " << ship.name;
      EXPECT_LT(t_latch, study::kImazuCpaTime) << study::imazuName(n) << " " << ship.name;
    }
    EXPECT_EQ(got, expected.at(n)) << study::imazuName(n);
  }
}

TEST(Encounters, GlobalPlanOfAnEncounterIsTheStraightLine) {
  // The benchmark plans with astar: on these maps its cells are centred on the own ship's track,
  // so the plan is exactly start -> goal and any deviation is the local planner's.
  for (const Scenario& s : {loadScenario(imazuFile(1)), loadScenarioFromString(study::encounterYaml(study::randomEncounter(1, 0)), ".", "r")}) {
    auto planner = makeGlobalPlanner("astar", s.params);
    Rng rng(1);
    const PlanResult p = planner->plan(voyagePlanRequest(s), rng);
    ASSERT_TRUE(p.feasible) << p.message;
    EXPECT_EQ(p.path, (std::vector<Vec2>{s.start.position, s.goal.position})) << s.name;
  }
}

TEST(Encounters, ImazuProblemNumberOutsideTheSetIsRefused) {
  EXPECT_THROW((void)study::imazuProblem(0), InputError);
  EXPECT_THROW((void)study::imazuProblem(23), InputError);
}

// ---------------------------------------------------------------------------------------------
// The random encounters

TEST(Encounters, RandomEncounterIsAPureFunctionOfSeedAndIndex) {
  std::vector<std::string> in_order;
  for (std::uint64_t i = 0; i < 40; ++i) in_order.push_back(study::encounterYaml(study::randomEncounter(7, i)));
  // Alone, in reverse, or after other seeds: the same text (a shard draws only its own).
  for (std::uint64_t i = 40; i-- > 0;) {
    (void)study::randomEncounter(8, i);
    EXPECT_EQ(study::encounterYaml(study::randomEncounter(7, i)), in_order[i]) << i;
  }
  EXPECT_NE(study::encounterYaml(study::randomEncounter(8, 3)), in_order[3]);
  EXPECT_NE(in_order[3], in_order[4]);
  EXPECT_EQ(study::randomEncounter(7, 3).name, "random-7-000003");
}

TEST(Encounters, RandomEncountersCoverTheGeometriesTheyClaim) {
  constexpr int kCount = 1000;
  const study::EncounterGeneratorOptions o;
  std::map<std::size_t, int> by_ship_count;
  std::map<EncounterType, int> by_type;
  std::size_t ships = 0, no_ais = 0;
  double give_way_min = 180, give_way_max = 0, stand_on_min = 180, stand_on_max = 0;
  for (int i = 0; i < kCount; ++i) {
    const study::EncounterDesign d = study::randomEncounter(1, static_cast<std::uint64_t>(i));
    const Scenario s = loadScenarioFromString(study::encounterYaml(d), ".", d.name);  // the loader takes it
    ++by_ship_count[d.ships.size()];
    ASSERT_EQ(s.ships.size(), d.ships.size());
    const Vec2 own_velocity = (s.goal.position - s.start.position).normalized() * s.vessel.speed;
    for (std::size_t k = 0; k < d.ships.size(); ++k) {
      const study::DesignedShip& ds = d.ships[k];
      ++ships;
      ++by_type[ds.designed];
      no_ais += ds.ais ? 0 : 1;
      // What the scenario file holds is what was designed: the judge's type of the unaltered
      // geometry, the CPA time and distance, ranges as documented.
      EXPECT_EQ(study::expectedEncounterType(s, s.ships[k]), ds.designed) << d.name << " " << ds.name;
      const ShipState at0 = s.ships[k].at(0);
      const ClosestApproach cpa = closestApproach(at0.position - s.start.position, at0.velocity - own_velocity);
      EXPECT_NEAR(cpa.tcpa, ds.t_cpa, 0.05) << d.name << " " << ds.name;
      EXPECT_NEAR(cpa.dcpa, std::abs(ds.dcpa), 0.05) << d.name << " " << ds.name;
      EXPECT_GE(ds.t_cpa, o.t_cpa_min);
      EXPECT_LE(ds.t_cpa, o.t_cpa_max);
      EXPECT_LE(std::abs(ds.dcpa), o.dcpa_max);
      EXPECT_GE(distance(at0.position, s.start.position), o.min_start_range);
      const double course = std::abs(angleDiff(at0.velocity.angle(), kPi / 2)) * 180 / kPi;
      if (ds.designed == EncounterType::CrossingGiveWay)
        give_way_min = std::min(give_way_min, course), give_way_max = std::max(give_way_max, course);
      if (ds.designed == EncounterType::CrossingStandOn)
        stand_on_min = std::min(stand_on_min, course), stand_on_max = std::max(stand_on_max, course);
      const double speed = at0.velocity.norm();
      if (ds.designed == EncounterType::Overtaking) {
        EXPECT_LE(speed, 0.7 * s.vessel.speed + 1e-3);
      }
      if (ds.designed == EncounterType::Overtaken) {
        EXPECT_GE(speed, 1.3 * s.vessel.speed - 1e-3);
      }
    }
  }
  // 1-4 ships, equally likely; five situations, equally likely; a fifth of the ships radar only.
  for (std::size_t n = 1; n <= 4; ++n) {
    EXPECT_GT(by_ship_count[n], kCount * 0.20) << n << " ships";
    EXPECT_LT(by_ship_count[n], kCount * 0.30) << n << " ships";
  }
  EXPECT_EQ(by_ship_count.size(), 4u);
  for (EncounterType t : study::generatedTypes()) {
    EXPECT_GT(by_type[t], static_cast<int>(ships) * 0.16) << encounterTypeName(t);
    EXPECT_LT(by_type[t], static_cast<int>(ships) * 0.24) << encounterTypeName(t);
  }
  EXPECT_EQ(by_type.size(), study::generatedTypes().size());
  EXPECT_GT(static_cast<double>(no_ais), 0.15 * static_cast<double>(ships));
  EXPECT_LT(static_cast<double>(no_ais), 0.25 * static_cast<double>(ships));
  // Crossings from either side at fine, square and broad angles.
  EXPECT_LT(give_way_min, 25);
  EXPECT_GT(give_way_max, 155);
  EXPECT_LT(stand_on_min, 25);
  EXPECT_GT(stand_on_max, 155);
}

TEST(Encounters, AisAndSensingKeysAreWrittenOnlyWhenAskedAndLoad) {
  study::EncounterDesign d = study::randomEncounter(1, 0);
  d.ships.front().ais = false;
  study::YamlOptions off;
  off.ais_key = false;
  const std::string plain = study::encounterYaml(d, off);
  EXPECT_EQ(plain.find("ais: false"), std::string::npos);
  EXPECT_EQ(plain.find("sensing:"), std::string::npos);
  EXPECT_EQ(study::YamlOptions{}.ais_key, study::kScenarioHasShipAisKey);  // the default follows the switch
  study::YamlOptions on;
  on.ais_key = true;
  on.sensing_seed = 17;
  const std::string text = study::encounterYaml(d, on);
  EXPECT_NE(text.find("ais: false"), std::string::npos);
  EXPECT_NE(text.find("sensing: {ais: {interval: 10, latency: 1.0, position_sigma: 10, velocity_sigma: 0.3, "
                      "dropout: 0.05}, radar: {range: 3000, sweep: 2.5, position_sigma: 15}, seed: 17}"),
            std::string::npos);
  if (study::kScenarioHasShipAisKey) {  // the loader reads both keys: the text is a valid scenario
    const Scenario s = loadScenarioFromString(text, ".", "on.yaml");
    EXPECT_TRUE(s.sensing.has_value());
  } else {
    EXPECT_THROW((void)loadScenarioFromString(text, ".", "on.yaml"), InputError);
  }
}

// ---------------------------------------------------------------------------------------------
// The runner: shards, merge, summary

EncounterBenchOptions smallBench() {
  EncounterBenchOptions o;
  o.set = "all";
  o.count = 4;
  o.seed = 3;
  o.locals = {"none"};  // the path follower alone: cheap, and it runs into ships (counts to check)
  o.models = {"kinematic", "3dof"};
  o.imazu_dir = kImazuDir;
  return o;
}

class EncounterBench : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { single_ = new std::vector<EncounterRun>(bench::runEncounterBench(smallBench())); }
  static void TearDownTestSuite() {
    delete single_;
    single_ = nullptr;
  }
  static const std::vector<EncounterRun>& single() { return *single_; }

 private:
  static std::vector<EncounterRun>* single_;
};
std::vector<EncounterRun>* EncounterBench::single_ = nullptr;

TEST_F(EncounterBench, JobsComeInTheDocumentedOrder) {
  const auto jobs = bench::encounterJobs(smallBench());
  ASSERT_EQ(jobs.size(), (22u + 4u) * 2u);
  EXPECT_EQ(jobs[0].set, "imazu");
  EXPECT_EQ(jobs[0].encounter, 1u);
  EXPECT_EQ(jobs[0].model, "kinematic");
  EXPECT_EQ(jobs[1].model, "3dof");
  EXPECT_EQ(jobs[44].set, "random");
  EXPECT_EQ(jobs[44].encounter, 0u);
  ASSERT_EQ(single().size(), jobs.size());
  for (std::size_t i = 0; i < jobs.size(); ++i) EXPECT_EQ(single()[i].job, i);
}

TEST_F(EncounterBench, ShardsMergeIntoTheSingleProcessOutputByteForByte) {
  std::vector<EncounterRun> parts;
  for (int i = 0; i < 3; ++i) {
    EncounterBenchOptions o = smallBench();
    o.shard = {i, 3};
    const auto part = bench::runEncounterBench(o);
    // Through JSON Lines text, as separate processes hand them over.
    std::istringstream lines(bench::encounterJsonLines(part));
    for (std::string line; std::getline(lines, line);)
      parts.push_back(bench::encounterRunFromJson(nlohmann::json::parse(line), "shard"));
  }
  std::reverse(parts.begin(), parts.end());  // the order files are merged in does not matter
  const auto merged = bench::mergeEncounterRuns(parts);
  EXPECT_EQ(bench::encounterJsonLines(merged), bench::encounterJsonLines(single()));
  EXPECT_EQ(bench::encounterMarkdown(merged), bench::encounterMarkdown(single()));
  EXPECT_EQ(bench::encounterCsv(merged), bench::encounterCsv(single()));
  const fs::path dir = scratchDir("encounters-png");
  bench::drawEncounterPicture(merged, (dir / "merged.png").string());
  bench::drawEncounterPicture(single(), (dir / "single.png").string());
  EXPECT_EQ(slurp(dir / "merged.png"), slurp(dir / "single.png"));
  EXPECT_GT(fs::file_size(dir / "single.png"), 10000u);
}

TEST_F(EncounterBench, MergeRefusesATwiceMergedOrMissingShard) {
  std::vector<EncounterRun> twice = single();
  twice.push_back(single()[5]);
  EXPECT_THROW((void)bench::mergeEncounterRuns(twice), InputError);
  std::vector<EncounterRun> missing = single();
  missing.erase(missing.begin() + 7);
  try {
    (void)bench::mergeEncounterRuns(missing);
    FAIL() << "a missing job was merged";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("1 of the 52 jobs are missing"), std::string::npos) << e.what();
  }
  std::vector<EncounterRun> mixed = single();
  mixed[3].config += " other";
  EXPECT_THROW((void)bench::mergeEncounterRuns(mixed), InputError);
}

TEST_F(EncounterBench, SummaryCountsMatchTheRecords) {
  // Recount from the JSON Lines text alone and compare with the CSV row of each variant.
  struct Counts {
    int runs = 0, reached = 0, collision_runs = 0, collisions = 0, ships = 0, near = 0;
    std::map<std::string, std::pair<int, int>> rules;
  };
  std::map<std::string, Counts> by_variant;
  std::istringstream lines(bench::encounterJsonLines(single()));
  for (std::string line; std::getline(lines, line);) {
    const auto j = nlohmann::json::parse(line);
    Counts& c = by_variant[j["local"].get<std::string>() + "," + j["sensing"].get<std::string>() + "," +
                           j["model"].get<std::string>()];
    ++c.runs;
    c.reached += j["reached_goal"].get<bool>() ? 1 : 0;
    c.collisions += j["collisions"].get<int>();
    c.collision_runs += j["collisions"].get<int>() > 0 ? 1 : 0;
    for (const auto& s : j["ships"]) {
      ++c.ships;
      if (!s["collided"].get<bool>() && !s["gap"].is_null() && s["gap"].get<double>() < j["safety_domain"].get<double>())
        ++c.near;
      const std::string rule = s["rule"];
      if (rule.empty()) continue;
      ++c.rules[rule].first;
      c.rules[rule].second += s["compliant"].get<bool>() ? 1 : 0;
    }
  }
  std::istringstream csv(bench::encounterCsv(single()));
  std::string header;
  std::getline(csv, header);
  std::vector<std::string> names;
  {
    std::istringstream h(header);
    for (std::string f; std::getline(h, f, ',');) names.push_back(f);
  }
  int rows = 0;
  for (std::string row; std::getline(csv, row);) {
    ++rows;
    std::vector<std::string> f;
    std::istringstream r(row);
    for (std::string x; std::getline(r, x, ',');) f.push_back(x);
    ASSERT_EQ(f.size(), names.size()) << row;
    std::map<std::string, std::string> v;
    for (std::size_t i = 0; i < names.size(); ++i) v[names[i]] = f[i];
    const Counts& c = by_variant.at(v["local"] + "," + v["sensing"] + "," + v["model"]);
    EXPECT_EQ(std::stoi(v["runs"]), c.runs);
    EXPECT_EQ(std::stoi(v["reached"]), c.reached);
    EXPECT_EQ(std::stoi(v["collision_runs"]), c.collision_runs);
    EXPECT_EQ(std::stoi(v["collisions"]), c.collisions);
    EXPECT_EQ(std::stoi(v["ships"]), c.ships);
    EXPECT_EQ(std::stoi(v["near_misses"]), c.near);
    for (const char* rule : {"13", "14", "15", "17"}) {
      const auto it = c.rules.find(rule);
      EXPECT_EQ(std::stoi(v[fmt::format("r{}_judged", rule)]), it == c.rules.end() ? 0 : it->second.first) << rule;
      EXPECT_EQ(std::stoi(v[fmt::format("r{}_compliant", rule)]), it == c.rules.end() ? 0 : it->second.second) << rule;
    }
    // The path follower alone sails into the Imazu ships: the counts are not all zero.
    EXPECT_GT(c.collision_runs, 0);
  }
  EXPECT_EQ(rows, static_cast<int>(by_variant.size()));
  EXPECT_EQ(rows, 2);
  // Every failed verdict is listed in the Markdown with its reason.
  const std::string md = bench::encounterMarkdown(single());
  int failed = 0;
  for (const EncounterRun& r : single())
    for (const bench::ShipVerdict& s : r.ships)
      if (!s.compliant) {
        ++failed;
        EXPECT_NE(md.find(fmt::format("| {} | {} | {} ({}) |", r.name, s.ship, s.type, s.designed)), std::string::npos)
            << r.name << " " << s.ship;
      }
  EXPECT_NE(md.find(fmt::format("## Failed verdicts ({})", failed)), std::string::npos);
}

TEST_F(EncounterBench, MarkdownHasOneVerdictRowPerImazuProblem) {
  // One row per problem, one cell per variant, one mark per ship: what the judge latched and
  // whether it was compliant, so the row can be read against the failed verdicts below it.
  const std::string md = bench::encounterMarkdown(single());
  const auto table = md.find("## Imazu verdicts per problem");
  ASSERT_NE(table, std::string::npos);
  EXPECT_LT(table, md.find("## Failed verdicts"));
  EXPECT_NE(md.find("| problem | none / perfect / kinematic | none / perfect / 3dof |"), std::string::npos);
  for (const EncounterRun& r : single()) {
    if (r.set != "imazu" || r.model != "kinematic") continue;
    const auto row = md.find("\n| " + r.name + " |");
    ASSERT_NE(row, std::string::npos) << r.name;
    const std::string line = md.substr(row + 1, md.find('\n', row + 1) - row - 1);
    std::size_t marks = 0;
    for (const char* mark : {"✓", "✗"})
      for (auto at = line.find(mark); at != std::string::npos; at = line.find(mark, at + 1)) ++marks;
    std::size_t expected = 0;  // two variants; a collision is two crosses
    for (const EncounterRun& o : single())
      if (o.set == "imazu" && o.encounter == r.encounter)
        for (const bench::ShipVerdict& s : o.ships) expected += s.collided ? 2 : 1;
    EXPECT_EQ(marks, expected) << line;
  }
  // Random encounters are listed only by their failures, not row by row.
  EXPECT_EQ(md.find("\n| random-3-000000 |"), std::string::npos);
}

TEST_F(EncounterBench, RecordsHoldTheRunsFigures) {
  for (const EncounterRun& r : single()) {
    SCOPED_TRACE(r.name + " " + r.model);
    EXPECT_DOUBLE_EQ(r.straight_time, 199.0);  // 2000 m less the goal's 10 m tolerance, at 10 m/s
    if (r.reached_goal) {
      EXPECT_NEAR(r.time_lost, r.sailing_time - 199.0, 1e-9);
    }
    EXPECT_GE(r.route_deviation, 0.0);
    EXPECT_FALSE(r.ships.empty());
    for (const bench::ShipVerdict& s : r.ships) {
      EXPECT_EQ(s.rule, bench::ruleOf(s.type));
      if (s.collided) {
        EXPECT_LE(s.gap, 1e-6);
      }
    }
  }
}

TEST(Encounters, BadOptionsAreRefusedNamingTheOption) {
  const auto key = [](const EncounterBenchOptions& o) {
    try {
      bench::checkEncounterOptions(o);
    } catch (const InputError& e) {
      return e.key();
    }
    return std::string("accepted");
  };
  EncounterBenchOptions o;
  EXPECT_EQ(key(o), "accepted");
  o.set = "imazu22";
  EXPECT_EQ(key(o), "--set");
  o = {};
  o.models = {"6dof"};
  EXPECT_EQ(key(o), "--model");
  o = {};
  o.sensing = {"perfect", "perfect"};
  EXPECT_EQ(key(o), "--sensing");
  o = {};
  o.set = "random";
  o.count = 0;
  EXPECT_EQ(key(o), "--count");
  o = {};
  o.safety_domain = -5;
  EXPECT_EQ(key(o), "--safety-domain");
  o = {};
  o.global = "rrtstar";  // seed-dependent: not a fixed baseline
  EXPECT_EQ(key(o), "--global");
  o = {};
  o.sensing = {"realistic"};
  EXPECT_EQ(key(o), study::kScenarioHasSensingKey ? "accepted" : "--sensing");
}

// ---------------------------------------------------------------------------------------------
// The command line

TEST(Encounters, CliEmitsTheCommittedImazuFiles) {
  const fs::path dir = scratchDir("encounters-emit");
  const auto run = runCli("bench --encounters --set imazu --emit emitted", dir);
  ASSERT_EQ(run.code, 0) << run.err;
  for (int n = 1; n <= study::kImazuProblems; ++n)
    EXPECT_EQ(slurp(dir / "emitted" / (study::imazuName(n) + ".yaml")), slurp(imazuFile(n))) << n;
}

// With --sensing realistic the emitted file is the text a realistic run simulates (sensing
// block and seed), so `usvplan simulate` replays it; both variants at once are refused.
TEST(Encounters, CliEmitsTheRealisticRunsText) {
  const fs::path dir = scratchDir("encounters-emit-realistic");
  const auto run = runCli("bench --encounters --set all --count 2 --seed 3 --sensing realistic --emit emitted", dir);
  ASSERT_EQ(run.code, 0) << run.err;
  bench::EncounterBenchOptions o;
  o.set = "all";
  o.count = 2;
  o.seed = 3;
  o.sensing = {"realistic"};
  o.imazu_dir = fs::path(USVPLAN_SOURCE_DIR) / "scenarios" / "imazu";
  for (const bench::EncounterJob& job : bench::encounterJobs(o)) {
    const std::string name = job.set == "imazu" ? study::imazuName(static_cast<int>(job.encounter))
                                                : study::randomEncounter(3, job.encounter).name;
    EXPECT_EQ(slurp(dir / "emitted" / (name + ".yaml")), bench::encounterScenarioText(job, o)) << name;
  }
  EXPECT_NE(slurp(dir / "emitted" / "imazu-05.yaml").find("seed: 5}"), std::string::npos);
  const auto both = runCli("bench --encounters --set imazu --sensing both --emit again", dir);
  EXPECT_EQ(both.code, 2);
  EXPECT_NE(both.err.find("one sensing variant"), std::string::npos) << both.err;
}

// --planner-param sets a planner parameter in every run and is named in the records' config;
// a malformed pair or an unknown key is refused with the option or the key named.
TEST(Encounters, CliPlannerParamReachesEveryRun) {
  const fs::path dir = scratchDir("encounters-planner-param");
  const std::string common = fmt::format("bench --encounters --set random --count 2 --seed 5 --scenes '{}'",
                                         (fs::path(USVPLAN_SOURCE_DIR) / "scenarios").string());
  ASSERT_EQ(runCli(common + " --out plain", dir).code, 0);
  const auto tuned = runCli(common + " --planner-param colregs_dcpa_safe=80 --planner-param colregs_range=600 --out tuned", dir);
  ASSERT_EQ(tuned.code, 0) << tuned.err;
  const std::string plain = slurp(dir / "plain" / "encounters.jsonl"), with = slurp(dir / "tuned" / "encounters.jsonl");
  EXPECT_EQ(plain.find("planner="), std::string::npos);  // the config line of old records is unchanged
  EXPECT_NE(with.find("planner={colregs_dcpa_safe: 80, colregs_range: 600}"), std::string::npos);
  // The parameters reach the planner: a wider risk test latches more, so the voyages differ.
  auto voyages = [](const std::string& jsonl) {
    std::string v;
    std::istringstream in(jsonl);
    for (std::string line; std::getline(in, line);) v += nlohmann::json::parse(line)["path_length"].dump() + " ";
    return v;
  };
  EXPECT_NE(voyages(plain), voyages(with));
  const auto bad = runCli(common + " --planner-param colregs_dcpa_safe", dir);
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("--planner-param"), std::string::npos) << bad.err;
  const auto unknown = runCli(common + " --planner-param no_such_key=1", dir);
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.err.find("planner.no_such_key"), std::string::npos) << unknown.err;
}

TEST(Encounters, CliRunsShardsAndMergesThem) {
  const fs::path dir = scratchDir("encounters-cli");
  const std::string common = fmt::format("bench --encounters --set random --count 3 --seed 5 --local none --scenes '{}'",
                                         (fs::path(USVPLAN_SOURCE_DIR) / "scenarios").string());
  ASSERT_EQ(runCli(common + " --out one", dir).code, 0);
  for (int i = 0; i < 2; ++i) {
    const auto r = runCli(common + fmt::format(" --shard {}/2 --out parts", i), dir);
    ASSERT_EQ(r.code, 0) << r.err;
  }
  const auto merged = runCli("bench --merge parts --out merged", dir);
  ASSERT_EQ(merged.code, 0) << merged.err;
  for (const char* f : {"encounters.jsonl", "encounters.md", "encounters.csv", "encounters.png"})
    EXPECT_EQ(slurp(dir / "merged" / f), slurp(dir / "one" / f)) << f;
  EXPECT_NE(merged.out.find("# Encounter benchmark"), std::string::npos);
  // Merging the same shards twice would count them twice.
  const auto twice = runCli("bench --merge parts parts/encounters.shard-0-of-2.jsonl", dir);
  EXPECT_EQ(twice.code, 2);
  EXPECT_NE(twice.err.find("appears twice"), std::string::npos) << twice.err;
}

TEST(Encounters, CliRefusesOptionsOfTheOtherMode) {
  const fs::path dir = scratchDir("encounters-modes");
  const auto table_option = runCli("bench --encounters --table 4", dir);
  EXPECT_EQ(table_option.code, 2);
  EXPECT_NE(table_option.err.find("--table"), std::string::npos) << table_option.err;
  const auto encounter_option = runCli("bench --set imazu", dir);
  EXPECT_EQ(encounter_option.code, 2);
  EXPECT_NE(encounter_option.err.find("--set: needs --encounters"), std::string::npos) << encounter_option.err;
  const auto unknown = runCli("bench --encounters --model 6dof", dir);
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.err.find("--model"), std::string::npos) << unknown.err;
}

}  // namespace
}  // namespace usvplan
