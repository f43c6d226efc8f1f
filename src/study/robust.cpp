#include "usvplan/study/robust.hpp"

#include <algorithm>
#include <cmath>
#include <exception>

#include <fmt/format.h>

#include "usvplan/core/error.hpp"
#include "usvplan/core/rng.hpp"
#include "usvplan/core/timer.hpp"
#include "usvplan/cost/sailing_time.hpp"
#include "usvplan/report/plan_json.hpp"
#include "usvplan/data/scenario_loader.hpp"
#include "usvplan/report/sim_json.hpp"
#include "usvplan/local/planner.hpp"
#include "usvplan/sim/collision.hpp"

namespace usvplan::study {

const char* intentName(ScenarioIntent intent) {
  switch (intent) {
    case ScenarioIntent::Valid:
      return "valid";
    case ScenarioIntent::Refused:
      return "refused";
    case ScenarioIntent::Infeasible:
      return "infeasible";
  }
  return "?";
}

// ---------------------------------------------------------------------------------------------
// The generator
// ---------------------------------------------------------------------------------------------

namespace {

/// Two decimals: short YAML, and the value the loader reads back is the value checked here.
double r2(double x) { return std::round(x * 100.0) / 100.0; }
Vec2 r2(Vec2 p) { return {r2(p.x), r2(p.y)}; }
std::string num(double x) { return fmt::format("{}", x); }
std::string pt(Vec2 p) { return fmt::format("[{}, {}]", p.x, p.y); }

struct DraftIsland {
  Polygon poly;               ///< as the loader will store it (a circle as its 72-gon)
  Vec2 centre;                ///< inside the island (the polygon is star-shaped about it)
  std::optional<double> circle_radius;
};

struct DraftEddy {
  Vec2 center, a;
  double core{0};
  std::string model;
};

struct DraftShip {
  std::string name;
  double radius{0};
  Vec2 start, velocity;
};

struct Draft {
  Bounds bounds;
  Vec2 start, goal;
  std::optional<double> heading;
  double tolerance{10};
  double speed{10}, radius{3};
  double inflation{1};
  Vec2 uniform;
  std::vector<DraftEddy> eddies;
  bool variation{false};
  double jitter{0}, peak_lo{0}, peak_hi{0}, period{30};
  std::uint64_t variation_seed{0};
  std::vector<DraftIsland> islands;
  std::vector<DraftShip> ships;
  double sim_time_limit{120}, grid_resolution{5}, reference_resolution{5};
  // Deliberate defects (ScenarioIntent::Refused).
  bool reversed_bounds{false}, unknown_key{false}, nan_eddy{false}, duplicate_ship{false},
      two_point_polygon{false}, bowtie{false}, zero_resolution{false};
};

DraftIsland makeIsland(Rng& rng, const Bounds& b) {
  const double side = std::min(b.width(), b.height());
  DraftIsland isl;
  const Vec2 c = r2(Vec2{rng.uniform(b.min.x - 0.05 * b.width(), b.max.x + 0.05 * b.width()),
                         rng.uniform(b.min.y - 0.05 * b.height(), b.max.y + 0.05 * b.height())});
  const double r = std::max(6.0, rng.uniform(0.03, 0.13) * side);
  isl.centre = c;
  const auto kind = rng.below(3);
  if (kind == 2) {
    isl.circle_radius = r2(r);
    isl.poly = circlePolygon(c, *isl.circle_radius);
    return isl;
  }
  // Convex (every vertex on one circle) or star-shaped (radii vary): angles in order with a
  // jitter of under half the spacing, so the polygon is simple and star-shaped about c.
  const bool star = kind == 1;
  const int k = star ? 5 + static_cast<int>(rng.below(10)) : 3 + static_cast<int>(rng.below(8));
  const double gap = kTwoPi / k, phase = rng.uniform(0, kTwoPi);
  for (int j = 0; j < k; ++j) {
    const double a = phase + gap * (j + rng.uniform(-0.3, 0.3));
    const double rho = star ? r * rng.uniform(0.4, 1.0) : r;
    isl.poly.push_back(r2(c + Vec2::polar(rho, a)));
  }
  return isl;
}

std::string toYaml(const Draft& d, const std::string& name, const std::string& description) {
  std::string y = "format: 1\n";
  y += fmt::format("name: {}\n", name);
  y += fmt::format("description: \"{}\"\n", description);
  if (d.reversed_bounds)
    y += fmt::format("bounds: [{}, {}]\n", pt(d.bounds.max), pt(d.bounds.min));
  else
    y += fmt::format("bounds: [{}, {}]\n", pt(d.bounds.min), pt(d.bounds.max));
  y += fmt::format("start: {{position: {}{}}}\n", pt(d.start), d.heading ? ", heading: " + num(*d.heading) : "");
  y += fmt::format("goal: {{position: {}, tolerance: {}}}\n", pt(d.goal), num(d.tolerance));
  y += fmt::format("vessel: {{speed: {}, radius: {}{}}}\n", num(d.speed), num(d.radius),
                   d.unknown_key ? ", colour: red" : "");
  if (!d.eddies.empty() || d.uniform != Vec2{} || d.nan_eddy) {
    y += "current:\n";
    if (d.uniform != Vec2{}) y += fmt::format("  uniform: {}\n", pt(d.uniform));
    if (!d.eddies.empty() || d.nan_eddy) {
      y += "  eddies:\n";
      for (const DraftEddy& e : d.eddies)
        y += fmt::format("    - {{center: {}, a: {}, core_radius: {}, model: {}}}\n", pt(e.center), pt(e.a),
                         num(e.core), e.model);
      if (d.nan_eddy) y += "    - {center: [.nan, 0], a: [10, 10], core_radius: 5}\n";
    }
    if (d.variation)
      y += fmt::format("  variation: {{center_jitter: {}, peak_speed: [{}, {}], period: {}, seed: {}}}\n", num(d.jitter),
                       num(d.peak_lo), num(d.peak_hi), num(d.period), d.variation_seed);
  }
  if (!d.islands.empty() || d.bowtie || d.two_point_polygon) {
    y += fmt::format("obstacles:\n  inflation: {}\n  static:\n", num(d.inflation));
    for (const DraftIsland& isl : d.islands) {
      if (isl.circle_radius) {
        y += fmt::format("    - circle: {{center: {}, radius: {}}}\n", pt(isl.centre), num(*isl.circle_radius));
        continue;
      }
      std::string verts;
      for (const Vec2& v : isl.poly) verts += (verts.empty() ? "" : ", ") + pt(v);
      y += fmt::format("    - polygon: [{}]\n", verts);
    }
    const Vec2 c = d.bounds.min;
    if (d.bowtie)
      y += fmt::format("    - polygon: [{}, {}, {}, {}]\n", pt(c), pt(c + Vec2{10, 10}), pt(c + Vec2{10, 0}),
                       pt(c + Vec2{0, 10}));
    if (d.two_point_polygon) y += fmt::format("    - polygon: [{}, {}]\n", pt(c), pt(c + Vec2{10, 10}));
  } else if (d.inflation != 1.0) {
    y += fmt::format("obstacles: {{inflation: {}}}\n", num(d.inflation));
  }
  if (!d.ships.empty()) {
    y += "ships:\n";
    for (std::size_t i = 0; i < d.ships.size(); ++i) {
      const DraftShip& s = d.ships[i];
      const std::string nm = d.duplicate_ship && i + 1 == d.ships.size() && i > 0 ? d.ships[0].name : s.name;
      y += fmt::format("  - {{name: {}, radius: {}, start: {}, velocity: {}}}\n", nm, num(s.radius), pt(s.start),
                       pt(s.velocity));
    }
  }
  y += fmt::format("planner: {{sim_time_limit: {}, grid_resolution: {}, reference_resolution: {}}}\n",
                   num(d.sim_time_limit), d.zero_resolution ? "0" : num(d.grid_resolution), num(d.reference_resolution));
  return y;
}

}  // namespace

GeneratedScenario generateScenario(std::uint64_t seed, std::uint64_t index, const GeneratorOptions& o) {
  Rng rng = Rng::stream(seed, index);
  GeneratedScenario g;
  g.seed = seed;
  g.index = index;
  const double u = rng.uniform();
  g.intent = u < o.refused_share                        ? ScenarioIntent::Refused
             : u < o.refused_share + o.infeasible_share ? ScenarioIntent::Infeasible
                                                        : ScenarioIntent::Valid;
  const bool infeasible = g.intent == ScenarioIntent::Infeasible;

  Draft d;
  const double W = r2(rng.uniform(150, 900)), H = r2(rng.uniform(150, 900));
  d.bounds.min = r2(Vec2{rng.uniform(-2000, 2000), rng.uniform(-2000, 2000)});
  d.bounds.max = r2(d.bounds.min + Vec2{W, H});
  const Bounds& b = d.bounds;
  d.speed = r2(rng.uniform(3, 12));
  d.radius = r2(rng.uniform(0.5, 5));
  d.inflation = rng.chance(0.2) ? 1.0 : r2(rng.uniform(1.05, 1.5));
  d.tolerance = r2(rng.uniform(3, 15));
  if (rng.chance(0.7)) d.heading = r2(rng.uniform(-3.1, 3.1));

  const int n_islands = static_cast<int>(rng.below(static_cast<std::uint64_t>(infeasible ? 3 : o.max_islands + 1)));
  for (int i = 0; i < n_islands; ++i) d.islands.push_back(makeIsland(rng, b));

  // Start and goal in free water (1 m clear of every inflated outline, inside the bounds),
  // the goal mostly far from the start; with no room left, drop islands until there is.
  const double side = std::min(W, H);
  auto place = [&](const ObstacleMap& inflated, std::optional<Vec2> from) -> std::optional<Vec2> {
    for (int attempt = 0; attempt < 200; ++attempt) {
      const Vec2 p = r2(Vec2{rng.uniform(b.min.x + 1, b.max.x - 1), rng.uniform(b.min.y + 1, b.max.y - 1)});
      if (inflated.inside(p) || inflated.clearance(p) < 1.0) continue;
      if (from) {
        const double dmin = infeasible || attempt < 150 ? std::max(0.4 * side, 3.0 * d.tolerance) : 0.0;
        if (distance(p, *from) < dmin) continue;
      }
      return p;
    }
    return std::nullopt;
  };
  for (;;) {
    std::vector<Polygon> polys;
    for (const DraftIsland& isl : d.islands) polys.push_back(isl.poly);
    const ObstacleMap inflated = ObstacleMap(polys).inflated(d.inflation);
    const auto s = place(inflated, std::nullopt);
    const auto gl = s ? place(inflated, s) : std::nullopt;
    if (s && gl) {
      d.start = *s;
      d.goal = *gl;
      break;
    }
    if (d.islands.empty()) {  // cannot happen on a map >= 150 m wide; keep the loop finite anyway
      d.start = r2(b.min + Vec2{W, H} * 0.25);
      d.goal = r2(b.min + Vec2{W, H} * 0.75);
      break;
    }
    d.islands.pop_back();
  }
  const double trip = distance(d.start, d.goal);

  if (infeasible) {
    // Flowing from the goal towards the start, faster than the vessel: every leg with a
    // component towards the goal has c·t < 0 and |c| > V, so its ground speed is negative.
    d.uniform = r2((d.start - d.goal).normalized() * (d.speed * rng.uniform(1.25, 2.0)));
    g.defect = fmt::format("uniform current {:.2f} m/s from the goal side, vessel {} m/s", d.uniform.norm(), d.speed);
  } else {
    if (rng.chance(0.3)) d.uniform = r2(Vec2::polar(rng.uniform(0, 0.3) * d.speed, rng.uniform(-kPi, kPi)));
    const int n_eddies = static_cast<int>(rng.below(static_cast<std::uint64_t>(o.max_eddies + 1)));
    static const char* const models[] = {"spiral", "spiral", "literal", "lamb-oseen"};
    for (int i = 0; i < n_eddies; ++i) {
      DraftEddy e;
      e.center = r2(Vec2{rng.uniform(b.min.x, b.max.x), rng.uniform(b.min.y, b.max.y)});
      e.core = r2(rng.uniform(5, 60));
      // Peak speed (on the core rim) a share of the vessel's speed, now and then above it.
      const double peak = rng.uniform(0.1, 1.2) * d.speed;
      const double big = peak * e.core / std::sqrt(2.0), small = big * rng.uniform(0.1, 1.0);
      const bool x_big = rng.chance(0.5);
      e.a = r2(Vec2{(x_big ? big : small) * (rng.chance(0.5) ? 1 : -1), (x_big ? small : big) * (rng.chance(0.5) ? 1 : -1)});
      if (e.a.x == 0.0 && e.a.y == 0.0) e.a = {1, 1};
      e.model = models[rng.below(4)];
      d.eddies.push_back(e);
    }
    if (!d.eddies.empty() && rng.chance(0.1)) {
      d.variation = true;
      d.jitter = r2(rng.uniform(0, 30));
      d.peak_lo = r2(rng.uniform(0.1, 0.5) * d.speed);
      d.peak_hi = r2(d.peak_lo + rng.uniform(0, 0.4) * d.speed);
      d.period = r2(rng.uniform(10, 60));
      d.variation_seed = rng.below(1000);
    }
  }
  const int n_ships = static_cast<int>(rng.below(static_cast<std::uint64_t>(o.max_ships + 1)));
  for (int i = 0; i < n_ships; ++i) {
    DraftShip s;
    s.name = fmt::format("S{}", i + 1);
    s.radius = r2(rng.uniform(1, 8));
    s.start = r2(Vec2{rng.uniform(b.min.x - 0.2 * W, b.max.x + 0.2 * W), rng.uniform(b.min.y - 0.2 * H, b.max.y + 0.2 * H)});
    s.velocity = r2(Vec2::polar(rng.uniform(0, 6), rng.uniform(-kPi, kPi)));
    d.ships.push_back(s);
  }
  d.sim_time_limit = std::round(std::min(300.0, 2.5 * trip / d.speed + 30.0));
  d.grid_resolution = r2(rng.uniform(4, 8));
  d.reference_resolution = r2(rng.uniform(4, 8));

  if (g.intent == ScenarioIntent::Refused) {
    switch (rng.below(11)) {
      case 0: {
        if (d.islands.empty()) d.islands.push_back(makeIsland(rng, b));
        d.start = d.islands.front().centre;  // inside the real island, so inside the inflated one
        g.defect = "start inside island 0";
        break;
      }
      case 1:
        d.goal = d.bounds.max + Vec2{10, 10};
        g.defect = "goal outside the bounds";
        break;
      case 2:
        d.bowtie = true;
        g.defect = "self-intersecting (bow-tie) polygon";
        break;
      case 3:
        d.speed = -d.speed;
        g.defect = "negative vessel speed";
        break;
      case 4:
        d.unknown_key = true;
        g.defect = "unknown key vessel.colour";
        break;
      case 5:
        d.nan_eddy = true;
        g.defect = "NaN eddy centre";
        break;
      case 6:
        while (d.ships.size() < 2)
          d.ships.push_back({fmt::format("S{}", d.ships.size() + 1), 3.0, d.bounds.min, {1, 0}});
        d.duplicate_ship = true;
        g.defect = "two ships with one name";
        break;
      case 7:
        d.reversed_bounds = true;
        g.defect = "bounds given max first";
        break;
      case 8:
        d.two_point_polygon = true;
        g.defect = "polygon of two points";
        break;
      case 9:
        d.zero_resolution = true;
        g.defect = "planner.grid_resolution 0";
        break;
      default:
        d.tolerance = 0;
        g.defect = "goal tolerance 0";
        break;
    }
  }
  g.yaml = toYaml(d, fmt::format("robust-{}-{}", seed, index),
                  fmt::format("usvplan robust: seed {}, scenario {} ({}{})", seed, index, intentName(g.intent),
                              g.defect.empty() ? "" : ": " + g.defect));
  return g;
}

// ---------------------------------------------------------------------------------------------
// The invariants
// ---------------------------------------------------------------------------------------------

namespace {

constexpr double kRelTol = 0.005;  // reported figures vs recomputation

bool close(double reported, double recomputed) {
  return std::abs(reported - recomputed) <= kRelTol * std::abs(recomputed) + 1e-9;
}

void walkJson(const nlohmann::json& j, const std::string& at, const std::string& run, std::vector<Violation>& out) {
  if (out.size() >= 3) return;  // the first few are enough to find the writer at fault
  if (j.is_number_float()) {
    if (!std::isfinite(j.get<double>())) out.push_back({"non-finite-json", run, fmt::format("{} is {}", at, j.get<double>())});
  } else if (j.is_object()) {
    for (const auto& [k, v] : j.items()) walkJson(v, at + "." + k, run, out);
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) walkJson(j[i], fmt::format("{}[{}]", at, i), run, out);
  }
}

}  // namespace

