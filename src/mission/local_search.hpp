#pragma once
// Internal: heuristics for a path with fixed ends on a finite (penalized) asymmetric matrix.
// A path is a list of node ids whose first and last entries never move.
//  - constructions: nearest neighbour, cheapest insertion, the assignment patched into one cycle;
//  - moves, all evaluated exactly for asymmetric costs:
//      Or-opt     a segment of 1-3 nodes moved elsewhere, same direction (Or 1976);
//      2-opt      a segment reversed: its inner arcs change direction, so the move is costed
//                 with prefix sums of the path's forward and backward arcs;
//      3-opt      the orientation-preserving exchange of two adjacent segments
//                 (a s1..e1 s2..e2 b -> a s2..e2 s1..e1 b), which contains Or-opt of any length;
//  - iterated local search: double-bridge kicks (a random segment exchange) from the best path,
//    drawn from a local Rng.
#include <cstdint>
#include <utility>
#include <vector>

#include "path_matrix.hpp"
#include "usvplan/core/rng.hpp"

namespace usvplan::mission::detail {

/// start 0, every node 1..n-2 by nearest next, end n-1.
std::vector<int> nearestNeighbourPath(const CostMatrix& c);
/// start 0, end n-1, then the node whose cheapest insertion is cheapest, until all are in.
std::vector<int> cheapestInsertionPath(const CostMatrix& c);

/// Karp's patching (R. M. Karp, "A patching algorithm for the nonsymmetric traveling-salesman
/// problem", SIAM J. Comput. 8(4), 1979): the assignment's cycles merged two at a time by the
/// cheapest exchange of successors, until one cycle is left; returned as the path from node 0
/// to node n-1. `cycle` is the matrix the assignment solved (arc n-1 -> 0 closing the path),
/// finite (penalized).
std::vector<int> patchedAssignmentPath(const CostMatrix& cycle, std::vector<int> successor);

/// Cheapest place to insert `node` between path[pos - 1] and path[pos]: (added cost, pos).
std::pair<double, int> cheapestInsertion(const CostMatrix& c, const std::vector<int>& path, int node);

/// Improves `path` until no Or-opt, 2-opt or (with three_opt) segment-exchange move gains more
/// than rounding. Returns its cost.
double improvePath(const CostMatrix& c, std::vector<int>& path, bool three_opt);

/// Exchanges two adjacent random segments of the interior (needs >= 2 interior nodes).
void doubleBridgeKick(std::vector<int>& path, Rng& rng);

/// Keeps the best of improve(kick(best)) over `kicks` kicks; stops early once the cost reaches
/// `good_enough` (a lower bound). Returns the best cost.
double iteratedLocalSearch(const CostMatrix& c, std::vector<int>& path, int kicks, bool three_opt,
                           std::uint64_t seed, double good_enough);

}  // namespace usvplan::mission::detail
