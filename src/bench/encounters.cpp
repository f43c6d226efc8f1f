// The encounter benchmark's jobs, runs and records (bench/encounters.hpp).
#include "usvplan/bench/encounters.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include <fmt/format.h>

#include "usvplan/core/error.hpp"
#include "usvplan/data/scenario_loader.hpp"
#include "usvplan/global/planner.hpp"
#include "usvplan/local/planner.hpp"
#include "usvplan/sim/simulator.hpp"
#include "usvplan/study/encounters.hpp"
#include "usvplan/study/imazu.hpp"

namespace usvplan::bench {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string joined(const std::vector<std::string>& items) {
  std::string s;
  for (const std::string& i : items) s += (s.empty() ? "" : ",") + i;
  return s;
}

void checkOneOf(const std::vector<std::string>& given, const std::vector<std::string>& known, const char* option) {
  if (given.empty()) throw InputError("", option, "needs at least one value");
  for (const std::string& g : given)
    if (std::find(known.begin(), known.end(), g) == known.end())
      throw InputError("", option, fmt::format("unknown value '{}' (known: {})", g, joined(known)));
  for (std::size_t i = 0; i < given.size(); ++i)
    for (std::size_t j = i + 1; j < given.size(); ++j)
      if (given[i] == given[j]) throw InputError("", option, fmt::format("'{}' is given twice", given[i]));
}

bool wantsImazu(const std::string& set) { return set == "imazu" || set == "all"; }
bool wantsRandom(const std::string& set) { return set == "random" || set == "all"; }

/// `k1: v1, k2: v2` of --planner-param, in the order given.
std::string plannerBlockBody(const EncounterBenchOptions& o) {
  std::string body;
  for (const auto& [key, value] : o.planner_params) body += (body.empty() ? "" : ", ") + key + ": " + value;
  return body;
}

/// The benchmark's settings in one line: records of different settings must not be merged.
std::string configLine(const EncounterBenchOptions& o) {
  std::string line = fmt::format("set={} count={} seed={} local={} sensing={} model={} global={} safety_domain={}", o.set,
                                 wantsRandom(o.set) ? o.count : 0, wantsRandom(o.set) ? o.seed : 0, joined(o.locals),
                                 joined(o.sensing), joined(o.models), o.global, o.safety_domain);
  if (!o.planner_params.empty()) line += " planner={" + plannerBlockBody(o) + "}";  // older lines unchanged
  return line;
}

std::filesystem::path imazuFile(const EncounterBenchOptions& o, std::uint64_t number) {
  return o.imazu_dir / (study::imazuName(static_cast<int>(number)) + ".yaml");
}

std::string readText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw InputError(file.string(), "", "cannot open (the Imazu problems live in scenarios/imazu/; pass --scenes DIR)");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The text of a job whose random design (if any) is already drawn.
std::string scenarioText(const EncounterJob& job, const EncounterBenchOptions& o, const study::EncounterDesign* design) {
  std::string text = design ? study::encounterYaml(*design) : readText(imazuFile(o, job.encounter));
  if (job.sensing == "realistic") text += study::realisticSensingBlock(encounterSensingSeed(job.set, job.encounter, o.seed));
  if (!o.planner_params.empty()) {
    if (text.starts_with("planner:") || text.find("\nplanner:") != std::string::npos)
      throw InputError("", "--planner-param", "the scenario has a `planner:` block of its own: edit it instead");
    text += "planner: {" + plannerBlockBody(o) + "}\n";
  }
  return text;
}

double routeDeviation(const SimResult& res, Vec2 start, Vec2 goal) {
  const Vec2 dir = (goal - start).normalized();
  double worst = 0.0;
  for (const TrajectorySample& s : res.trajectory) worst = std::max(worst, std::abs(dir.cross(Vec2{s.x, s.y} - start)));
  return worst;
}

double number(const nlohmann::json& j) { return j.is_null() ? kNaN : j.get<double>(); }
nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

std::uint64_t encounterSensingSeed(const std::string& set, std::uint64_t encounter, std::uint64_t set_seed) {
  return set == "imazu" ? encounter : splitmix64(set_seed ^ splitmix64(encounter));
}

const std::vector<std::string>& encounterSets() {
  static const std::vector<std::string> v = {"imazu", "random", "all"};
  return v;
}
const std::vector<std::string>& sensingVariants() {
  static const std::vector<std::string> v = {"perfect", "realistic"};
  return v;
}
const std::vector<std::string>& modelVariants() {
  static const std::vector<std::string> v = {"kinematic", "3dof"};
  return v;
}

std::string ruleOf(const std::string& type) {
  if (type == "head-on") return "14";
  if (type == "crossing-give-way") return "15";
  if (type == "crossing-stand-on" || type == "overtaken") return "17";
  if (type == "overtaking") return "13";
  return "";
}

const std::vector<std::pair<std::string, std::string>>& ruleColumns() {
  static const std::vector<std::pair<std::string, std::string>> r = {
      {"13", "R13 overtaking"}, {"14", "R14 head-on"}, {"15", "R15 give-way"}, {"17", "R17 stand-on"}};
  return r;
}

void checkEncounterOptions(const EncounterBenchOptions& o) {
  checkOneOf({o.set}, encounterSets(), "--set");
  checkOneOf(o.sensing, sensingVariants(), "--sensing");
  checkOneOf(o.models, modelVariants(), "--model");
  if (o.locals.empty()) throw InputError("", "--local", "needs at least one local planner");
  if (wantsRandom(o.set) && (o.count < 1 || o.count > 10000000))
    throw InputError("", "--count", fmt::format("must be in [1, 10000000], got {}", o.count));
  if (!(o.safety_domain > 0.0) || !std::isfinite(o.safety_domain))
    throw InputError("", "--safety-domain", "must be a positive number of metres");
  if (!study::kScenarioHasSensingKey && std::find(o.sensing.begin(), o.sensing.end(), "realistic") != o.sensing.end())
    throw InputError("", "--sensing",
                     "realistic sensing needs the scenario key 'sensing:', which this build does not have yet "
                     "(docs/encounters.md, \"Not yet switched on\")");
  try {
    (void)globalPlannerRegistry().get(o.global);
  } catch (const InputError& e) {
    throw InputError("", "--global", e.problem());
  }
  if (!globalPlannerTraits(o.global).deterministic)
    throw InputError("", "--global", fmt::format("'{}' depends on its seed; the benchmark takes a deterministic planner "
                                                 "(e.g. astar)", o.global));
  // Local planners a scenario defines are known only once it is loaded: the run refuses those.
  for (const std::string& l : o.locals)
    if (l.empty()) throw InputError("", "--local", "empty planner name");
}

std::vector<EncounterJob> encounterJobs(const EncounterBenchOptions& o) {
  checkEncounterOptions(o);
  std::vector<std::pair<std::string, std::uint64_t>> encounters;
  if (wantsImazu(o.set))
    for (int n = 1; n <= study::kImazuProblems; ++n) encounters.emplace_back("imazu", static_cast<std::uint64_t>(n));
  if (wantsRandom(o.set))
    for (int i = 0; i < o.count; ++i) encounters.emplace_back("random", static_cast<std::uint64_t>(i));
  std::vector<EncounterJob> jobs;
  for (const auto& [set, encounter] : encounters)
    for (const std::string& local : o.locals)
      for (const std::string& sensing : o.sensing)
        for (const std::string& model : o.models) jobs.push_back({jobs.size(), set, encounter, local, sensing, model});
  return jobs;
}

std::string encounterScenarioText(const EncounterJob& job, const EncounterBenchOptions& o) {
  if (job.set == "imazu") return scenarioText(job, o, nullptr);
  const study::EncounterDesign d = study::randomEncounter(o.seed, job.encounter);
  return scenarioText(job, o, &d);
}

EncounterRun runEncounterJob(const EncounterJob& job, const EncounterBenchOptions& o) {
  const bool imazu = job.set == "imazu";
  std::optional<study::EncounterDesign> design;
  if (!imazu) design = study::randomEncounter(o.seed, job.encounter);
  const std::string display = imazu ? imazuFile(o, job.encounter).string() : design->name + ".yaml";
  Scenario s = loadScenarioFromString(scenarioText(job, o, design ? &*design : nullptr),
                                      imazu ? o.imazu_dir : std::filesystem::path("."), display);
  s.vessel.model.enabled = job.model == "3dof";  // --model decides, whatever the file says
  SimOptions sim;
  sim.seed = 1;
  const SimResult res = simulate(s, o.global, job.local, sim);

  EncounterRun r;
  r.job = job.index;
  r.set = job.set;
  r.seed = imazu ? 0 : o.seed;
  r.encounter = job.encounter;
  r.name = s.name;
  r.local = job.local;
  r.global = o.global;
  r.sensing = job.sensing;
  r.model = job.model;
  r.reached_goal = res.reached_goal;
  r.message = res.message;
  r.collisions = res.collisions;
  r.sailing_time = res.sailing_time;
  // The unaltered voyage: straight at service speed until inside the goal's tolerance.
  r.straight_time = (distance(s.start.position, s.goal.position) - s.goal.tolerance) / s.vessel.speed;
  r.time_lost = res.reached_goal ? res.sailing_time - r.straight_time : kNaN;
  r.path_length = res.path_length;
  r.route_deviation = routeDeviation(res, s.start.position, s.goal.position);
  r.safety_domain = o.safety_domain;

  std::vector<bool> ais(s.ships.size(), true);
  if (design)
    for (std::size_t i = 0; i < ais.size() && i < design->ships.size(); ++i) ais[i] = design->ships[i].ais;
  for (std::size_t i = 0; i < s.ships.size(); ++i) {
    const Ship& ship = s.ships[i];
    ShipVerdict v;
    v.ship = ship.name;
    v.designed = encounterTypeName(study::expectedEncounterType(s, ship));
    v.ais = ais[i];
    for (const EncounterRecord& e : res.encounters)
      if (e.ship == ship.name) {
        v.type = e.type;
        v.compliant = e.compliant;
        v.reason = e.reason;
        v.cpa = e.cpa;
        v.t_cpa = e.t_cpa;
        v.side = e.side;
      }
    for (const auto& [name, gap] : res.closest_ship_distance)
      if (name == ship.name) v.gap = gap;
    for (const CollisionEvent& c : res.collision_events)
      if (c.ship && c.with == ship.name) v.collided = true;
    v.rule = ruleOf(v.type);
    if (std::isfinite(v.gap) && !(v.gap >= r.min_gap)) r.min_gap = v.gap;
    r.ships.push_back(v);
  }
  return r;
}

std::vector<EncounterRun> runEncounterBench(const EncounterBenchOptions& o) {
  const auto jobs = encounterJobs(o);
  const std::string config = configLine(o);
  std::vector<const EncounterJob*> mine;
  for (const EncounterJob& j : jobs)
    if (static_cast<int>(j.index % static_cast<std::size_t>(o.shard.count)) == o.shard.index) mine.push_back(&j);
  std::vector<EncounterRun> runs;
  runs.reserve(mine.size());
  for (const EncounterJob* j : mine) {
    EncounterRun r = runEncounterJob(*j, o);
    r.jobs = jobs.size();
    r.config = config;
    runs.push_back(std::move(r));
    if (o.progress) o.progress(runs.size(), mine.size());
  }
  return runs;
}

std::vector<EncounterRun> mergeEncounterRuns(std::vector<EncounterRun> runs) {
  if (runs.empty()) throw InputError("", "--merge", "no encounter records to merge");
  std::stable_sort(runs.begin(), runs.end(), [](const EncounterRun& a, const EncounterRun& b) { return a.job < b.job; });
  const EncounterRun& first = runs.front();
  for (const EncounterRun& r : runs)
    if (r.config != first.config || r.jobs != first.jobs)
      throw InputError("", "--merge", fmt::format("records of two different benchmarks: '{}' and '{}'", first.config, r.config));
  std::vector<std::size_t> missing;
  std::size_t next = 0;
  for (const EncounterRun& r : runs) {
    if (r.job < next) throw InputError("", "--merge", fmt::format("job {} appears twice", r.job));
    while (next < r.job) missing.push_back(next++);
    next = r.job + 1;
  }
  while (next < first.jobs) missing.push_back(next++);
  if (next > first.jobs) throw InputError("", "--merge", fmt::format("job {} is beyond the {} jobs", next - 1, first.jobs));
  if (!missing.empty()) {
    std::string list;
    for (std::size_t i = 0; i < missing.size() && i < 5; ++i) list += (i ? ", " : "") + std::to_string(missing[i]);
    throw InputError("", "--merge", fmt::format("{} of the {} jobs are missing (e.g. {}): is a shard missing?",
                                                missing.size(), first.jobs, list));
  }
  return runs;
}

// ---------------------------------------------------------------------------------------------
// JSON Lines

nlohmann::json toJson(const EncounterRun& r) {
  // nlohmann::json keeps an object's keys sorted, so the record's text does not depend on this order.
  nlohmann::json j = {
      {"benchmark", "encounters"}, {"job", r.job}, {"jobs", r.jobs}, {"config", r.config}, {"set", r.set},
      {"seed", r.seed}, {"encounter", r.encounter}, {"name", r.name}, {"local", r.local}, {"global", r.global},
      {"sensing", r.sensing}, {"model", r.model}, {"reached_goal", r.reached_goal}, {"message", r.message},
      {"collisions", r.collisions}, {"sailing_time", number(r.sailing_time)},
      {"straight_time", number(r.straight_time)}, {"time_lost", number(r.time_lost)},
      {"path_length", number(r.path_length)}, {"route_deviation", number(r.route_deviation)},
      {"min_gap", number(r.min_gap)}, {"safety_domain", r.safety_domain}};
  nlohmann::json ships = nlohmann::json::array();
  for (const ShipVerdict& v : r.ships)
    ships.push_back({{"ship", v.ship},       {"designed", v.designed}, {"type", v.type},
                     {"rule", v.rule},       {"compliant", v.compliant}, {"reason", v.reason},
                     {"cpa", number(v.cpa)}, {"gap", number(v.gap)},   {"t_cpa", number(v.t_cpa)},
                     {"side", v.side},       {"collided", v.collided}, {"ais", v.ais}});
  j["ships"] = ships;
  return j;
}

bool isEncounterRecord(const nlohmann::json& j) {
  return j.is_object() && j.contains("benchmark") && j["benchmark"] == "encounters";
}

EncounterRun encounterRunFromJson(const nlohmann::json& j, const std::string& source) {
  auto field = [&](const nlohmann::json& o, const char* key) -> const nlohmann::json& {
    if (!o.is_object() || !o.contains(key)) throw InputError(source, key, "missing");
    return o.at(key);
  };
  try {
    if (!isEncounterRecord(j)) throw InputError(source, "benchmark", "not an encounter record");
    EncounterRun r;
    r.job = field(j, "job").get<std::size_t>();
    r.jobs = field(j, "jobs").get<std::size_t>();
    r.config = field(j, "config").get<std::string>();
    r.set = field(j, "set").get<std::string>();
    r.seed = field(j, "seed").get<std::uint64_t>();
    r.encounter = field(j, "encounter").get<std::uint64_t>();
    r.name = field(j, "name").get<std::string>();
    r.local = field(j, "local").get<std::string>();
    r.global = field(j, "global").get<std::string>();
    r.sensing = field(j, "sensing").get<std::string>();
    r.model = field(j, "model").get<std::string>();
    r.reached_goal = field(j, "reached_goal").get<bool>();
    r.message = field(j, "message").get<std::string>();
    r.collisions = field(j, "collisions").get<int>();
    r.sailing_time = number(field(j, "sailing_time"));
    r.straight_time = number(field(j, "straight_time"));
    r.time_lost = number(field(j, "time_lost"));
    r.path_length = number(field(j, "path_length"));
    r.route_deviation = number(field(j, "route_deviation"));
    r.min_gap = number(field(j, "min_gap"));
    r.safety_domain = field(j, "safety_domain").get<double>();
    const auto& ships = field(j, "ships");
    if (!ships.is_array()) throw InputError(source, "ships", "expected an array");
    for (const auto& s : ships) {
      ShipVerdict v;
      v.ship = field(s, "ship").get<std::string>();
      v.designed = field(s, "designed").get<std::string>();
      v.type = field(s, "type").get<std::string>();
      v.rule = field(s, "rule").get<std::string>();
      v.compliant = field(s, "compliant").get<bool>();
      v.reason = field(s, "reason").get<std::string>();
      v.cpa = number(field(s, "cpa"));
      v.gap = number(field(s, "gap"));
      v.t_cpa = number(field(s, "t_cpa"));
      v.side = field(s, "side").get<std::string>();
      v.collided = field(s, "collided").get<bool>();
      v.ais = field(s, "ais").get<bool>();
      r.ships.push_back(v);
    }
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source, "", std::string("malformed encounter record: ") + e.what());
  }
}

std::string encounterJsonLines(const std::vector<EncounterRun>& runs) { return jsonLines(runs); }

}  // namespace usvplan::bench
