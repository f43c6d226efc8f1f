#pragma once
// Internal: lower bounds for path and path-cover problems on a dense cost matrix (+inf = no arc).
//  - the assignment problem (every node one successor and one predecessor; subtours allowed),
//    solved by the Hungarian algorithm with potentials (Kuhn 1955, Munkres 1957; the O(n^3)
//    shortest-augmenting-path form), which handles +inf entries directly;
//  - the minimum spanning arborescence (Chu & Liu 1965, Edmonds 1967: every node but the root one
//    predecessor, everything reachable from the root; branching allowed), dense O(n^2) per
//    contraction level, with the chosen arcs recovered;
//  - a Lagrangian relaxation of the out-degrees of that arborescence, maximised by subgradient
//    steps (the directed analogue of Held & Karp's 1970 1-tree bound): for any multipliers pi,
//      L(pi) = min over arborescences A of sum_{(i,j) in A} (c_ij + pi_i) - sum_i pi_i b_i
//    bounds every arborescence whose out-degrees are b from below, and a path is one.
#include <vector>

#include "path_matrix.hpp"

namespace usvplan::mission::detail {

struct AssignmentSolution {
  double value = kInf;          ///< sum of the chosen arcs; +inf when no finite assignment exists
  std::vector<int> successor;   ///< successor[i] = the column assigned to row i
};
AssignmentSolution solveAssignment(const CostMatrix& a);

/// parent[v] of a minimum spanning arborescence rooted at `root` (parent[root] = -1); empty when
/// some node cannot be reached by finite arcs. Arcs into the root are ignored.
std::vector<int> minArborescence(const CostMatrix& w, int root);

struct LagrangianBound {
  double value = kInf;          ///< the best L(pi) found (+inf: no arborescence at all)
  std::vector<int> parent;      ///< the arborescence at the best pi
  bool degrees_met = false;     ///< that arborescence has the out-degrees b: it is a solution
};
/// out_degree[i] = b_i, or -1 for a node left free (the root of a fleet graph). `upper` is a
/// solution's cost (Polyak's step size aims at it; +inf is allowed); `steps` subgradient steps.
LagrangianBound lagrangianArborescenceBound(const CostMatrix& w, int root, const std::vector<int>& out_degree,
                                            double upper, int steps);

/// A sum of `terms` has a rounding error below this fraction of the sum of their magnitudes;
/// bounds subtract it so that rounding never lifts them above the optimum.
constexpr double kSumSafety = 1e-11;

}  // namespace usvplan::mission::detail
