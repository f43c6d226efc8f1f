#include "rrt_tree.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

// nanoflann 1.4's copy of an empty sub-index trips g++ 12's -Wmaybe-uninitialized inside the
// header (root_bbox is filled before any use); silence it for that header only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <nanoflann.hpp>
#pragma GCC diagnostic pop

namespace usvplan::detail {
namespace {

using Metric = nanoflann::L2_Simple_Adaptor<double, PlanningTree, double, std::uint32_t>;
using KdTree = nanoflann::KDTreeSingleIndexDynamicAdaptor<Metric, PlanningTree, 2, std::uint32_t>;

/// nanoflann result set for the single nearest node. nanoflann only offers points strictly
/// closer than worstDist(), so we report the next double above the best distance: an equally
/// near point is then offered too and the lower index wins (independent of the sub-tree order).
class NearestLowestIndex {
 public:
  using DistanceType = double;
  using IndexType = std::uint32_t;

  bool addPoint(double dist, std::uint32_t index) {
    if (dist < best_ || (dist == best_ && index < index_)) {
      best_ = dist;
      index_ = index;
    }
    return true;
  }
  double worstDist() const { return std::nextafter(best_, std::numeric_limits<double>::infinity()); }
  bool full() const { return true; }
  std::uint32_t index() const { return index_; }

 private:
  double best_{std::numeric_limits<double>::max()};
  std::uint32_t index_{std::numeric_limits<std::uint32_t>::max()};
};

/// Collects every node strictly within the radius (squared distances, as the metric gives them).
class WithinRadius {
 public:
  using DistanceType = double;
  using IndexType = std::uint32_t;

  WithinRadius(double radius_squared, std::vector<int>& out) : r2_(radius_squared), out_(out) {}
  bool addPoint(double dist, std::uint32_t index) {
    if (dist < r2_) out_.push_back(static_cast<int>(index));
    return true;
  }
  double worstDist() const { return r2_; }
  bool full() const { return true; }

 private:
  double r2_;
  std::vector<int>& out_;
};

}  // namespace

struct PlanningTree::Index {
  explicit Index(const PlanningTree& data)
      // 2^24 nodes: the dynamic adaptor keeps log2(max)+1 sub-trees and visits each per query.
      : kd(2, data, nanoflann::KDTreeSingleIndexAdaptorParams(10), std::size_t{1} << 24) {}
  KdTree kd;
};

PlanningTree::PlanningTree() : index_(std::make_unique<Index>(*this)) {}
PlanningTree::~PlanningTree() = default;

int PlanningTree::add(Vec2 position, int parent, double cost) {
  const int id = static_cast<int>(points_.size());
  points_.push_back(position);
  parents_.push_back(parent);
  costs_.push_back(cost);
  children_.emplace_back();
  if (parent != kNoParent) children_[static_cast<std::size_t>(parent)].push_back(id);
  index_->kd.addPoints(static_cast<std::uint32_t>(id), static_cast<std::uint32_t>(id));
  return id;
}

void PlanningTree::reparent(int node, int new_parent, double new_cost) {
  const auto n = static_cast<std::size_t>(node);
  auto& siblings = children_[static_cast<std::size_t>(parents_[n])];
  siblings.erase(std::find(siblings.begin(), siblings.end(), node));
  children_[static_cast<std::size_t>(new_parent)].push_back(node);
  parents_[n] = new_parent;
  const double delta = new_cost - costs_[n];
  costs_[n] = new_cost;
  // Every descendant keeps its legs, so its cost moves by the same delta.
  stack_.assign(children_[n].begin(), children_[n].end());
  while (!stack_.empty()) {
    const auto c = static_cast<std::size_t>(stack_.back());
    stack_.pop_back();
    costs_[c] += delta;
    stack_.insert(stack_.end(), children_[c].begin(), children_[c].end());
  }
}

int PlanningTree::nearest(Vec2 q) const {
  NearestLowestIndex result;
  const double query[2] = {q.x, q.y};
  index_->kd.findNeighbors(result, query, nanoflann::SearchParams());
  return static_cast<int>(result.index());
}

void PlanningTree::within(Vec2 q, double radius, std::vector<int>& out) const {
  out.clear();
  WithinRadius result(radius * radius, out);
  const double query[2] = {q.x, q.y};
  index_->kd.findNeighbors(result, query, nanoflann::SearchParams());
  std::sort(out.begin(), out.end());
}

std::vector<Vec2> PlanningTree::pathTo(int node) const {
  std::vector<Vec2> path;
  for (int i = node; i != kNoParent; i = parent(i)) path.push_back(position(i));
  std::reverse(path.begin(), path.end());
  return path;
}

std::vector<std::pair<Vec2, Vec2>> PlanningTree::edges() const {
  std::vector<std::pair<Vec2, Vec2>> out;
  out.reserve(points_.size());
  for (std::size_t i = 1; i < points_.size(); ++i)
    if (parents_[i] != kNoParent) out.emplace_back(points_[static_cast<std::size_t>(parents_[i])], points_[i]);
  return out;
}

}  // namespace usvplan::detail
