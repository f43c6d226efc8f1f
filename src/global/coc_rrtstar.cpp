#include "coc_rrtstar.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "usvplan/cost/sailing_time.hpp"

namespace usvplan::detail {

// ---------------------------------------------------------------------------------------------
// Virtual fields (eqs. 7-11)

VirtualFieldModel::VirtualFieldModel(const Scenario& scenario, const SamplingParams& params)
    : scenario_(scenario),
      current_gain_(params.current_gain),
      obstacle_gain_(params.obstacle_gain),
      influence_range_(params.influence_range) {
  // Eq. 8's x*_{o,i} / x_{o,i}: the inflated vertex's distance from the centroid over the real
  // vertex's, summed over the island's vertices. Eq. 2 scales about the area centroid, so each
  // term is the inflation (1 + E); computing it from the two outlines keeps that literal.
  const auto& inflated = scenario.inflated_islands.polygons();
  const auto& real = scenario.islands.polygons();
  ratio_sums_.reserve(inflated.size());
  for (std::size_t k = 0; k < inflated.size(); ++k) {
    const Polygon& big = inflated[k];
    double sum = 0.0;
    if (k < real.size() && real[k].size() == big.size()) {
      const Vec2 c = polygonCentroid(real[k]);
      for (std::size_t i = 0; i < big.size(); ++i) {
        const double r = distance(real[k][i], c);
        sum += r > 0.0 ? distance(big[i], c) / r : scenario.inflation;
      }
    } else {
      sum = scenario.inflation * static_cast<double>(big.size());
    }
    ratio_sums_.push_back(sum);
  }
}

VirtualField VirtualFieldModel::at(Vec2 q, double t) const {
  VirtualField f;
  f.current = scenario_.current->at(q, t) * current_gain_;
  if (scenario_.inflated_islands.empty() || !(influence_range_ > 0.0)) return f;
  const NearestOutline n = scenario_.inflated_islands.nearest(q);
  if (n.index < 0 || n.distance > influence_range_) return f;
  // Eq. 8 with rho the distance to the nearest inflated outline point (eq. 9's (x_o, y_o)).
  // Tree nodes are never on an outline; the floor only keeps the field finite if one were.
  const double rho = std::max(n.distance, 1e-3);
  const double strength =
      0.5 * obstacle_gain_ * vertexRatioSum(n.index) * (1.0 / rho - 1.0 / influence_range_);
  Vec2 away = (q - n.point).normalized();
  if (n.inside || away == Vec2{})
    away = (q - polygonCentroid(scenario_.inflated_islands.polygons()[static_cast<std::size_t>(n.index)])).normalized();
  f.obstacle = away * strength;
  return f;
}

// ---------------------------------------------------------------------------------------------
// SOCMFSample (Algorithm 2, eqs. 12-13)

SocmfSampler::SocmfSampler(const Scenario& scenario, const SamplingParams& params)
    : field_(scenario, params),
      bounds_(scenario.bounds),
      goal_bias_(params.goal_bias),
      uniform_ratio_(params.uniform_ratio),
      range_coefficient_(params.range_coefficient),
      sampling_range_(params.sampling_range) {}

Vec2 SocmfSampler::sample(const SearchView& view, Rng& rng) {
  if (rng.chance(goal_bias_)) return view.request.goal;  // Algorithm 2, steps 1-2
  if (rng.chance(uniform_ratio_)) return uniformInBounds(bounds_, rng);
  const PlanningTree& tree = view.tree;
  const int t_node = tree.newest();  // q_T
  const Vec2 q_t = tree.position(t_node);
  const int parent = tree.parent(t_node);
  // psi: the heading of the planned path at q_T (of the leg into it; toward the goal at the root).
  const double psi = parent == PlanningTree::kNoParent ? (view.request.goal - q_t).angle()
                                                        : (q_t - tree.position(parent)).angle();
  const VirtualField f = field_.at(q_t, view.clock(t_node));
  const double delta = f.angle();  // Algorithm 2, step 5: delta <- delta_sum
  const double theta = delta + rng.uniform() * angleDiff(psi, delta) / 2.0;
  const double rho = rng.uniform(0.0, sampling_range_);
  return q_t + Vec2::polar(f.strength() / range_coefficient_ * rho, theta);
}

// ---------------------------------------------------------------------------------------------
// OCConstraints (Algorithm 3, eqs. 14-15)

OcConstraints::OcConstraints(const CurrentField& field, const SamplingParams& params)
    : field_(field),
      probes_(params.constraint_samples),
      radius_(params.sampling_range),
      limit_(params.current_limit) {}

bool OcConstraints::accept(Vec2 q_new, const SearchView& view, Rng& rng) {
  const int t_node = view.tree.newest();
  const Vec2 q_s = (q_new + view.tree.position(t_node)) * 0.5;
  const double t = view.clock(t_node);
  for (int j = 0; j < probes_; ++j)
    if (field_.at(uniformInDisc(q_s, radius_, rng), t).norm() > limit_) return false;
  return true;
}

}  // namespace usvplan::detail
