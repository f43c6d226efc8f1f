#pragma once
// Mission order: the order in which one vessel visits k targets, given a matrix of sailing times
// (docs/missions.md, "Choosing the order"). Pure combinatorics: no planner, no I/O.
//
// Points: 0 = start, 1..k = targets, and with EndMode::Goal a last point k+1 = the goal. The
// matrix is asymmetric (time(i -> j) != time(j -> i) in a current); +inf marks an infeasible leg.
// All times are seconds; a target's dwell is added once when it is visited.
//
// Methods:
//  - exact: Held–Karp dynamic programming over subsets (M. Held, R. M. Karp, "A dynamic
//    programming approach to sequencing problems", J. SIAM 10(1), 1962), O(2^k k^2) time,
//    O(2^k k) memory, for k <= OrderOptions::exact_limit;
//  - beyond: three starts (the assignment patched into one cycle, R. M. Karp 1979; nearest
//    neighbour; cheapest insertion), each improved by Or-opt (I. Or 1976: segments of 1-3
//    targets moved, never reversed), 2-opt with the reversed segment costed arc by arc (the
//    matrix is asymmetric) and the orientation-preserving 3-opt segment exchange, then an
//    iterated local search whose double-bridge kicks draw from a local Rng seeded by the options;
//  - a lower bound for every result: the max of the assignment-problem relaxation (Hungarian
//    algorithm, O(n^3), on the cycle closed by a zero-cost arc end -> start) and a Lagrangian
//    relaxation of the out-degrees of a minimum spanning arborescence rooted at the start
//    (Chu–Liu/Edmonds; subgradient steps as Held & Karp 1970 did for the 1-tree), so every
//    result states its worst-case gap (cost - lower_bound) / lower_bound.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace usvplan::mission {

/// Where the voyage ends after the last target.
enum class EndMode {
  Goal,           ///< at the goal: the matrix has a last point k+1
  ReturnToStart,  ///< back at the start (point 0)
  FreeEnd,        ///< at the last target visited (no final leg)
};

/// One vessel's problem.
struct OrderProblem {
  /// times[i][j]: sailing time (s) from point i to point j, >= 0, +inf for an infeasible leg.
  /// (k+1) x (k+1) points, or (k+2) x (k+2) with EndMode::Goal. The diagonal is never used, nor
  /// is the goal's row; NaN or a negative entry anywhere is refused.
  std::vector<std::vector<double>> times;
  /// Dwell (s) at each target: dwell[t - 1] for target t; empty = no dwell. Finite, >= 0.
  std::vector<double> dwell;
  EndMode end = EndMode::FreeEnd;

  /// k: the number of targets the matrix size and end mode imply (0 for an empty matrix).
  int targets() const;
};

enum class SolveStatus {
  Solved,      ///< a finite order (see proven_optimal and gap())
  Infeasible,  ///< proven: every order needs an infinite leg (the bound is +inf)
  NoneFound,   ///< the heuristic found no finite order and the bound could not prove there is none
};

enum class SolveMethod {
  HeldKarp,          ///< exact dynamic programming over subsets of targets
  LocalSearch,       ///< constructions + Or-opt / 2-opt / 3-opt + iterated local search
  SubsetDp,          ///< fleet: Held–Karp per vessel, then a DP over vessels and target subsets
  FleetLocalSearch,  ///< fleet: regret insertion, inter-vessel moves and swaps, intra-vessel search
};
const char* methodName(SolveMethod m);
const char* statusName(SolveStatus s);

/// What a solve that is exact up to a size and a search beyond it may spend; shared by one
/// vessel's order (OrderOptions) and the fleet's allocation (FleetOptions), which set their own
/// defaults.
struct SearchBudget {
  int exact_limit;  ///< exact for k <= this many targets (0 forces the search; k <= 1 stays exact)
  int kicks;        ///< kicks of the iterated local search; they stop early when it meets the bound
  int lagrangian_steps = 300;  ///< subgradient steps of the Lagrangian bound (0: the plain bound)
  std::uint64_t seed = 1;      ///< seed of the local generator of the kicks (no global one is used)
};

