#include "coc_rrtstar.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "usvplan/cost/sailing_time.hpp"

namespace usvplan::detail {

// ---------------------------------------------------------------------------------------------
// Virtual fields (eqs. 7-11)

VirtualFieldModel::VirtualFieldModel(const Scenario& scenario, const PlannerParams& params)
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

SocmfSampler::SocmfSampler(const Scenario& scenario, const PlannerParams& params)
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

OcConstraints::OcConstraints(const CurrentField& field, const PlannerParams& params)
    : field_(field),
      probes_(static_cast<int>(std::lround(params.constraint_samples))),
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

// ---------------------------------------------------------------------------------------------
// Polishing the best path in sailing time

namespace {

class PathPolisher {
 public:
  PathPolisher(const PlanRequest& request, std::vector<Vec2>& path)
      : field_(*request.scenario->current),
        obstacles_(request.scenario->inflated_islands),
        speed_(request.scenario->vessel.speed),
        t0_(request.t0),
        bounds_(request.scenario->bounds),
        path_(path) {}

  double leg(Vec2 a, Vec2 b, double t) const { return legTime(field_, a, b, speed_, t); }
  double total() const { return pathTime(field_, path_, speed_, t0_); }

  /// Joins path[i] to the farthest path[j] whose direct leg is free and sails faster than the
  /// legs i..j it replaces (departing at the running arrival time at path[i]).
  void shortcut() {
    double t = t0_;
    for (std::size_t i = 0; i + 2 < path_.size(); ++i) {
      // Times of the legs after i, departing in turn.
      legs_.clear();
      double tk = t;
      for (std::size_t k = i; k + 1 < path_.size(); ++k) {
        const double dt = leg(path_[k], path_[k + 1], tk);
        legs_.push_back(dt);
        tk += dt;
      }
      for (std::size_t j = path_.size() - 1; j >= i + 2; --j) {
        double skipped = 0.0;
        for (std::size_t k = i; k < j; ++k) skipped += legs_[k - i];
        if (!obstacles_.segmentFree(path_[i], path_[j])) continue;
        if (leg(path_[i], path_[j], t) < skipped) {
          path_.erase(path_.begin() + static_cast<std::ptrdiff_t>(i + 1), path_.begin() + static_cast<std::ptrdiff_t>(j));
          break;
        }
      }
      t += leg(path_[i], path_[i + 1], t);
    }
  }

  /// Splits every leg longer than max_len into equal parts.
  void split(double max_len) {
    std::vector<Vec2> out{path_.front()};
    for (std::size_t i = 1; i < path_.size(); ++i) {
      const Vec2 a = path_[i - 1], b = path_[i];
      const int parts = std::max(1, static_cast<int>(std::ceil(distance(a, b) / max_len)));
      for (int k = 1; k < parts; ++k) out.push_back(a + (b - a) * (static_cast<double>(k) / parts));
      out.push_back(b);
    }
    path_ = std::move(out);
  }