std::vector<Violation> checkJsonFinite(const nlohmann::json& j, const std::string& run) {
  std::vector<Violation> out;
  walkJson(j, "$", run, out);
  return out;
}

std::vector<Violation> checkPlan(const Scenario& sc, const PlanRequest& req, const PlanResult& r, const std::string& run) {
  std::vector<Violation> out;
  auto bad = [&](const char* kind, std::string detail) { out.push_back({kind, run, std::move(detail)}); };
  if (!(r.compute_time >= 0.0) || !std::isfinite(r.compute_time))
    bad("bad-compute-time", fmt::format("compute_time {}", r.compute_time));
  if (!r.feasible) {
    if (r.message.empty()) bad("infeasible-without-message", "feasible = false and no message says why");
    return out;
  }
  if (r.path.size() < 2) {
    bad("short-path", fmt::format("feasible with {} path point(s)", r.path.size()));
    return out;
  }
  for (std::size_t i = 0; i < r.path.size(); ++i)
    if (!r.path[i].finite()) {
      bad("non-finite-path", fmt::format("path[{}] = ({}, {})", i, r.path[i].x, r.path[i].y));
      return out;
    }
  if (distance(r.path.front(), req.start) > 1e-9 * (1.0 + req.start.norm()))
    bad("path-start", fmt::format("path starts at ({}, {}), the start is ({}, {})", r.path.front().x, r.path.front().y,
                                  req.start.x, req.start.y));
  const double miss = distance(r.path.back(), req.goal);
  if (miss > req.goal_tolerance * (1.0 + 1e-9) + 1e-9)
    bad("path-goal", fmt::format("path ends {:.6g} m from the goal, tolerance {} m", miss, req.goal_tolerance));
  for (std::size_t i = 1; i < r.path.size(); ++i)
    if (!sc.inflated_islands.segmentFree(r.path[i - 1], r.path[i])) {
      const auto near = sc.inflated_islands.nearest(r.path[i - 1]);
      bad("leg-in-island", fmt::format("leg {} ({}, {}) -> ({}, {}) touches inflated island {}", i - 1, r.path[i - 1].x,
                                       r.path[i - 1].y, r.path[i].x, r.path[i].y, near.index));
      break;
    }
  for (std::size_t i = 0; i < r.path.size(); ++i)
    if (!sc.bounds.contains(r.path[i])) {
      bad("path-outside-bounds", fmt::format("path[{}] = ({}, {}) lies outside the bounds", i, r.path[i].x, r.path[i].y));
      break;
    }
  const double length = pathLength(r.path);
  if (!close(r.path_length, length))
    bad("length-mismatch", fmt::format("path_length {} but eq. 4 of the path gives {}", r.path_length, length));
  const double time = pathTime(*sc.current, r.path, sc.vessel.speed, req.t0);
  if (!std::isfinite(r.sailing_time) || !std::isfinite(time))
    bad("infinite-time-feasible", fmt::format("feasible but sailing_time {} (eq. 6 of the path: {})", r.sailing_time, time));
  else if (!close(r.sailing_time, time))
    bad("time-mismatch", fmt::format("sailing_time {} but eq. 6 of the path gives {}", r.sailing_time, time));
  return out;
}