/// Options with their defaults (docs/missions.md justifies them).
struct OrderOptions : SearchBudget {
  /// Held–Karp for k <= exact_limit = 16 targets takes ~25 ms and 9 MB (each target more
  /// slightly more than doubles both: 18 take ~0.16 s and 42 MB); at most kMaxExactTargets.
  /// The kicks are double-bridge segment exchanges tried from the best order.
  OrderOptions() : SearchBudget{.exact_limit = 16, .kicks = 100} {}
  /// The O(k^3) 3-opt segment-exchange pass runs only for k <= this (Or-opt and 2-opt always).
  int three_opt_limit = 150;
};
constexpr int kMaxExactTargets = 20;  ///< Held–Karp at 20 targets: 0.8 s and 190 MB

struct OrderResult {
  SolveStatus status = SolveStatus::Solved;
  std::vector<int> order;   ///< targets (1..k) in visiting order; empty unless status is Solved
  double cost = 0.0;        ///< s: legs + dwells of `order`; +inf unless Solved
  double lower_bound = 0.0; ///< s: no order costs less; equals cost when proven optimal
  bool proven_optimal = false;
  SolveMethod method = SolveMethod::HeldKarp;
  std::string bound_method;  ///< which bound gave lower_bound ("Held-Karp", "assignment", "arborescence")
  std::string message;       ///< one line for a person: what was done, or why there is no order
  double cpu_seconds = 0.0;
  /// Worst-case relative gap (cost - lower_bound) / lower_bound; 0 when they are equal.
  double gap() const;
};

/// Validates the problem (InputError on a bad matrix or dwell) and solves it.
OrderResult solveOrder(const OrderProblem& problem, const OrderOptions& options = {});

/// Legs + dwells (s) of visiting the targets in `order` (each of 1..k exactly once); +inf when a
/// leg is infeasible. InputError when `order` is not such a permutation.
double evaluateOrder(const OrderProblem& problem, const std::vector<int>& order);

// ---- Time-dependent matrices -------------------------------------------------------------------

/// Sailing times (s) from point `from` to every point (the full row, k+1 or k+2 entries) when
/// leaving `from` at time `depart` (s). Only departure points are asked: the start and targets.
using TimedRow = std::function<std::vector<double>(int from, double depart)>;

struct TimeDependentProblem {
  int targets = 0;                  ///< k
  EndMode end = EndMode::FreeEnd;
  std::vector<double> dwell;        ///< as OrderProblem::dwell
  TimedRow row;
  double t0 = 0.0;                  ///< departure from the start (s)
};

struct TimeDependentOptions {
  /// Static solves at most (the first one uses the rows at t0).
  int max_iterations = 10;
  OrderOptions order;
};

struct TimedLeg {
  int from = 0, to = 0;   ///< points
  double depart = 0.0;    ///< s, clock time leaving `from`
  double duration = 0.0;  ///< s, the row at `depart` (dwell not included)
  double arrive = 0.0;    ///< s, depart + duration; the dwell at `to` follows
};

struct TimeDependentResult {
  SolveStatus status = SolveStatus::Solved;
  std::vector<int> order;       ///< the best order by its re-timed cost
  double cost = 0.0;            ///< s: re-timed legs + dwells (arrival at the end - t0)
  std::vector<TimedLeg> legs;   ///< the best order's legs, timed with the clock
  double static_cost = 0.0;     ///< s: the re-timed cost of the first (t0) solve's order
  std::vector<int> static_order;
  int iterations = 0;           ///< static solves made
  bool converged = false;       ///< an order repeated (true) or the iteration cap stopped it
  std::string message;
  double cpu_seconds = 0.0;
};

/// Re-times `order` with the clock: each leg's time is row(from, depart)[to] at its actual
/// departure, dwells included. The legs of a voyage with an infinite leg stop there.
std::vector<TimedLeg> retimeOrder(const TimeDependentProblem& problem, const std::vector<int>& order);

/// Solve with the rows at t0, re-time the order, rebuild every row at the departure time the
/// best schedule so far implies, solve again; stop when an order repeats (the rows would be the
/// same again) or after max_iterations solves. Returns the best order by re-timed cost.
TimeDependentResult solveTimeDependentOrder(const TimeDependentProblem& problem,
                                            const TimeDependentOptions& options = {});

}  // namespace usvplan::mission
