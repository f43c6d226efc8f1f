#pragma once
// Internal: the lattice shared by the deterministic grid planners (astar, astar-bspline,
// astar-time, reference; docs/global-planners-grid.md).
//
//  * Lattice: cell centres over the scenario bounds; a centre is free when it lies outside every
//    inflated outline (Scenario::inflated_islands, eq. 2) and the current has data there.
//  * latticeSearch: A* over the centres with a move set (8-connected, or the N shortest
//    primitive vectors for the time planners), minimising distance or sailing time (eq. 6, with
//    the clock running from the request's t0). Every relaxed edge is checked with
//    ObstacleMap::segmentFree on the exact segment, lazily (only when it would improve a node).
//  * the routes are then polished in sailing time by route_polisher.hpp.
#include <cstdint>
#include <string>
#include <vector>

#include "usvplan/core/timer.hpp"
#include "usvplan/core/vec2.hpp"
#include "usvplan/cost/sailing_time.hpp"
#include "usvplan/global/planner.hpp"
#include "route_polisher.hpp"

namespace usvplan::detail {

/// One lattice move: the primitive vector (di, dj) in cells and what the inner loop needs of it.
struct LatticeMove {
  int di{0}, dj{0};
  double length{0};   ///< m
  Vec2 dir;           ///< unit vector
  int sublegs{1};     ///< ceil(length / 2 m): the sub-legs legTime would use
  double sublen{0};   ///< length / sublegs
};

/// The `directions` shortest primitive lattice vectors (gcd(|i|,|j|) = 1), ordered by length
/// then angle. `directions` must be a multiple of 8 (one symmetry orbit per 8): 8 = the
/// 8-connected grid, 16 adds (2,1), 32 adds (3,1) and (3,2) (= all with max(|i|,|j|) <= 3),
/// 64 reaches (5,2). Lengths are in metres for cell size h; each move is timed in sub-legs of
/// at most field_step m (the current's CurrentField::integrationStep()).
std::vector<LatticeMove> latticeMoves(int directions, double h, double field_step = kDefaultSublegLength);

/// Throws InputError unless `directions` is a multiple of 8 in [8, 64]; `key` names the parameter.
void checkDirections(double directions, const char* key);

class Lattice {
 public:
  /// Cells of size h covering the bounds, centred in them. Throws InputError when h gives an
  /// absurd number of cells.
  Lattice(const Scenario& scenario, double h, double t0, const char* resolution_key);

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  int cells() const { return nx_ * ny_; }
  double h() const { return h_; }
  Vec2 centre(int ix, int iy) const { return {x0_ + h_ * ix, y0_ + h_ * iy}; }
  Vec2 centre(int cell) const { return centre(cell % nx_, cell / nx_); }
  bool free(int cell) const { return free_[static_cast<std::size_t>(cell)] != 0; }
  /// True when no inflated outline comes within `reach` (L-infinity) of the centre: every move
  /// of length <= reach from this cell is collision free without asking the obstacle map.
  bool open(int cell) const { return open_[static_cast<std::size_t>(cell)] != 0; }
  double reach() const { return reach_; }
  /// Cell whose square contains p (clamped to the lattice).
  int cellOf(Vec2 p) const;

  /// Fixes the move reach used by open(); call before searching (done by latticeSearch).
  void prepareReach(double reach);

 private:
  const Scenario* scenario_;
  double h_;
  int nx_{0}, ny_{0};
  double x0_{0}, y0_{0};
  double reach_{-1};
  std::vector<std::uint8_t> free_, open_;
};

enum class LegCost { Distance, Time };

struct SearchSpec {
  std::vector<LatticeMove> moves;
  LegCost cost{LegCost::Distance};
  /// Heuristic = distance to the goal / heuristic_speed: 1 for distance, V + c_max for time.
  double heuristic_speed{1.0};
  PlanBudget budget;
  const Stopwatch* clock{nullptr};  ///< CPU clock of the whole plan (budget.time_limit)
};

enum class SearchStop { Found, Exhausted, IterationBudget, TimeBudget, NodeBudget };

struct SearchOutcome {
  SearchStop stop{SearchStop::Exhausted};
  std::vector<Vec2> path;  ///< start, cell centres ..., goal (or the last centre when the goal is blocked)
  double cost{0};          ///< search cost of the path (m or s)
  std::uint64_t expansions{0};
  std::size_t generated{0};
  std::uint64_t blocked_legs{0};     ///< relaxations refused by segmentFree
  std::uint64_t infeasible_legs{0};  ///< relaxations refused because the current defeats the vessel
  std::string message;               ///< why it stopped, when not Found
  std::vector<std::pair<Vec2, Vec2>> tree;  ///< parent edges, only when the request records the tree
  bool found() const { return stop == SearchStop::Found; }
};

/// A* on the lattice from request.start to request.goal (exactly, when the goal is free water;
/// else to the first cell centre within the goal tolerance, which is also the answer when no
/// leg reaches a free goal). The start and goal join the lattice through every free centre
/// within the longest move (at least one cell).
SearchOutcome latticeSearch(const PlanRequest& request, Lattice& lattice, const SearchSpec& spec);

/// The traits of every lattice planner: no random choice, a budget of expansions, and a goal
/// inside an inflated outline reached at the first free cell within the tolerance.
inline constexpr GlobalPlannerTraits kLatticeTraits{.deterministic = true, .grid_based = true, .goal_in_outline_ok = true};

/// V + 1.1 * (strongest current over the bounds, coarse grid; sampled over time when the field
/// is time varying, from t0 to max(60 s, horizon)): the fastest ground speed, so distance / it
/// is an admissible time heuristic.
struct SpeedBound {
  double current_max{0};  ///< unpadded strongest current found
  double heuristic_speed{1};
};
SpeedBound speedBound(const Scenario& scenario, double t0, double horizon);

/// Index of the first leg that segmentFree refuses, or -1 when the whole polyline is free.
int firstBlockedLeg(const ObstacleMap& map, const std::vector<Vec2>& path);

/// The one case the grid planners settle without a search (GlobalPlanner::plan() has checked
/// the request and its endpoints): the start already within the goal tolerance. Returns true
/// when `result` is final.
bool settledWithoutSearch(PlanResult& result, const PlanRequest& request);
/// Marks `result` infeasible with `message`.
void failGridResult(PlanResult& result, std::string message);

/// Sailing time until the path first comes within the goal tolerance (what a planner that
/// stops at the tolerance circle, as OMPL's GoalState does, would report for the same route).
double timeToTolerance(const PlanRequest& request, const std::vector<Vec2>& path);

/// Wraps up a grid planner's result: sets the path, runs finalizePlanResult and double-checks
/// every leg against the inflated outlines.
void finishGridResult(PlanResult& result, const PlanRequest& request, std::vector<Vec2> path);

/// "expansion budget of N reached before the goal" etc.
std::string stopMessage(const SearchOutcome& outcome, const PlanRequest& request, const Lattice& lattice);

}  // namespace usvplan::detail
