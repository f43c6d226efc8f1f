#pragma once
// One RRT / RRT* loop with pluggable parts, OMPL-style: a Sampler proposes q_rand, a
// StateConstraint may veto q_new, and a LegCost prices a leg in the direction of travel. rrt,
// rrtstar and coc-rrtstar are this loop with different parts (see rrt.cpp):
//
//   rrt          uniform + goal bias, no constraint, distance, stops at the first path
//   rrtstar      uniform + goal bias, no constraint, distance, ChooseParent + Rewire
//   coc-rrtstar  SOCMFSample, OCConstraints, sailing time, ChooseParent + Rewire, any-time,
//                then the best path is polished in sailing time (coc_rrtstar.hpp)
//
// The loop is Algorithm 1 of the paper (Karaman & Frazzoli's RRT* for rrtstar): Sample, Nearest,
// Steer by p, CollisionFree(q_near, q_new) on the inflated islands, the constraint, then
// ChooseParent among the nodes within r = min(gamma sqrt(log n / n), M) and Rewire them. Costs
// are asymmetric: ChooseParent prices neighbour -> q_new, Rewire prices q_new -> neighbour. An
// infeasible leg (+inf) is never connected.
#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "rrt_tree.hpp"
#include "usvplan/core/rng.hpp"
#include "usvplan/global/planner.hpp"
#include "usvplan/global/sampling_params.hpp"

namespace usvplan::detail {

/// What the parts may read about the search in progress.
struct SearchView {
  const PlanningTree& tree;
  const PlanRequest& request;
  /// Clock (s) on arrival at a node: request.t0 plus the node's cost when the cost is sailing
  /// time, request.t0 otherwise. Time-varying fields are read at this time.
  std::function<double(int)> clock;
};

class Sampler {
 public:
  virtual ~Sampler() = default;
  virtual Vec2 sample(const SearchView& view, Rng& rng) = 0;
};

class StateConstraint {
 public:
  virtual ~StateConstraint() = default;
  /// False rejects q_new before it is connected (Algorithm 1, step 8).
  virtual bool accept(Vec2 q_new, const SearchView& view, Rng& rng) = 0;
};

class LegCost {
 public:
  virtual ~LegCost() = default;
  /// Cost of the leg a -> b departing at clock t; +inf when the leg cannot be sailed.
  virtual double leg(Vec2 a, Vec2 b, double t) const = 0;
  /// k such that leg(a, b, t) >= k |b - a| for every leg inside the box [lo, hi] and any t: lets
  /// ChooseParent and Rewire skip hopeless legs without pricing them.
  virtual double perMetreBound(Vec2 lo, Vec2 hi) const = 0;
  double lowerBound(Vec2 a, Vec2 b) const {
    return std::sqrt((b - a).squaredNorm()) *
           perMetreBound({std::min(a.x, b.x), std::min(a.y, b.y)}, {std::max(a.x, b.x), std::max(a.y, b.y)});
  }
  /// True when the cost is seconds (the tree's costs then advance the clock).
  virtual bool measuresTime() const = 0;
};

/// |b - a|, metres.
class DistanceCost final : public LegCost {
 public:
  double leg(Vec2 a, Vec2 b, double) const override { return distance(a, b); }
  double perMetreBound(Vec2, Vec2) const override { return 1.0; }
  bool measuresTime() const override { return false; }
};

/// Upper bounds of the current speed per square cell of the map, from the strongest current
/// sampled every `spacing` m on the cell's outline and inside it, padded by 15%. Not a proof (a
/// peak between samples could exceed it; the padding covers scene 1's sharpest eddy rim several
/// times over): a low bound can only make ChooseParent or Rewire skip a leg that would have
/// helped, never connect a wrong one. A time-varying field adds every eddy at its strongest.
/// cell = 0 and spacing = 0 (the defaults) scale with the map: cells of max(20 m, longer side /
/// 256) and samples every min(cell / 4, max(5 m, 2.5 x the field's integration step)) — 20 m
/// and 5 m on the paper's 1 km scenes; on a 50 x 85 km coast 332 m and 83 m (a fixed 5 m
/// lattice there would be 170 million samples, 1.4 GB).
class CurrentSpeedGrid {
 public:
  /// Memory bounds: a map larger than kMaxCells cells of `cell` m gets larger cells, and a cell
  /// is sampled at most kMaxSamplesPerSide times per side (so at most ~4e6 samples).
  static constexpr double kMaxCells = 2.5e5;
  static constexpr double kMaxCellsPerSide = 1.0e5;
  static constexpr int kMaxSamplesPerSide = 4;
  CurrentSpeedGrid(const Scenario& scenario, double t0, double cell = 0.0, double spacing = 0.0);
  /// Bound over every cell the box [lo, hi] touches (clamped to the map).
  double maxOver(Vec2 lo, Vec2 hi) const;
  double overall() const { return overall_; }