  /// One round of pattern search at one scale. Each "hat" move picks a centre vertex c (every
  /// `stride`-th interior vertex), displaces it by h along one of 8 compass directions and the
  /// vertices between it and c +- stride by the linearly tapering share of that displacement, and
  /// is kept when the legs from c - stride to c + stride sail faster and stay free; h halves from
  /// h0 to h_min. stride 1 moves single vertices; larger strides bend whole stretches at once,
  /// which single-vertex moves (Gauss-Seidel on a chain) would need very many rounds to do.
  void descend(std::size_t stride, double h0, double h_min, const std::function<bool()>& out_of_time) {
    constexpr double k = std::numbers::sqrt2 / 2.0;
    static constexpr std::array<Vec2, 8> dirs = {Vec2{1, 0}, Vec2{0, 1}, Vec2{-1, 0}, Vec2{0, -1},
                                                 Vec2{k, k},  Vec2{-k, k}, Vec2{-k, -k}, Vec2{k, -k}};
    const std::size_t last = path_.size() - 1;
    if (last < 2) return;
    arrivals();
    for (std::size_t c = std::min(stride, last - 1); c < last; c += stride) {
      if (out_of_time()) return;
      const std::size_t lo = c >= stride ? c - stride : 0, hi = std::min(c + stride, last);
      // Legs lo..hi of a candidate, departing at the arrival time at lo.
      auto stretch = [&](const std::vector<Vec2>& pts) {
        double t = arrival_[lo];
        for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
          t += leg(pts[i], pts[i + 1], t);
          if (!std::isfinite(t)) return kInfinity;
        }
        return t - arrival_[lo];
      };
      auto free = [&](const std::vector<Vec2>& pts) {
        for (std::size_t i = 0; i + 1 < pts.size(); ++i)
          if (!bounds_.contains(pts[i + 1]) || !obstacles_.segmentFree(pts[i], pts[i + 1])) return false;
        return true;
      };
      std::vector<Vec2> cur(path_.begin() + static_cast<std::ptrdiff_t>(lo), path_.begin() + static_cast<std::ptrdiff_t>(hi + 1));
      std::vector<Vec2> cand = cur;
      double best = stretch(cur);
      for (double h = h0; h >= h_min; h *= 0.5) {
        bool moved = true;
        while (moved) {
          moved = false;
          for (const Vec2& d : dirs) {
            for (std::size_t i = lo + 1; i < hi; ++i) {
              const double w = 1.0 - static_cast<double>(i > c ? i - c : c - i) / static_cast<double>(stride);
              cand[i - lo] = cur[i - lo] + d * (h * w);
            }
            const double tc = stretch(cand);
            if (tc < best && free(cand)) {
              cur = cand;
              best = tc;
              moved = true;
              break;
            }
          }
        }
      }
      std::copy(cur.begin(), cur.end(), path_.begin() + static_cast<std::ptrdiff_t>(lo));
      // The clock along the moved stretch: the next stretch starts inside it.
      for (std::size_t i = lo; i < hi; ++i) arrival_[i + 1] = arrival_[i] + leg(path_[i], path_[i + 1], arrival_[i]);
    }
  }

 private:
  const CurrentField& field_;
  const ObstacleMap& obstacles_;
  double speed_, t0_;
  Bounds bounds_;
  std::vector<Vec2>& path_;
  std::vector<double> legs_;
  std::vector<double> arrival_;  // clock at each vertex

  void arrivals() {
    arrival_.assign(path_.size(), t0_);
    for (std::size_t i = 0; i + 1 < path_.size(); ++i) arrival_[i + 1] = arrival_[i] + leg(path_[i], path_[i + 1], arrival_[i]);
  }
};

}  // namespace

void polishInSailingTime(std::vector<Vec2>& path, const PlanRequest& request, double step, int rounds,
                         const std::function<bool()>& out_of_time,
                         std::vector<std::pair<std::string, double>>& extra) {
  if (path.size() < 2) return;
  const std::vector<Vec2> original = path;
  PathPolisher polish(request, path);
  const double before = polish.total();
  extra.emplace_back("time_tree_path", before);
  polish.shortcut();
  extra.emplace_back("time_after_shortcut", polish.total());
  polish.split(step);
  for (std::size_t stride : {8u, 4u, 2u, 1u})
    for (int r = 0; r < rounds; ++r) polish.descend(stride, step / 4.0, 0.25, out_of_time);
  extra.emplace_back("time_after_descent", polish.total());
  polish.shortcut();
  const double after = polish.total();
  // Each move is judged on the legs it changes, departing at the arrival time it finds; in a
  // time-varying field the later legs' clocks shift too, so keep the polish only if it paid.
  if (!(after <= before)) path = original;
  extra.emplace_back("time_polished", std::min(after, before));
}

}  // namespace usvplan::detail
