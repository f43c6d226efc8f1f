// The grid A* planners (docs/global-planners-grid.md):
//  * astar          the paper's A*: 8-connected grid, shortest distance, current ignored, the raw
//                   grid path (collinear vertices dropped); its time is then measured in the current.
//  * astar-bspline  the paper's "A* with B-spline curve": the astar path smoothed by a clamped
//                   cubic B-spline, refitted where the curve would touch an inflated island.
//  * astar-time     current-aware: the same grid with 16/32 directions minimising sailing time
//                   (eq. 6), then polished continuously in sailing time.
#include <fmt/format.h>

#include <string>
#include <utility>

#include "bspline.hpp"
#include "factories.hpp"
#include "grid.hpp"
#include "usvplan/cost/sailing_time.hpp"
#include "usvplan/global/grid_params.hpp"

namespace usvplan::detail {
namespace {

/// Searches `lattice` with `spec` on the request's budget and clock and records the search's
/// figures in `result`; when it found no path, `result` says why (a failed grid result).
SearchOutcome searchLattice(PlanResult& result, const PlanRequest& req, Lattice& lattice, SearchSpec spec,
                            const Stopwatch& clock) {
  spec.budget = req.budget;
  spec.clock = &clock;
  SearchOutcome o = latticeSearch(req, lattice, spec);
  result.iterations = o.expansions;
  result.tree_size = o.generated;
  result.tree = std::move(o.tree);
  if (!o.found()) failGridResult(result, stopMessage(o, req, lattice));
  return o;
}

/// Runs the paper's distance A* and leaves the raw path (collinear vertices dropped) in `path`.
/// Returns false when `result` is final (infeasible or trivial).
bool distanceAStar(PlanResult& result, const PlanRequest& req, const GridParams& params, const Stopwatch& clock,
                   std::vector<Vec2>& path) {
  if (settledWithoutSearch(result, req)) return false;
  const double h = params.grid_resolution;
  Lattice lattice(*req.scenario, h, req.t0, "planner.grid_resolution");
  SearchSpec spec;
  spec.moves = latticeMoves(8, h);
  spec.cost = LegCost::Distance;
  const SearchOutcome o = searchLattice(result, req, lattice, std::move(spec), clock);
  if (!o.found()) return false;
  path = dropCollinear(o.path);
  result.extra.emplace_back("lattice_cells", lattice.cells());
  return true;
}

/// What the three planners share: a name, the grid parameters and the lattice's traits.
class GridPlanner : public GlobalPlanner {
 public:
  GridPlanner(std::string name, const GridParams& p) : params_(p), name_(std::move(name)) {}
  std::string name() const final { return name_; }
  GlobalPlannerTraits traits() const final { return kLatticeTraits; }

 protected:
  /// The result to fill in, already carrying the planner's name.
  PlanResult namedResult() const {
    PlanResult r;
    r.planner = name_;
    return r;
  }

  GridParams params_;

 private:
  std::string name_;
};

/// astar, and astar-bspline when `smooth`: the paper's distance A*, its path raw or smoothed.
class DistanceAStarPlanner final : public GridPlanner {
 public:
  DistanceAStarPlanner(const GridParams& p, bool smooth)
      : GridPlanner(smooth ? "astar-bspline" : "astar", p), smooth_(smooth) {}

 protected:
  PlanResult solve(const PlanRequest& req, Rng&, const Stopwatch& clock) override {
    PlanResult r = namedResult();
    std::vector<Vec2> grid_path;
    if (!distanceAStar(r, req, params_, clock, grid_path)) return r;
    if (!smooth_) {
      finishGridResult(r, req, std::move(grid_path));
      return r;
    }
    const SmoothedRoute smooth = smoothWithBSpline(grid_path, req.scenario->inflated_islands, kSampleSpacing);
    r.extra.emplace_back("astar_length", pathLength(grid_path));
    r.extra.emplace_back("refits", smooth.refits);
    r.extra.emplace_back("repeated_control_points", smooth.repeated_points);
    finishGridResult(r, req, smooth.path);
    if (smooth.fell_back && r.feasible)
      r.message = "the B-spline could not be kept off the islands: returned the astar polyline";
    return r;
  }

 private:
  static constexpr double kSampleSpacing = 2.0;  ///< m between curve samples
  bool smooth_;
};

class AStarTimePlanner final : public GridPlanner {
 public:
  explicit AStarTimePlanner(const GridParams& p) : GridPlanner("astar-time", p) {
    checkDirections(p.time_directions, "planner.time_directions");
  }

 protected:
  PlanResult solve(const PlanRequest& req, Rng&, const Stopwatch& clock) override {
    PlanResult r = namedResult();
    if (settledWithoutSearch(r, req)) return r;
    const Scenario& s = *req.scenario;
    // A lattice of its own when time_resolution is set: the polish below places the route
    // within a cell, so astar-time needs a far coarser lattice than the paper's astar.
    const bool own_cell = params_.time_resolution > 0.0;
    const double h = own_cell ? params_.time_resolution : params_.grid_resolution;
    Lattice lattice(s, h, req.t0, own_cell ? "planner.time_resolution" : "planner.grid_resolution");
    const SpeedBound bound = speedBound(s, req.t0, req.horizon);
    SearchSpec spec;
    // Moves priced with one sub-leg per cell (or the field's step, when coarser): the lattice
    // cannot place a route finer than a cell anyway, and the polish below times the route at
    // the field's step. Against 2 m sub-legs this is ~2.5x fewer current queries per move.
    spec.moves = latticeMoves(params_.time_directions, h, std::max(s.current->integrationStep(), h));
    spec.cost = LegCost::Time;
    spec.heuristic_speed = bound.heuristic_speed;
    const SearchOutcome o = searchLattice(r, req, lattice, std::move(spec), clock);
    if (!o.found()) return r;
    // Polish: vertex spacing 40 m then 20 m (polish_levels 1: 40 m only), first step h / 2 (a
    // lattice route is within about half a cell of its continuous optimum where it is
    // straight), down to polish_min_step (0.1 m: finer steps bought < 1e-4 of the time for 2/3
    // of astar-time's compute). docs/global-planners-grid.md, "Quick astar-time".
    PolishOptions opt;
    opt.leg_levels = params_.polish_levels >= 2 ? std::vector<double>{40.0, 20.0} : std::vector<double>{40.0};
    opt.initial_step = 0.5 * h;
    opt.min_step = params_.polish_min_step;

    PolishReport pr;
    std::vector<Vec2> route = polishRoute(req, o.path, opt, pr, &clock);
    r.extra.emplace_back("time_lattice", pr.time_before);
    r.extra.emplace_back("time_polished", pr.time_after);
    r.extra.emplace_back("polish_gain", (pr.time_before - pr.time_after) / pr.time_before);
    r.extra.emplace_back("polish_sweeps", pr.sweeps);
    r.extra.emplace_back("time_to_tolerance", timeToTolerance(req, route));
    r.extra.emplace_back("current_max", bound.current_max);
    finishGridResult(r, req, std::move(route));
    return r;
  }
};

}  // namespace

std::unique_ptr<GlobalPlanner> makeAStar(const ParamValues& p) {
  return std::make_unique<DistanceAStarPlanner>(GridParams::from(p), false);
}
std::unique_ptr<GlobalPlanner> makeAStarBSpline(const ParamValues& p) {
  return std::make_unique<DistanceAStarPlanner>(GridParams::from(p), true);
}
std::unique_ptr<GlobalPlanner> makeAStarTime(const ParamValues& p) {
  return std::make_unique<AStarTimePlanner>(GridParams::from(p));
}

}  // namespace usvplan::detail
