// The encounter benchmark's summary: per variant figures, the Markdown table with every failed
// verdict, and the CSV (bench/encounters.hpp). Computed from records only, so a merge of
// shards prints what one process printed.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "usvplan/bench/encounters.hpp"

namespace usvplan::bench {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Nearest-rank percentile of ascending values (p in [0, 1]); NaN when empty.
double percentile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return kNaN;
  const auto n = static_cast<double>(sorted.size());
  const auto rank = static_cast<std::size_t>(std::max(1.0, std::ceil(p * n)));
  return sorted[std::min(rank, sorted.size()) - 1];
}

std::string num(double v, int decimals) { return std::isfinite(v) ? fmt::format("{:.{}f}", v, decimals) : "–"; }
std::string csvNum(double v) { return std::isfinite(v) ? fmt::format("{}", v) : std::string(); }

std::string ratio(std::size_t k, std::size_t n) {
  if (n == 0) return "–";
  return fmt::format("{}/{} ({:.0f}%)", k, n, 100.0 * static_cast<double>(k) / static_cast<double>(n));
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char ch : s) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

/// Markdown table cells must not break the row.
std::string cell(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : c == '\n' ? std::string(" ") : std::string(1, c);
  return out;
}

std::size_t ruleIndex(const std::string& rule) {
  const auto& cols = ruleColumns();
  for (std::size_t i = 0; i < cols.size(); ++i)
    if (cols[i].first == rule) return i;
  return cols.size();
}

std::vector<const EncounterRun*> inJobOrder(const std::vector<EncounterRun>& runs) {
  std::vector<const EncounterRun*> v;
  for (const EncounterRun& r : runs) v.push_back(&r);
  std::stable_sort(v.begin(), v.end(), [](const EncounterRun* a, const EncounterRun* b) { return a->job < b->job; });
  return v;
}

std::string setLabel(const std::vector<EncounterRun>& runs) {
  std::size_t imazu = 0, random = 0;
  std::set<std::pair<std::string, std::uint64_t>> seen;
  for (const EncounterRun& r : runs)
    if (seen.emplace(r.set, r.encounter).second) (r.set == "imazu" ? imazu : random)++;
  std::string s;
  if (imazu) s += fmt::format("{} Imazu problem{}", imazu, imazu == 1 ? "" : "s");
  if (random) {
    std::uint64_t seed = 0;
    for (const EncounterRun& r : runs)
      if (r.set == "random") seed = r.seed;
    s += fmt::format("{}{} random encounter{} (seed {})", s.empty() ? "" : " and ", random, random == 1 ? "" : "s", seed);
  }
  return s;
}

/// One letter per judged type, for the per-problem table.
std::string typeLetter(const std::string& type) {
  if (type == "head-on") return "H";
  if (type == "crossing-give-way") return "G";
  if (type == "crossing-stand-on") return "S";
  if (type == "overtaking") return "O";
  if (type == "overtaken") return "T";
  return "–";
}

/// The Imazu problems one row each, a column per variant: the lead reads which problem fails
/// under which rule at a glance (random encounters are too many for this; their failures are
/// listed below).
std::string imazuVerdictTable(const std::vector<EncounterRun>& runs) {
  std::vector<std::string> variants;
  std::map<std::string, std::map<std::uint64_t, const EncounterRun*>> cells;
  for (const EncounterRun* r : inJobOrder(runs)) {
    if (r->set != "imazu") continue;
    const std::string v = fmt::format("{} / {} / {}", r->local, r->sensing, r->model);
    if (!cells.count(v)) variants.push_back(v);
    cells[v][r->encounter] = r;
  }
  if (variants.empty()) return "";
  std::set<std::uint64_t> problems;
  for (const auto& [v, by] : cells)
    for (const auto& [n, r] : by) problems.insert(n);
  std::ostringstream out;
  out << "\n## Imazu verdicts per problem\n\n"
         "Per ship in order (TS1, TS2, TS3): the type the judge latched (H head-on, G crossing give-way, S crossing "
         "stand-on, O overtaking, T overtaken, – no risk of collision), ✓ compliant, ✗ not, ✗✗ collision; "
         "then whether the goal was reached.\n\n"
      << "| problem |";
  for (const std::string& v : variants) out << ' ' << cell(v) << " |";
  out << "\n|---|";
  for (std::size_t i = 0; i < variants.size(); ++i) out << "---|";
  out << '\n';
  for (std::uint64_t n : problems) {
    std::string name;
    std::string row;
    for (const std::string& v : variants) {
      const auto it = cells[v].find(n);
      if (it == cells[v].end()) {
        row += " |";
        continue;
      }
      const EncounterRun& r = *it->second;
      name = r.name;
      std::string c;
      for (const ShipVerdict& s : r.ships)
        c += (c.empty() ? "" : " ") + typeLetter(s.type) + (s.collided ? "✗✗" : s.compliant ? "✓" : "✗");
      row += ' ' + c + (r.reached_goal ? "" : " (goal not reached)") + " |";
    }
    out << "| " << name << " |" << row << '\n';
  }
  return out.str();
}

}  // namespace

