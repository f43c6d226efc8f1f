#pragma once
// Internal: the one polisher of routes in sailing time (eq. 6, the clock running from the
// request's t0), for every planner that polishes (astar-time, reference, coc-rrtstar). It keeps
// the route's arrival times and offers the moves the planners compose into their recipes:
//
//  * shortcut()          join a vertex to the farthest later one whose direct leg is free and faster;
//  * split(max_leg)      split every leg longer than max_leg into equal parts;
//  * sweepVertices()     compass pattern search of single vertices, step halving while none moves,
//                        removing vertices that do not pay (the lattice planners: polishRoute);
//  * bendStretches()     "hat" moves that bend whole stretches at once, coarse strides to fine
//                        (coc-rrtstar: polishInSailingTime);
//  * dropUseless()       remove interior vertices whose removal does not slow the voyage.
//
// Every move keeps both changed legs free of the inflated outlines and inside the bounds, and
// each recipe returns its input when the result is not faster (possible only in a non-FIFO
// time-varying field, where a move judged on its own legs can delay later ones).
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "usvplan/core/timer.hpp"
#include "usvplan/core/vec2.hpp"
#include "usvplan/global/planner.hpp"

namespace usvplan::detail {

class RoutePolisher {
 public:
  RoutePolisher(const PlanRequest& request, std::vector<Vec2>& route);

  /// Eq. 6 along the whole route from t0 (pathTime: what finalizePlanResult reports).
  double total() const;
  void shortcut();
  void split(double max_leg);
  /// Compass moves of single vertices by `step`, halving it when a sweep moves none (then
  /// dropping useless vertices), down to min_step, at most `max_sweeps` sweeps in all (counted
  /// in `sweeps` across calls). A move must gain more than 1e-9 s. Returns the moves made.
  std::uint64_t sweepVertices(double step, double min_step, int max_sweeps, int& sweeps,
                              const std::function<bool()>& out_of_time);
  /// Hat moves: each centre vertex c (every `stride`-th) moves by h along one of 8 compass
  /// directions, the vertices between it and c +- stride by the linearly tapering share of that
  /// displacement; kept when the stretch c - stride .. c + stride sails faster; h halves from h0
  /// to h_min. stride 1 moves single vertices; larger strides bend whole stretches at once,
  /// which single-vertex moves (Gauss-Seidel on a chain) would need very many rounds to do.
  void bendStretches(std::size_t stride, double h0, double h_min, const std::function<bool()>& out_of_time);
  void dropUseless();

 private:
  double leg(Vec2 a, Vec2 b, double t) const;
  /// Marks the arrival times from vertex k on stale (after route[k] moved, or a vertex was
  /// erased at k + 1). They are recomputed lazily by arrival(): a sweep that moves vertex after
  /// vertex re-times each leg once, not the whole remainder per move (O(n) legs per sweep, not
  /// O(n^2): what made the polish 86 % of astar-time on the 92 km archipelago voyage).
  void recomputeFrom(std::size_t k);
  /// The clock at vertex j, re-timing the stale legs before it.
  double arrival(std::size_t j);
  /// What a move of vertex i is compared against: the arrival at i + 1 in a time-varying field
  /// (arriving earlier is better when the field is FIFO; re-timing the whole remainder per trial
  /// would cost O(n) legs), the total in a steady one (only two legs change).
  double baseline(std::size_t i);
  double with(std::size_t i, Vec2 q);
  double without(std::size_t i);

  const CurrentField& field_;
  const ObstacleMap& obstacles_;
  Bounds bounds_;
  double speed_, t0_;
  bool varying_;
  std::vector<Vec2>& route_;
  std::vector<double> arrive_;  ///< clock at each vertex, current up to index timed_
  std::size_t timed_{0};
};

/// The lattice planners' recipe: collinear vertices dropped, then for each entry of leg_levels
/// the legs split to at most that length and sweepVertices() from the level's step (halved per
/// level). The end points stay; the result is never slower than the input.
struct PolishOptions {
  std::vector<double> leg_levels{40.0, 20.0};  ///< m, vertex spacing per level
  double initial_step{4.0};                    ///< m, first pattern step of the first level
  double min_step{0.02};                       ///< m, the search stops below this step
  int max_sweeps{3000};                        ///< sweeps over all vertices, all levels together
};
struct PolishReport {
  double time_before{0}, time_after{0};
  int sweeps{0};
  std::uint64_t moves{0};
  std::size_t vertices_after{0};
};
std::vector<Vec2> polishRoute(const PlanRequest& request, std::vector<Vec2> route, const PolishOptions& options,
                              PolishReport& report, const Stopwatch* clock = nullptr);

/// coc-rrtstar's recipe: shortcut, split to `step`, bendStretches() with strides 8, 4, 2, 1
/// (`rounds` each, from step / 4 down to 0.25 m), shortcut again. Adds its figures to `extra`
/// (time_tree_path, time_after_shortcut, time_after_descent, time_polished).
void polishInSailingTime(std::vector<Vec2>& path, const PlanRequest& request, double step, int rounds,
                         const std::function<bool()>& out_of_time,
                         std::vector<std::pair<std::string, double>>& extra);

/// Removes interior vertices that lie on the straight line through their neighbours.
std::vector<Vec2> dropCollinear(const std::vector<Vec2>& path);

}  // namespace usvplan::detail
