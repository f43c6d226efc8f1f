#include "usvplan/study/sweep.hpp"

#include <cmath>
#include <map>
#include <sstream>

#include "usvplan/core/error.hpp"
#include "usvplan/global/planner.hpp"
#include "usvplan/sim/parameter_catalog.hpp"
#include "usvplan/sim/simulator.hpp"

namespace usvplan::study {
namespace {

double parseNumber(const std::string& text, const std::string& key) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty() || !std::isfinite(v))
    throw InputError("", "--param", "'" + text + "' is not a finite number (in " + key + ")");
  return v;
}

struct Stats {
  double mean{0}, sd{0};
};
Stats stats(const std::vector<double>& xs) {
  Stats s;
  if (xs.empty()) return {NAN, NAN};
  for (double x : xs) s.mean += x;
  s.mean /= static_cast<double>(xs.size());
  if (xs.size() > 1) {
    for (double x : xs) s.sd += (x - s.mean) * (x - s.mean);
    s.sd = std::sqrt(s.sd / static_cast<double>(xs.size() - 1));
  }
  return s;
}

}  // namespace

SweepAxis parseSweepAxis(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw InputError("", "--param", "expected KEY=V1,V2,... (e.g. planner.current_gain=0.6,1.2), got '" + text + "'");
  SweepAxis axis;
  axis.key = text.substr(0, eq);
  std::stringstream list(text.substr(eq + 1));
  std::string item;
  while (std::getline(list, item, ',')) axis.values.push_back(parseNumber(item, axis.key));
  if (axis.values.empty()) throw InputError("", "--param", "no values for " + axis.key);
  return axis;
}

Scenario withParameter(const Scenario& s, const std::string& key, double value) {
  Scenario out = s;
  auto range = [&](bool ok, const std::string& what) {
    if (!ok) throw InputError("", "--param", key + " = " + std::to_string(value) + ": " + what);
  };
  if (key.rfind("planner.", 0) == 0) {
    const std::string name = key.substr(8);
    if (!findParameter(name)) throw InputError("", "--param", "unknown planner parameter '" + name + "'");
    try {
      setParameter(out.params, name, value);
    } catch (const InputError& e) {
      range(false, e.problem());
    }
    return out;
  }
  static const std::map<std::string, double VesselSpec::*> vessel = {
      {"vessel.speed", &VesselSpec::speed},         {"vessel.max_yaw_rate", &VesselSpec::max_yaw_rate},
      {"vessel.max_accel", &VesselSpec::max_accel}, {"vessel.max_yaw_accel", &VesselSpec::max_yaw_accel},
      {"vessel.radius", &VesselSpec::radius}};
  if (auto it = vessel.find(key); it != vessel.end()) {
    range(key == "vessel.radius" ? value >= 0.0 : value > 0.0, "must be positive");
    out.vessel.*(it->second) = value;
    return out;
  }
  if (key == "inflation") {
    range(value >= 1.0, "must be >= 1");
    out.setInflation(value);
    for (Vec2 p : {out.start.position, out.goal.position}) {
      const std::string why = out.placementProblem(p);
      if (!why.empty()) throw InputError("", "--param", key + " = " + std::to_string(value) + ": " + why);
    }
    return out;
  }
  throw InputError("", "--param", "cannot sweep '" + key + "' (planner.<name>, vessel.<field> or inflation)");
}

std::vector<SweepRun> runSweep(const Scenario& base, const SweepOptions& o) {
  // The grid in row-major order: the last axis varies fastest.
  std::vector<std::vector<double>> grid{{}};
  for (const SweepAxis& a : o.axes) {
    std::vector<std::vector<double>> next;
    for (const auto& g : grid)
      for (double v : a.values) {
        auto p = g;
        p.push_back(v);
        next.push_back(std::move(p));
      }
    grid = std::move(next);
  }
  std::vector<SweepRun> runs;
  const std::size_t total = grid.size() * static_cast<std::size_t>(o.runs);
  for (const auto& point : grid) {
    Scenario s = base;
    for (std::size_t i = 0; i < o.axes.size(); ++i) s = withParameter(s, o.axes[i].key, point[i]);
    for (int k = 1; k <= o.runs; ++k) {
      SweepRun r;
      r.point = point;
      r.seed = static_cast<std::uint64_t>(k);
      if (o.local.empty()) {
        auto planner = makeGlobalPlanner(o.planner, s.params);
        PlanRequest req = voyagePlanRequest(s);
        req.budget.iterations = o.iterations;
        Rng rng(r.seed);
        const PlanResult p = planner->plan(req, rng);
        r.ok = p.feasible;
        r.path_length = p.path_length;
        r.sailing_time = p.sailing_time;
        r.compute_time = p.compute_time;
        r.path = p.path;
      } else {
        SimOptions opt;
        opt.seed = r.seed;
        opt.global_budget.iterations = o.iterations;
        const SimResult sim = simulate(s, o.planner, o.local, opt);
        r.ok = sim.reached_goal;
        r.path_length = sim.path_length;
        r.sailing_time = sim.sailing_time;
        r.compute_time = sim.compute_time;
        r.collisions = sim.collisions;
        for (const auto& t : sim.trajectory) r.path.push_back({t.x, t.y});
      }
      runs.push_back(std::move(r));
      if (o.progress) o.progress(runs.size(), total);
    }
  }
  return runs;
}

std::vector<SweepSummary> summarise(const std::vector<SweepRun>& runs, std::size_t axes) {
  (void)axes;
  std::vector<SweepSummary> out;
  std::size_t i = 0;
  while (i < runs.size()) {
    std::size_t j = i;
    std::vector<double> len, time, cpu, coll;
    SweepSummary s;
    s.point = runs[i].point;
    while (j < runs.size() && runs[j].point == s.point) {
      const SweepRun& r = runs[j++];
      ++s.runs;
      coll.push_back(r.collisions);
      cpu.push_back(r.compute_time);
      if (!r.ok) continue;
      ++s.ok;
      len.push_back(r.path_length);
      time.push_back(r.sailing_time);
    }
    const Stats l = stats(len), t = stats(time);
    s.length_mean = l.mean;
    s.length_sd = l.sd;
    s.time_mean = t.mean;
    s.time_sd = t.sd;
    s.compute_mean = stats(cpu).mean;
    s.collisions_mean = stats(coll).mean;
    out.push_back(s);
    i = j;
  }
  return out;
}

}  // namespace usvplan::study
