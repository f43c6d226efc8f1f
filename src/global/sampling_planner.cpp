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

CurrentSpeedGrid::CurrentSpeedGrid(const Scenario& scenario, double t0, double cell, double spacing)
    : origin_(scenario.bounds.min) {
  const Bounds& b = scenario.bounds;
  if (!(cell > 0.0)) cell = std::max(20.0, std::max(b.width(), b.height()) / 256.0);
  if (!(spacing > 0.0)) spacing = std::min(cell / 4.0, std::max(5.0, 2.5 * scenario.current->integrationStep()));
  // A large map gets larger cells, so that the table and its samples stay bounded (a 10^7 m map
  // at 20 m cells would be 2.5e11 cells): at most kMaxCells cells, kMaxSamplesPerSide per side.
  cell = std::max(cell, std::sqrt(b.width() * b.height() / kMaxCells));
  cell = std::max({cell, b.width() / kMaxCellsPerSide, b.height() / kMaxCellsPerSide});
  cell_ = cell;
  nx_ = std::max(1, static_cast<int>(std::ceil(b.width() / cell)));
  ny_ = std::max(1, static_cast<int>(std::ceil(b.height() / cell)));
  const int per = std::clamp(static_cast<int>(std::ceil(cell / spacing)), 1, kMaxSamplesPerSide);  // samples per cell side
  const double h = cell / per;
  // One lattice of samples, shared by neighbouring cells along their common edges.
  const int sx = nx_ * per + 1, sy = ny_ * per + 1;
  std::vector<double> speed(static_cast<std::size_t>(sx) * static_cast<std::size_t>(sy));
  for (int j = 0; j < sy; ++j)
    for (int i = 0; i < sx; ++i)
      speed[static_cast<std::size_t>(j) * static_cast<std::size_t>(sx) + static_cast<std::size_t>(i)] =
          scenario.current->at(origin_ + Vec2{i * h, j * h}, t0).norm();
  double extra = 0.0;
  if (const auto* varying = dynamic_cast<const TimeVaryingEddyField*>(scenario.current.get()))
    for (const Eddy& e : varying->home()) extra += e.withPeakSpeed(varying->variation().peak_hi).peakSpeed();
  bound_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), 0.0);
  for (int cy = 0; cy < ny_; ++cy)
    for (int cx = 0; cx < nx_; ++cx) {
      double m = 0.0;
      for (int j = cy * per; j <= (cy + 1) * per; ++j)
        for (int i = cx * per; i <= (cx + 1) * per; ++i)
          m = std::max(m, speed[static_cast<std::size_t>(j) * static_cast<std::size_t>(sx) + static_cast<std::size_t>(i)]);
      const double v = 1.15 * m + extra;
      bound_[static_cast<std::size_t>(cy) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(cx)] = v;
      overall_ = std::max(overall_, v);
    }
}

double CurrentSpeedGrid::maxOver(Vec2 lo, Vec2 hi) const {
  auto cellOf = [&](double v, double o, int n) {
    return std::clamp(static_cast<int>(std::floor((v - o) / cell_)), 0, n - 1);
  };
  const int x0 = cellOf(lo.x, origin_.x, nx_), x1 = cellOf(hi.x, origin_.x, nx_);
  const int y0 = cellOf(lo.y, origin_.y, ny_), y1 = cellOf(hi.y, origin_.y, ny_);
  double m = 0.0;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x)
      m = std::max(m, bound_[static_cast<std::size_t>(y) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(x)]);
  return m;
}

SailingTimeCost::SailingTimeCost(const Scenario& scenario, double sublength, double t0)
    : field_(*scenario.current), speed_(scenario.vessel.speed), sublength_(sublength), grid_(scenario, t0) {}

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

struct GoalChoice {
  int node{-1};
  bool final_leg{false};
  double cost{kInfinity};
};

}  // namespace

