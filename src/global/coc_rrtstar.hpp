#pragma once
// COC-RRT*'s own parts (the paper, section 3.1; docs/coc-rrtstar.md): the virtual fields of
// eqs. 7-11, SOCMFSample (Algorithm 2, eqs. 12-13), OCConstraints (Algorithm 3, eqs. 14-15) and
// the post-processing of the best path in sailing time. The loop they plug into is
// sampling_planner.hpp's, shared with rrtstar.
#include <functional>
#include <vector>

#include "sampling_planner.hpp"

namespace usvplan::detail {

/// The virtual field at a point, as vectors (reading of eqs. 10-11: the vector sum).
struct VirtualField {
  Vec2 current;   ///< U_c: F_oc * c (eq. 7), angle delta
  Vec2 obstacle;  ///< U_o: eq. 8's magnitude, pointing away from the nearest inflated outline (angle epsilon)
  Vec2 sum() const { return current + obstacle; }
  double strength() const { return sum().norm(); }  ///< eq. 10
  double angle() const { return sum().angle(); }    ///< replaces eq. 11's weighted mean of angles
};

/// Eqs. 7-9 for one scenario.
class VirtualFieldModel {
 public:
  VirtualFieldModel(const Scenario& scenario, const SamplingParams& params);
  VirtualField at(Vec2 q, double t) const;
  /// Eq. 8's sum over the vertices of island i of x*_{o,i} / x_{o,i}: (1 + E) per vertex for eq. 2's
  /// scaling about the centroid.
  double vertexRatioSum(int island) const { return ratio_sums_[static_cast<std::size_t>(island)]; }

 private:
  const Scenario& scenario_;
  double current_gain_, obstacle_gain_, influence_range_;
  std::vector<double> ratio_sums_;
};

/// Algorithm 2. With probability goal_bias the goal; otherwise with probability uniform_ratio a
/// uniform sample over the bounds (keeps the planner probabilistically complete); otherwise
/// q_rand = q_T + (U_sum / U_s) rho (cos theta, sin theta), rho uniform in [0, M], theta the
/// virtual field's angle turned toward the path heading psi at q_T by a uniform part of
/// |psi - delta| / 2. q_T is the newest node; psi the heading of the leg into it (toward the goal
/// at the root).
class SocmfSampler final : public Sampler {
 public:
  SocmfSampler(const Scenario& scenario, const SamplingParams& params);
  Vec2 sample(const SearchView& view, Rng& rng) override;
  const VirtualFieldModel& field() const { return field_; }

 private:
  VirtualFieldModel field_;
  Bounds bounds_;
  double goal_bias_, uniform_ratio_, range_coefficient_, sampling_range_;
};

/// Algorithm 3: e = constraint_samples probes, area-uniform in the disc of radius M about the
/// midpoint of q_new and q_T; q_new is rejected when the current speed at any probe exceeds
/// current_limit (the paper's 2 B_s).
class OcConstraints final : public StateConstraint {
 public:
  OcConstraints(const CurrentField& field, const SamplingParams& params);
  bool accept(Vec2 q_new, const SearchView& view, Rng& rng) override;

 private:
  const CurrentField& field_;
  int probes_;
  double radius_, limit_;
};

}  // namespace usvplan::detail
