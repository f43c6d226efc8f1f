#include "usvplan/env/traffic.hpp"

#include <algorithm>
#include <stdexcept>

namespace usvplan {

ShipTrack ShipTrack::constantVelocity(Vec2 start, Vec2 velocity) {
  ShipTrack s;
  s.t_ = {0.0, 1.0};
  s.p_ = {start, start + velocity};
  s.extrapolate_ = true;
  return s;
}

ShipTrack ShipTrack::waypoints(const std::vector<Vec2>& points, double speed) {
  ShipTrack s;
  double t = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i > 0) {
      const double leg = distance(points[i - 1], points[i]);
      if (leg == 0.0) continue;  // repeated waypoint: no time passes
      t += leg / speed;
    }
    s.t_.push_back(t);
    s.p_.push_back(points[i]);
  }
  return s;
}

ShipTrack ShipTrack::timed(std::vector<double> times, std::vector<Vec2> points) {
  if (times.size() != points.size() || times.empty()) throw std::invalid_argument("ShipTrack::timed: sizes differ or empty");
  ShipTrack s;
  s.t_ = std::move(times);
  s.p_ = std::move(points);
  return s;
}

ShipState ShipTrack::at(double t) const {
  if (p_.size() == 1) return {p_[0], {}};
  const std::size_t n = t_.size();
  if (!extrapolate_) {
    if (t <= t_.front()) return {p_.front(), {}};
    if (t >= t_.back()) return {p_.back(), {}};
  }
  // Segment k with t_[k] <= t < t_[k+1] (clamped to the first/last for extrapolation).
  auto it = std::upper_bound(t_.begin(), t_.end(), t);
  std::size_t k = it == t_.begin() ? 0 : static_cast<std::size_t>(it - t_.begin()) - 1;
  k = std::min(k, n - 2);
  const double dt = t_[k + 1] - t_[k];
  const Vec2 v = (p_[k + 1] - p_[k]) / dt;
  return {p_[k] + v * (t - t_[k]), v};
}

}  // namespace usvplan