std::vector<VariantSummary> summarizeEncounters(const std::vector<EncounterRun>& runs) {
  std::vector<VariantSummary> out;
  std::map<std::tuple<std::string, std::string, std::string>, std::size_t> where;
  std::vector<std::vector<double>> lost, deviation;
  const std::size_t rules = ruleColumns().size();
  for (const EncounterRun* r : inJobOrder(runs)) {
    const auto key = std::make_tuple(r->local, r->sensing, r->model);
    auto it = where.find(key);
    if (it == where.end()) {
      it = where.emplace(key, out.size()).first;
      VariantSummary v;
      v.local = r->local;
      v.sensing = r->sensing;
      v.model = r->model;
      v.judged.assign(rules, 0);
      v.compliant.assign(rules, 0);
      v.safety_domain = r->safety_domain;
      out.push_back(v);
      lost.emplace_back();
      deviation.emplace_back();
    }
    VariantSummary& v = out[it->second];
    ++v.runs;
    v.reached += r->reached_goal ? 1 : 0;
    v.collisions += r->collisions;
    v.collision_runs += r->collisions > 0 ? 1 : 0;
    if (r->reached_goal && std::isfinite(r->time_lost)) lost[it->second].push_back(r->time_lost);
    if (std::isfinite(r->route_deviation)) deviation[it->second].push_back(r->route_deviation);
    bool near = false;
    for (const ShipVerdict& s : r->ships) {
      ++v.ships;
      if (std::isfinite(s.gap)) v.gaps.push_back(s.gap);
      if (!s.collided && std::isfinite(s.gap) && s.gap < r->safety_domain) {
        ++v.near_misses;
        near = true;
      }
      const std::size_t k = ruleIndex(s.rule);
      if (k < rules) {
        ++v.judged[k];
        v.compliant[k] += s.compliant ? 1 : 0;
      }
      if (s.type != s.designed) ++v.unexpected_types;
    }
    v.near_miss_runs += near ? 1 : 0;
  }
  auto meanMax = [](const std::vector<double>& x, double& mean, double& max) {
    mean = max = kNaN;
    if (x.empty()) return;
    double sum = 0.0;
    max = x.front();
    for (double e : x) sum += e, max = std::max(max, e);
    mean = sum / static_cast<double>(x.size());
  };
  for (std::size_t i = 0; i < out.size(); ++i) {
    std::sort(out[i].gaps.begin(), out[i].gaps.end());
    meanMax(lost[i], out[i].time_lost_mean, out[i].time_lost_max);
    meanMax(deviation[i], out[i].deviation_mean, out[i].deviation_max);
  }
  return out;
}

