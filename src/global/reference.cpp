// `reference`: the time-optimal ground truth the other planners are measured against
// (DESIGN.md "The reference optimum"; docs/global-planners-grid.md). A* in sailing time (eq. 6)
// on a dense lattice (h = reference_resolution, reference_directions moves) with an admissible
// heuristic, then the route polished continuously in sailing time. It states its own error:
// the same solve at 2h, and how much polishing gained, go into PlanResult::extra.
#include <cmath>

#include <fmt/format.h>

#include "factories.hpp"
#include "grid.hpp"
#include "usvplan/global/grid_params.hpp"

namespace usvplan::detail {
namespace {

struct LatticeSolve {
  SearchOutcome search;
  std::vector<Vec2> route;  ///< polished
  PolishReport polish;
  double cpu{0};  ///< s spent in this solve
  std::size_t cells{0};
};

class ReferencePlanner final : public GlobalPlanner {
 public:
  explicit ReferencePlanner(const GridParams& p) : params_(p) {
    checkDirections(p.reference_directions, "planner.reference_directions");
  }
  std::string name() const override { return "reference"; }
  GlobalPlannerTraits traits() const override {
    GlobalPlannerTraits t = kLatticeTraits;
    t.reference = true;
    return t;
  }

 protected:
  PlanResult solve(const PlanRequest& req, Rng&, const Stopwatch& clock) override {
    PlanResult r;
    r.planner = name();
    if (settledWithoutSearch(r, req)) return r;
    const SpeedBound bound = speedBound(*req.scenario, req.t0, req.horizon);
    const double h = params_.reference_resolution;

    LatticeSolve fine = solveLattice(req, h, bound, clock);
    r.iterations = fine.search.expansions;
    r.tree_size = fine.search.generated;
    r.tree = std::move(fine.search.tree);
    if (!fine.search.found()) {
      failGridResult(r, fine.search.message);
      return r;
    }
    const double t_h = fine.polish.time_before, p_h = fine.polish.time_after;
    r.extra = {{"time_lattice", t_h},
               {"time_polished", p_h},
               {"polish_gain", (t_h - p_h) / t_h},
               {"lattice_cells", static_cast<double>(fine.cells)},
               {"compute_time_h", fine.cpu},
               {"current_max", bound.current_max}};

    // The discretisation check: the same solve on the 2h lattice, on what is left of the
    // expansion budget (the iteration budget covers both solves).
    PlanRequest rest = req;
    if (rest.budget.iterations) *rest.budget.iterations -= fine.search.expansions;
    LatticeSolve coarse = solveLattice(rest, 2.0 * h, bound, clock);
    r.iterations += coarse.search.expansions;
    std::string note;
    if (coarse.search.found()) {
      const double t_2h = coarse.polish.time_before, p_2h = coarse.polish.time_after;
      r.extra.insert(r.extra.end(), {{"time_at_2h", t_2h},
                                     {"discretisation_error", std::abs(t_2h - t_h) / t_h},
                                     {"time_at_2h_polished", p_2h},
                                     {"polished_spread", std::abs(p_2h - p_h) / p_h},
                                     {"compute_time_2h", coarse.cpu}});
    } else {
      note = "the 2h discretisation check did not finish: " + coarse.search.message;
    }
    // Both polished routes are valid: the reference returns the faster (they differ by the
    // polish's convergence noise, ~1e-5, when the two lattices agree on the route).
    const bool coarse_wins = coarse.search.found() && coarse.polish.time_after < fine.polish.time_after;
    r.extra.emplace_back("returned_2h_route", coarse_wins ? 1.0 : 0.0);
    finishGridResult(r, req, coarse_wins ? std::move(coarse.route) : std::move(fine.route));
    if (r.feasible && !note.empty()) r.message = note;
    if (r.feasible) r.extra.emplace_back("time_to_tolerance", timeToTolerance(req, r.path));
    return r;
  }

 private:
  LatticeSolve solveLattice(const PlanRequest& req, double h, const SpeedBound& bound, const Stopwatch& clock) const {
    const double cpu0 = clock.cpu();
    LatticeSolve out;
    Lattice lattice(*req.scenario, h, req.t0, "planner.reference_resolution");
    out.cells = static_cast<std::size_t>(lattice.cells());
    SearchSpec spec;
    spec.moves = latticeMoves(params_.reference_directions, h, req.scenario->current->integrationStep());
    spec.cost = LegCost::Time;
    spec.heuristic_speed = bound.heuristic_speed;
    spec.budget = req.budget;
    spec.clock = &clock;
    out.search = latticeSearch(req, lattice, spec);
    if (!out.search.found()) {
      out.search.message = stopMessage(out.search, req, lattice);
    } else {
      // Finer than astar-time's polish: vertex spacing down to 5 m (the chord error of a
      // curved optimum falls as the square of the spacing), steps down to 5 mm.
      PolishOptions opt;
      opt.leg_levels = {40.0, 20.0, 10.0, 5.0};
      opt.initial_step = 4.0;
      opt.min_step = 0.005;
      opt.max_sweeps = 20000;
      out.route = polishRoute(req, out.search.path, opt, out.polish, &clock);
    }
    out.cpu = clock.cpu() - cpu0;
    return out;
  }

  GridParams params_;
};

}  // namespace

std::unique_ptr<GlobalPlanner> makeReference(const ParamValues& p) {
  return std::make_unique<ReferencePlanner>(GridParams::from(p));
}

}  // namespace usvplan::detail