 private:
  Vec2 origin_;
  double cell_;
  int nx_, ny_;
  std::vector<double> bound_;  // nx_ * ny_, row-major in y
  double overall_{0};
};

/// Eq. 6 sailing time of the leg (cost/sailing_time.hpp), integrated with sub-legs of at most
/// `sublength` m; per metre at least 1 / (V + the current-speed bound over the box).
class SailingTimeCost final : public LegCost {
 public:
  SailingTimeCost(const Scenario& scenario, double sublength, double t0 = 0.0);
  double leg(Vec2 a, Vec2 b, double t) const override;
  double perMetreBound(Vec2 lo, Vec2 hi) const override { return 1.0 / (speed_ + grid_.maxOver(lo, hi)); }
  bool measuresTime() const override { return true; }

 private:
  const CurrentField& field_;
  double speed_, sublength_;
  CurrentSpeedGrid grid_;
};

/// Goal with probability goal_bias, otherwise uniform over the bounds (rrt, rrtstar).
class UniformGoalSampler final : public Sampler {
 public:
  UniformGoalSampler(Bounds bounds, double goal_bias) : bounds_(bounds), goal_bias_(goal_bias) {}
  Vec2 sample(const SearchView& view, Rng& rng) override;

 private:
  Bounds bounds_;
  double goal_bias_;
};

Vec2 uniformInBounds(const Bounds& b, Rng& rng);
/// Area-uniform point in the disc of radius r about c.
Vec2 uniformInDisc(Vec2 c, double r, Rng& rng);

struct SamplingParts {
  std::unique_ptr<Sampler> sampler;
  std::unique_ptr<StateConstraint> constraint;  ///< may be null
  std::unique_ptr<LegCost> cost;
};

/// Improves a finished path in place (coc-rrtstar's polish); may append figures to `extra`.
/// `out_of_time` turns true when the request's CPU-time limit is spent: stop early then.
using PathPostProcess = std::function<void(std::vector<Vec2>& path, const PlanRequest& request,
                                           const std::function<bool()>& out_of_time,
                                           std::vector<std::pair<std::string, double>>& extra)>;

struct SamplingPlannerSpec {
  std::string name;
  bool optimise{true};  ///< RRT* (ChooseParent + Rewire, any-time) vs RRT (first path)
  std::function<SamplingParts(const PlanRequest&)> make_parts;
  PathPostProcess post_process;  ///< may be empty
};

class SamplingPlanner final : public GlobalPlanner {
 public:
  SamplingPlanner(SamplingPlannerSpec spec, const SamplingParams& params) : spec_(std::move(spec)), params_(params) {}
  std::string name() const override { return spec_.name; }
  GlobalPlannerTraits traits() const override { return {.warm_starts = true}; }

 protected:
  PlanResult solve(const PlanRequest& request, Rng& rng, const Stopwatch& clock) override;

 private:
  SamplingPlannerSpec spec_;
  SamplingParams params_;
};

/// RRT*'s gamma for a 2-D space (Karaman & Frazzoli 2011): 2 (1 + 1/2)^(1/2) (free area / pi)^(1/2),
/// the free area being the bounds minus the inflated islands.
double rrtStarGamma(const Scenario& scenario);

}  // namespace usvplan::detail
