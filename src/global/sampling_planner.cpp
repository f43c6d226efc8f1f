#include "sampling_planner.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "usvplan/core/error.hpp"
#include "usvplan/core/timer.hpp"
#include "usvplan/cost/sailing_time.hpp"

namespace usvplan::detail {

// ---------------------------------------------------------------------------------------------
// Parts

double currentSpeedBound(const Scenario& scenario, double t0) {
  const CurrentField& field = *scenario.current;
  // The strongest current on a 100 x 100 grid over the bounds, padded by 15%. Not a proof: a
  // low bound can only make ChooseParent or Rewire skip a leg that would have helped (cost
  // optimality, never a wrong path); summing the eddies' peak speeds would be a proof but three
  // times too loose to prune anything in scene 1.
  const double h = std::max(scenario.bounds.width(), scenario.bounds.height()) / 100.0;
  double bound = 1.15 * strongestCurrent(field, scenario.bounds, h > 0.0 ? h : 1.0, t0).speed;
  if (const auto* varying = dynamic_cast<const TimeVaryingEddyField*>(&field)) {
    // The eddies move and change strength over time: allow for each at its strongest.
    for (const Eddy& e : varying->home()) bound += e.withPeakSpeed(varying->variation().peak_hi).peakSpeed();
  }
  return bound;
}

SailingTimeCost::SailingTimeCost(const Scenario& scenario, double sublength)
    : field_(*scenario.current),
      speed_(scenario.vessel.speed),
      sublength_(sublength),
      inv_top_speed_(1.0 / (scenario.vessel.speed + currentSpeedBound(scenario, 0.0))) {}

double SailingTimeCost::leg(Vec2 a, Vec2 b, double t) const { return legTime(field_, a, b, speed_, t, sublength_); }

Vec2 uniformInBounds(const Bounds& b, Rng& rng) {
  const double x = rng.uniform(b.min.x, b.max.x);
  const double y = rng.uniform(b.min.y, b.max.y);
  return {x, y};
}

Vec2 uniformInDisc(Vec2 c, double r, Rng& rng) {
  const double rho = r * std::sqrt(rng.uniform());
  const double a = rng.uniform(-kPi, kPi);
  return c + Vec2::polar(rho, a);
}

Vec2 UniformGoalSampler::sample(const SearchView& view, Rng& rng) {
  if (rng.chance(goal_bias_)) return view.request.goal;
  return uniformInBounds(bounds_, rng);
}

double rrtStarGamma(const Scenario& scenario) {
  double free_area = scenario.bounds.width() * scenario.bounds.height();
  for (const Polygon& p : scenario.inflated_islands.polygons()) free_area -= std::abs(polygonArea(p));
  free_area = std::max(free_area, 1.0);
  return 2.0 * std::sqrt(1.5) * std::sqrt(free_area / kPi);
}

// ---------------------------------------------------------------------------------------------
// The loop

namespace {

void validate(const PlanRequest& r) {
  if (r.scenario == nullptr) throw InputError("", "request", "no scenario");
  if (!r.start.finite()) throw InputError("", "start", "not a finite position");
  if (!r.goal.finite()) throw InputError("", "goal", "not a finite position");
  if (!(r.goal_tolerance >= 0.0) || !std::isfinite(r.goal_tolerance))
    throw InputError("", "goal.tolerance", "must be a finite number >= 0");
  if (r.budget.time_limit && !(*r.budget.time_limit > 0.0))
    throw InputError("", "--time-limit", "must be > 0 s");
  if (r.budget.iterations && *r.budget.iterations == 0) throw InputError("", "--iterations", "must be > 0");
}

/// Why a start or goal is unusable, or "" (placementProblem's rule, without a loader).
std::string placement(const Scenario& s, Vec2 p, const char* what) {
  if (!s.bounds.contains(p)) return fmt::format("{} ({}, {}) is outside the map bounds", what, p.x, p.y);
  if (s.inflated_islands.inside(p))
    return fmt::format("{} ({}, {}) is inside an inflated island outline", what, p.x, p.y);
  return {};
}

struct GoalChoice {
  int node{-1};
  bool final_leg{false};
  double cost{kInfinity};
};

}  // namespace

PlanResult SamplingPlanner::plan(const PlanRequest& request, Rng& rng) {
  validate(request);
  const Stopwatch watch;
  const Scenario& scenario = *request.scenario;
  const ObstacleMap& obstacles = scenario.inflated_islands;
  PlanResult result;
  result.planner = spec_.name;

  auto finish = [&](std::string message) {
    result.message = std::move(message);
    finalizePlanResult(result, request);
    if (!result.feasible && !result.path.empty())
      result.message = "the path found has a leg the current makes impossible to sail (" + result.message + ")";
    result.compute_time = watch.cpu();
    return result;
  };
  for (auto [p, what] : {std::pair{request.start, "start"}, std::pair{request.goal, "goal"}})
    if (std::string problem = placement(scenario, p, what); !problem.empty()) return finish(problem);

  SamplingParts parts = spec_.make_parts(request);
  const LegCost& cost = *parts.cost;
  const std::uint64_t max_iterations = request.budget.iterations.value_or(
      static_cast<std::uint64_t>(std::llround(params_.rrt_iterations)));
  const std::size_t max_nodes = request.budget.max_nodes.value_or(std::numeric_limits<std::size_t>::max());
  const double step = params_.step, range = params_.sampling_range;
  const double gamma = params_.rrtstar_gamma > 0.0 ? params_.rrtstar_gamma : rrtStarGamma(scenario);

  PlanningTree tree;
  tree.add(request.start, PlanningTree::kNoParent, 0.0);
  const SearchView view{tree, request, [&](int i) {
                          return request.t0 + (cost.measuresTime() ? tree.cost(i) : 0.0);
                        }};
  std::vector<int> goal_nodes;
  if (distance(request.start, request.goal) <= request.goal_tolerance) goal_nodes.push_back(0);

  std::vector<int> neighbours;
  struct Candidate {
    double bound;
    int node;
  };
  std::vector<Candidate> candidates;
  std::uint64_t iteration = 0;
  std::string stop_reason;
  while (goal_nodes.empty() || spec_.optimise) {
    if (iteration >= max_iterations) break;
    if (tree.size() >= max_nodes) {
      stop_reason = "node limit reached";
      break;
    }
    // The CPU clock is a system call: read it every 32 iterations.
    if (request.budget.time_limit && iteration % 32 == 0 && watch.cpu() >= *request.budget.time_limit) {
      stop_reason = "time limit reached";
      break;
    }
    ++iteration;

    const Vec2 q_rand = parts.sampler->sample(view, rng);
    const int near = tree.nearest(q_rand);
    const Vec2 p_near = tree.position(near);
    const Vec2 to_rand = q_rand - p_near;
    const double d_rand = to_rand.norm();
    if (!(d_rand > 1e-9)) continue;  // the sample is a node already: nothing to extend
    const Vec2 q_new = d_rand <= step ? q_rand : p_near + to_rand * (step / d_rand);
    if (!scenario.bounds.contains(q_new)) continue;
    if (!obstacles.segmentFree(p_near, q_new)) continue;  // CollisionFree
    if (parts.constraint && !parts.constraint->accept(q_new, view, rng)) continue;  // OCConstraints

    int parent = near;
    double new_cost = tree.cost(near) + cost.leg(p_near, q_new, view.clock(near));
    if (spec_.optimise) {
      // ChooseParent: candidates in order of their optimistic cost, stop once none can win.
      const double n = static_cast<double>(tree.size() + 1);
      const double radius = std::min(gamma * std::sqrt(std::log(n) / n), range);
      tree.within(q_new, radius, neighbours);
      candidates.clear();
      for (int nb : neighbours)
        if (nb != near) candidates.push_back({tree.cost(nb) + cost.lowerBound(tree.position(nb), q_new), nb});
      std::sort(candidates.begin(), candidates.end(),
                [](const Candidate& a, const Candidate& b) { return a.bound < b.bound || (a.bound == b.bound && a.node < b.node); });
      for (const Candidate& c : candidates) {
        if (c.bound >= new_cost) break;
        const Vec2 p = tree.position(c.node);
        const double through = tree.cost(c.node) + cost.leg(p, q_new, view.clock(c.node));
        if (through < new_cost && obstacles.segmentFree(p, q_new)) {
          new_cost = through;
          parent = c.node;
        }
      }
    }
    if (!std::isfinite(new_cost)) continue;  // no neighbour can sail to q_new
    const int added = tree.add(q_new, parent, new_cost);
    if (distance(q_new, request.goal) <= request.goal_tolerance) goal_nodes.push_back(added);

    if (spec_.optimise) {
      // Rewire: q_new -> neighbour, in the direction of travel.
      const double t_new = view.clock(added);
      for (int nb : neighbours) {
        if (nb == parent) continue;
        const Vec2 p = tree.position(nb);
        if (new_cost + cost.lowerBound(q_new, p) >= tree.cost(nb)) continue;
        const double via = new_cost + cost.leg(q_new, p, t_new);
        if (via < tree.cost(nb) && obstacles.segmentFree(q_new, p)) tree.reparent(nb, added, via);
      }
    }
  }
  result.iterations = iteration;
  result.tree_size = tree.size();
  if (request.record_tree) result.tree = tree.edges();

  // The best goal-region node, finishing with a leg onto the goal itself when that leg is free.
  GoalChoice best;
  for (int g : goal_nodes) {
    const Vec2 p = tree.position(g);
    GoalChoice c{g, false, tree.cost(g)};
    if (p != request.goal && obstacles.segmentFree(p, request.goal)) {
      const double leg = cost.leg(p, request.goal, view.clock(g));
      if (std::isfinite(leg)) c = {g, true, tree.cost(g) + leg};
    }
    if (c.cost < best.cost) best = c;
  }
  const std::string budget_note =
      fmt::format("{} iterations, {} nodes{}", iteration, tree.size(), stop_reason.empty() ? "" : ", " + stop_reason);
  if (best.node < 0)
    return finish(fmt::format("no path reached the goal region ({} m around the goal) after {}",
                              request.goal_tolerance, budget_note));
  result.path = tree.pathTo(best.node);
  if (best.final_leg) result.path.push_back(request.goal);
  result.extra.emplace_back("tree_path_cost", best.cost);
  result.extra.emplace_back("goal_region_nodes", static_cast<double>(goal_nodes.size()));
  if (spec_.post_process) spec_.post_process(result.path, request, result.extra);
  result.feasible = true;
  return finish(budget_note);
}

}  // namespace usvplan::detail