PlanResult SamplingPlanner::solve(const PlanRequest& request, Rng& rng, const Stopwatch& watch) {
  const Scenario& scenario = *request.scenario;
  const ObstacleMap& obstacles = scenario.inflated_islands;
  PlanResult result;
  result.planner = spec_.name;

  auto finish = [&](std::string message) {
    result.message = std::move(message);
    finalizePlanResult(result, request);
    if (!result.feasible && !result.path.empty())
      result.message = "the path found has a leg the current makes impossible to sail (" + result.message + ")";
    return result;
  };

  SamplingParts parts = spec_.make_parts(request);
  const LegCost& cost = *parts.cost;
  const std::uint64_t max_iterations =
      request.budget.iterations.value_or(static_cast<std::uint64_t>(params_.rrt_iterations));
  const std::size_t max_nodes = request.budget.max_nodes.value_or(kDefaultMaxNodes);
  const double step = params_.step, range = params_.sampling_range;
  const double gamma = params_.rrtstar_gamma > 0.0 ? params_.rrtstar_gamma : rrtStarGamma(scenario);

  PlanningTree tree;
  tree.add(request.start, PlanningTree::kNoParent, 0.0);
  const bool cost_is_time = cost.measuresTime();
  auto clock = [&](int i) { return request.t0 + (cost_is_time ? tree.cost(i) : 0.0); };
  const SearchView view{tree, request, clock};
  std::vector<int> goal_nodes;
  if (distance(request.start, request.goal) <= request.goal_tolerance) goal_nodes.push_back(0);
  // Warm start: the old route as a chain from the root, as far as it stays free and sailable
  // in this (live) field. Its vertices skip OCConstraints: they are the route being refined.
  for (int tip = 0; const Vec2& w : request.warm_start) {
    const Vec2 from = tree.position(tip);
    if (w == from) continue;
    if (!scenario.bounds.contains(w) || !obstacles.segmentFree(from, w)) break;
    const double c = tree.cost(tip) + cost.leg(from, w, clock(tip));
    if (!std::isfinite(c) || tree.size() >= max_nodes) break;
    tip = tree.add(w, tip, c);
    if (distance(w, request.goal) <= request.goal_tolerance) goal_nodes.push_back(tip);
  }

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
    double per_metre = 0.0;
    double new_cost = tree.cost(near) + cost.leg(p_near, q_new, clock(near));
    if (spec_.optimise) {
      // ChooseParent: candidates in order of their optimistic cost, stop once none can win.
      const double n = static_cast<double>(tree.size() + 1);
      const double radius = std::min(gamma * std::sqrt(std::log(n) / n), range);
      tree.within(q_new, radius, neighbours);
      // One bound per metre for every leg in this neighbourhood (near may lie outside the radius).
      const double reach = std::max(radius, distance(p_near, q_new));
      per_metre = cost.perMetreBound(q_new - Vec2{reach, reach}, q_new + Vec2{reach, reach});
      candidates.clear();
      for (int nb : neighbours)
        if (nb != near)
          candidates.push_back({tree.cost(nb) + per_metre * std::sqrt((tree.position(nb) - q_new).squaredNorm()), nb});
      std::sort(candidates.begin(), candidates.end(),
                [](const Candidate& a, const Candidate& b) { return a.bound < b.bound || (a.bound == b.bound && a.node < b.node); });
      for (const Candidate& c : candidates) {
        if (c.bound >= new_cost) break;
        const Vec2 p = tree.position(c.node);
        const double through = tree.cost(c.node) + cost.leg(p, q_new, clock(c.node));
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
      const double t_new = clock(added);
      for (int nb : neighbours) {
        if (nb == parent) continue;
        const Vec2 p = tree.position(nb);
        if (new_cost + per_metre * std::sqrt((p - q_new).squaredNorm()) >= tree.cost(nb)) continue;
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
      const double leg = cost.leg(p, request.goal, clock(g));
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
  if (spec_.post_process) {
    const std::function<bool()> out_of_time = [&] {
      return request.budget.time_limit && watch.cpu() >= *request.budget.time_limit;
    };
    spec_.post_process(result.path, request, out_of_time, result.extra);
  }
  result.feasible = true;
  return finish(budget_note);
}

}  // namespace usvplan::detail