int recountCollisions(const Scenario& sc, const std::vector<TrajectorySample>& traj) {
  std::vector<ContactLatch> ship_latch(sc.ships.size()), island_latch(sc.islands.size());
  int events = 0;
  for (std::size_t k = 1; k < traj.size(); ++k) {
    const Vec2 a{traj[k - 1].x, traj[k - 1].y}, b{traj[k].x, traj[k].y};
    for (std::size_t i = 0; i < sc.ships.size(); ++i) {
      const Vec2 s0 = sc.ships[i].at(traj[k - 1].t).position, s1 = sc.ships[i].at(traj[k].t).position;
      events += ship_latch[i].update(discContact(a, b, s0, s1, sc.vessel.radius + sc.ships[i].radius));
    }
    std::vector<std::optional<StepInterval>> touching(sc.islands.size());
    for (const IslandContact& c : islandContacts(sc.islands, a, b, sc.vessel.radius))
      touching[static_cast<std::size_t>(c.island)] = c.when;
    for (std::size_t i = 0; i < island_latch.size(); ++i) events += island_latch[i].update(touching[i]);
  }
  return events;
}

std::vector<Violation> checkSimulation(const Scenario& sc, const SimResult& r, const std::string& run) {
  std::vector<Violation> out;
  auto bad = [&](const char* kind, std::string detail) { out.push_back({kind, run, std::move(detail)}); };
  if (!r.reached_goal && r.message.empty()) bad("failure-without-message", "goal not reached and no message says why");
  if (!r.global_paths.empty() && r.first_plan.planner != "given")
    for (Violation& v : checkPlan(sc, PlanRequest::fromScenario(sc), r.first_plan, run + " first plan"))
      out.push_back(std::move(v));
  for (std::size_t k = 1; k < r.global_paths.size(); ++k) {  // replans start where the vessel was
    const auto& p = r.global_paths[k];
    for (std::size_t i = 1; i < p.size(); ++i)
      if (!sc.inflated_islands.segmentFree(p[i - 1], p[i])) {
        bad("leg-in-island", fmt::format("replan {} leg {} touches an inflated island", k, i - 1));
        break;
      }
    if (!p.empty() && distance(p.back(), sc.goal.position) > sc.goal.tolerance * (1.0 + 1e-9) + 1e-9)
      bad("path-goal", fmt::format("replan {} ends {:.6g} m from the goal", k, distance(p.back(), sc.goal.position)));
  }
  const auto& tr = r.trajectory;
  if (tr.empty()) {
    if (!r.global_paths.empty()) bad("empty-trajectory", "a global plan but no trajectory");
    if (r.reached_goal) bad("false-arrival", "reached_goal with no trajectory");
    return out;
  }
  if (distance(Vec2{tr[0].x, tr[0].y}, sc.start.position) > 1e-9 * (1.0 + sc.start.position.norm()))
    bad("sim-start", fmt::format("trajectory starts at ({}, {})", tr[0].x, tr[0].y));
  for (std::size_t k = 0; k < tr.size(); ++k) {
    const auto& s = tr[k];
    if (!std::isfinite(s.t) || !std::isfinite(s.x) || !std::isfinite(s.y) || !std::isfinite(s.heading) ||
        !std::isfinite(s.u) || !std::isfinite(s.r)) {
      bad("non-finite-trajectory", fmt::format("sample {} at t = {}", k, s.t));
      return out;
    }
    if (k > 0 && !(s.t > tr[k - 1].t)) {
      bad("trajectory-time", fmt::format("sample {}: t = {} after {}", k, s.t, tr[k - 1].t));
      return out;
    }
  }
  double sailed = 0.0, last = 0.0, closest = kInfinity;
  for (std::size_t k = 1; k < tr.size(); ++k) {
    const Vec2 a{tr[k - 1].x, tr[k - 1].y}, b{tr[k].x, tr[k].y};
    last = distance(a, b);
    sailed += last;
    if (k + 1 < tr.size()) closest = std::min(closest, pointSegmentDistance(sc.goal.position, a, b));
  }
  if (!(r.path_length <= sailed * (1 + 1e-9) + 1e-9 && r.path_length >= sailed - last - 1e-6))
    bad("distance-mismatch", fmt::format("path_length {} but the trajectory is {} m (last step {} m)", r.path_length, sailed, last));
  const Vec2 pa{tr[tr.size() > 1 ? tr.size() - 2 : 0].x, tr[tr.size() > 1 ? tr.size() - 2 : 0].y};
  const Vec2 pb{tr.back().x, tr.back().y};
  const double final_gap = pointSegmentDistance(sc.goal.position, pa, pb);
  if (r.reached_goal && final_gap > sc.goal.tolerance + 1e-6)
    bad("false-arrival", fmt::format("reached_goal but the last step passes {:.6g} m from the goal", final_gap));
  if (!r.reached_goal && std::min(closest, final_gap) < sc.goal.tolerance - 1e-6)
    bad("missed-arrival", fmt::format("goal not reached although the track came within {:.6g} m (tolerance {} m)",
                                      std::min(closest, final_gap), sc.goal.tolerance));
  const double limit = SimParams::from(sc.params).sim_time_limit;
  if (!(r.sailing_time >= 0.0 && r.sailing_time <= limit + 1e-6))
    bad("sim-time", fmt::format("sailing_time {} outside [0, sim_time_limit {}]", r.sailing_time, limit));
  const int recount = recountCollisions(sc, tr);
  if (recount != r.collisions || static_cast<std::size_t>(r.collisions) != r.collision_events.size())
    bad("collision-recount", fmt::format("collisions {} ({} events) but the trajectory recount gives {}", r.collisions,
                                         r.collision_events.size(), recount));
  return out;
}

