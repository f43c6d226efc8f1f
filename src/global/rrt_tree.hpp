#pragma once
// The planning tree shared by rrt, rrtstar and coc-rrtstar: node positions, parents, the
// accumulated cost from the root (metres or seconds, whatever the planner's LegCost measures),
// child lists for cost propagation after a rewire, and an incremental k-d tree (nanoflann 1.4's
// KDTreeSingleIndexDynamicAdaptor) over the positions for Nearest and Findnearneighbor.
//
// Determinism: both queries break distance ties by the lower node index, and radius queries
// return indices in increasing order, so results never depend on the k-d tree's internal layout.
#include <cstddef>
#include <memory>
#include <utility>
#include <vector>

#include "usvplan/core/vec2.hpp"

namespace usvplan::detail {

class PlanningTree {
 public:
  static constexpr int kNoParent = -1;

  PlanningTree();
  ~PlanningTree();
  PlanningTree(const PlanningTree&) = delete;
  PlanningTree& operator=(const PlanningTree&) = delete;

  /// Adds a node and returns its index (0 for the root, which has parent kNoParent).
  int add(Vec2 position, int parent, double cost);
  /// Moves `node` under `new_parent` with cost `new_cost` and shifts every descendant's cost by
  /// the same amount (leg costs below the node are unchanged).
  void reparent(int node, int new_parent, double new_cost);

  std::size_t size() const { return points_.size(); }
  bool empty() const { return points_.empty(); }
  Vec2 position(int i) const { return points_[static_cast<std::size_t>(i)]; }
  int parent(int i) const { return parents_[static_cast<std::size_t>(i)]; }
  double cost(int i) const { return costs_[static_cast<std::size_t>(i)]; }
  /// The node added last: the paper's q_T ("the point with the highest index in T").
  int newest() const { return static_cast<int>(points_.size()) - 1; }

  /// Index of the node nearest to q (lowest index among equals). Requires a non-empty tree.
  int nearest(Vec2 q) const;
  /// Indices of the nodes strictly within `radius` of q, in increasing order.
  void within(Vec2 q, double radius, std::vector<int>& out) const;

  /// Root ... node.
  std::vector<Vec2> pathTo(int node) const;
  /// Every (parent, child) edge, in child order.
  std::vector<std::pair<Vec2, Vec2>> edges() const;

  /// nanoflann's dataset interface (public because the adaptor calls it).
  std::size_t kdtree_get_point_count() const { return points_.size(); }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const { return dim == 0 ? points_[i].x : points_[i].y; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const { return false; }

 private:
  struct Index;
  std::vector<Vec2> points_;
  std::vector<int> parents_;
  std::vector<double> costs_;
  std::vector<std::vector<int>> children_;
  std::unique_ptr<Index> index_;
  mutable std::vector<int> stack_;  // scratch for reparent's walk (no allocation per call)
};

}  // namespace usvplan::detail