std::string encounterMarkdown(const std::vector<EncounterRun>& runs) {
  const auto summary = summarizeEncounters(runs);
  std::ostringstream out;
  const double domain = runs.empty() ? 50.0 : runs.front().safety_domain;
  out << "# Encounter benchmark\n\n";
  out << fmt::format("{} runs of {}; global planner {}. ", runs.size(), setLabel(runs),
                     runs.empty() ? std::string("-") : runs.front().global);
  out << fmt::format("A near miss is a ship passed closer than {} m hull to hull without a collision. Verdicts are the "
                     "COLREGs judge's, counted per ship under the rule of the type it latched (R17: crossing stand-on "
                     "and overtaken). Gap: the smallest hull-to-hull distance to each ship (nearest-rank percentiles "
                     "over all ships). Time lost: sailing time minus the straight-line time at service speed (runs "
                     "that reached the goal). Deviation: the largest distance from the straight start-goal line. "
                     "Type ≠ design: ships the judge latched as another type than the unaltered geometry gives.\n\n",
                     domain);
  out << "| local | sensing | model | runs | goal | collisions | near misses |";
  for (const auto& [rule, title] : ruleColumns()) out << ' ' << title << " |";
  out << " all rules | gap min / 5% / median (m) | time lost mean / max (s) | deviation mean / max (m) | type ≠ design |\n";
  out << "|---|---|---|---:|---:|---:|---:|";
  for (std::size_t i = 0; i < ruleColumns().size(); ++i) out << "---:|";
  out << "---:|---:|---:|---:|---:|\n";
  for (const VariantSummary& v : summary) {
    std::size_t judged = 0, compliant = 0;
    out << fmt::format("| {} | {} | {} | {} | {} | {} | {} |", cell(v.local), v.sensing, v.model, v.runs,
                       ratio(v.reached, v.runs), fmt::format("{} in {} runs", v.collisions, v.collision_runs),
                       fmt::format("{} in {} runs", v.near_misses, v.near_miss_runs));
    for (std::size_t k = 0; k < v.judged.size(); ++k) {
      out << ' ' << ratio(v.compliant[k], v.judged[k]) << " |";
      judged += v.judged[k];
      compliant += v.compliant[k];
    }
    out << fmt::format(" {} | {} / {} / {} | {} / {} | {} / {} | {} |\n", ratio(compliant, judged),
                       num(percentile(v.gaps, 0.0), 1), num(percentile(v.gaps, 0.05), 1),
                       num(percentile(v.gaps, 0.5), 1), num(v.time_lost_mean, 2), num(v.time_lost_max, 2),
                       num(v.deviation_mean, 1), num(v.deviation_max, 1), v.unexpected_types);
  }

  out << imazuVerdictTable(runs);

  std::size_t failed = 0;
  for (const EncounterRun& r : runs)
    for (const ShipVerdict& s : r.ships) failed += s.compliant ? 0 : 1;
  out << fmt::format("\n## Failed verdicts ({})\n\n", failed);
  if (failed == 0) return out.str() + "None.\n";
  out << "Rerun one: `usvplan simulate scenarios/imazu/imazu-NN.yaml --global astar --local PLANNER` (a random one: "
         "`usvplan bench --encounters --emit DIR --set random --seed S --count N` writes its file).\n\n";
  out << "| local | sensing | model | encounter | ship | judged (designed) | CPA (m) | gap (m) | reason |\n";
  out << "|---|---|---|---|---|---|---:|---:|---|\n";
  for (const EncounterRun* r : inJobOrder(runs))
    for (const ShipVerdict& s : r->ships) {
      if (s.compliant) continue;
      out << fmt::format("| {} | {} | {} | {} | {} | {} ({}) | {} | {} | {}{} |\n", cell(r->local), r->sensing, r->model,
                         r->name, s.ship, s.type, s.designed, num(s.cpa, 1), num(s.gap, 1), cell(s.reason),
                         s.collided ? " (collision)" : "");
    }
  return out.str();
}

std::string encounterCsv(const std::vector<EncounterRun>& runs) {
  std::ostringstream out;
  out << "local,sensing,model,runs,reached,collision_runs,collisions,ships,near_misses,near_miss_runs,safety_domain";
  for (const auto& [rule, title] : ruleColumns()) out << ",r" << rule << "_judged,r" << rule << "_compliant";
  out << ",unexpected_types,gap_min,gap_p05,gap_median,time_lost_mean,time_lost_max,deviation_mean,deviation_max\n";
  for (const VariantSummary& v : summarizeEncounters(runs)) {
    out << csvField(v.local) << ',' << v.sensing << ',' << v.model << ',' << v.runs << ',' << v.reached << ','
        << v.collision_runs << ',' << v.collisions << ',' << v.ships << ',' << v.near_misses << ',' << v.near_miss_runs
        << ',' << csvNum(v.safety_domain);
    for (std::size_t k = 0; k < v.judged.size(); ++k) out << ',' << v.judged[k] << ',' << v.compliant[k];
    out << ',' << v.unexpected_types << ',' << csvNum(percentile(v.gaps, 0.0)) << ','
        << csvNum(percentile(v.gaps, 0.05)) << ',' << csvNum(percentile(v.gaps, 0.5)) << ','
        << csvNum(v.time_lost_mean) << ',' << csvNum(v.time_lost_max) << ',' << csvNum(v.deviation_mean) << ','
        << csvNum(v.deviation_max) << '\n';
  }
  return out.str();
}

}  // namespace usvplan::bench