// ---------------------------------------------------------------------------------------------
// The runner
// ---------------------------------------------------------------------------------------------

namespace {

/// The reference gets its own expansion budget; the other lattice planners keep their default
/// (unbounded expansions, under the time limit); every other planner counts iterations.
PlanBudget budgetFor(const std::string& planner, const RobustOptions& o) {
  PlanBudget b;
  b.time_limit = o.time_limit;
  b.max_nodes = o.max_nodes;
  const GlobalPlannerTraits traits = globalPlannerTraits(planner);
  if (traits.reference) b.iterations = o.reference_expansions;
  else if (!traits.grid_based) b.iterations = o.sampling_iterations;
  return b;
}

bool stoppedByClock(const std::string& message) {
  return message.find("time limit") != std::string::npos;
}

}  // namespace

RobustSummary runRobustness(const RobustOptions& o) {
  std::vector<std::string> planners = o.planners;
  if (planners.empty())  // the reference runs only every reference_every scenarios (below)
    for (const GlobalPlannerEntry& e : globalPlannerRegistry().entries())
      if (!e.traits().reference) planners.push_back(e.name);
  std::vector<std::string> locals = o.locals.empty() ? localPlannerNames() : o.locals;
  for (const std::string& n : planners) (void)globalPlannerRegistry().get(n);  // unknown names: InputError now
  for (const std::string& n : locals) (void)localPlannerRegistry().get(n);

  RobustSummary sum;
  const Stopwatch total;
  std::uint64_t valid_seen = 0;
  for (std::uint64_t i = o.first; i < o.first + o.count; ++i) {
    const GeneratedScenario g = generateScenario(o.seed, i, o.generator);
    ++sum.scenarios;
    auto add = [&](Violation v) {
      ++sum.by_kind[v.kind];
      sum.violations.push_back({i, g.intent, g.yaml, std::move(v)});
    };
    auto addAll = [&](std::vector<Violation> vs) {
      for (Violation& v : vs) add(std::move(v));
    };

    std::optional<Scenario> sc;
    try {
      sc = loadScenarioFromString(g.yaml, ".", fmt::format("robust-{}-{}.yaml", o.seed, i));
    } catch (const InputError& e) {
      if (g.intent != ScenarioIntent::Refused)
        add({"valid-refused", "load", e.what()});
      else if (e.problem().empty())
        add({"refusal-without-message", "load", g.defect});
      ++sum.refused;
    } catch (const std::exception& e) {
      add({"exception", "load", e.what()});
    }
    if (sc && g.intent == ScenarioIntent::Refused) add({"malformed-accepted", "load", "the loader accepted: " + g.defect});
    if (!sc || g.intent == ScenarioIntent::Refused) {
      if (o.progress) o.progress(i - o.first + 1, o.count, sum.violations.size());
      continue;
    }
    const bool must_fail = g.intent == ScenarioIntent::Infeasible;

    std::vector<std::string> run_planners = planners;
    if (o.reference_every > 0 && i % o.reference_every == 0)
      for (const GlobalPlannerEntry& e : globalPlannerRegistry().entries())
        if (e.traits().reference && std::find(run_planners.begin(), run_planners.end(), e.name) == run_planners.end())
          run_planners.push_back(e.name);
    for (std::size_t k = 0; k < run_planners.size(); ++k) {
      const std::string& name = run_planners[k];
      PlanRequest req = voyagePlanRequest(*sc);
      req.budget = budgetFor(name, o);
      Rng rng = Rng::stream(o.seed ^ 0x5EED0F0B0B0ull, i * 64 + k);
      const Stopwatch sw;
      PlanResult r;
      try {
        r = makeGlobalPlanner(name, sc->params)->plan(req, rng);
      } catch (const std::exception& e) {
        add({"exception", name, e.what()});
        continue;
      }
      const double cpu = sw.cpu();
      sum.cpu_by_run[name] += cpu;
      ++sum.plan_runs;
      ++(r.feasible ? sum.feasible_plans : sum.infeasible_plans);
      if (stoppedByClock(r.message)) ++sum.time_limit_stops;
      addAll(checkPlan(*sc, req, r, name));
      addAll(checkJsonFinite(planResultToJson(r), name));
      if (must_fail && r.feasible) add({"infeasible-accepted", name, "feasible although " + g.defect});
      if (cpu > o.time_limit * o.overrun_slack + 1.0)
        add({"budget-overrun", name, fmt::format("{:.2f} s CPU with a time limit of {} s", cpu, o.time_limit)});
    }

    if (o.simulate_every > 0 && valid_seen++ % o.simulate_every == 0 && !planners.empty()) {
      const std::string& global = planners[i % planners.size()];
      for (std::size_t k = 0; k < locals.size(); ++k) {
        const std::string run = fmt::format("sim {}/{}", global, locals[k]);
        SimOptions opt;
        opt.seed = splitmix64(o.seed * 1000003u + i * 16 + k);
        opt.global_budget = budgetFor(global, o);
        const Stopwatch sw;
        SimResult r;
        try {
          r = simulate(*sc, global, locals[k], opt);
        } catch (const std::exception& e) {
          add({"exception", run, e.what()});
          continue;
        }
        const double cpu = sw.cpu();
        sum.cpu_by_run["sim " + locals[k]] += cpu;
        ++sum.sim_runs;
        if (r.reached_goal) ++sum.goals_reached;
        addAll(checkSimulation(*sc, r, run));
        addAll(checkJsonFinite(simResultToJson(r, &*sc), run));
        if (must_fail && r.reached_goal) add({"infeasible-accepted", run, "goal reached although " + g.defect});
        const double plans = 1.0 + r.replans + r.failed_replans;
        if (cpu > plans * (o.time_limit * o.overrun_slack + 1.0) + 120.0)
          add({"budget-overrun", run, fmt::format("{:.1f} s CPU for {} plans", cpu, plans)});
      }
    }
    if (o.progress) o.progress(i - o.first + 1, o.count, sum.violations.size());
  }
  sum.cpu_seconds = total.cpu();
  return sum;
}

nlohmann::json violationToJson(std::uint64_t seed, const ScenarioViolation& v) {
  return {{"seed", seed},          {"index", v.index},         {"intent", intentName(v.intent)},
          {"kind", v.violation.kind}, {"run", v.violation.run}, {"detail", v.violation.detail},
          {"yaml", v.yaml}};
}

}  // namespace usvplan::study
