// Turning circle and stopping distance measured by simulation, for any VesselModel.
#include <cmath>
#include <limits>
#include <vector>

#include "usvplan/vessel/model.hpp"

namespace usvplan {

namespace {
/// Straight running at `speed`, held long enough for any controller memory to settle.
VesselState settledStraight(const VesselModel& model, double speed, double dt) {
  VesselState s;
  s.u = speed;
  for (double t = 0.0; t < 60.0; t += dt) s = model.step(s, {speed, 0.0}, {}, dt);
  s.position = {};
  s.heading = 0.0;
  return s;
}
}  // namespace

double simulatedTurningDiameter(const VesselModel& model, double speed, double yaw_rate, double dt) {
  VesselState s = settledStraight(model, speed, dt);
  // Let the turn settle (speed loss, drift), then sample one full revolution uniformly in time:
  // on a steady circle the mean of such samples is the centre.
  for (double t = 0.0; t < 120.0; t += dt) s = model.step(s, {speed, yaw_rate}, {}, dt);
  if (std::abs(s.r) < 1e-9) return std::numeric_limits<double>::infinity();
  const auto n = static_cast<long>(std::llround(kTwoPi / std::abs(s.r) / dt));
  std::vector<Vec2> track;
  track.reserve(static_cast<std::size_t>(n));
  for (long i = 0; i < n; ++i) {
    track.push_back(s.position);
    s = model.step(s, {speed, yaw_rate}, {}, dt);
  }
  Vec2 centre;
  for (const Vec2& p : track) centre += p;
  centre = centre / static_cast<double>(track.size());
  double radius = 0.0;
  for (const Vec2& p : track) radius += distance(p, centre);
  return 2.0 * radius / static_cast<double>(track.size());
}

double simulatedStoppingDistance(const VesselModel& model, double speed, double dt, double t_max) {
  VesselState s = settledStraight(model, speed, dt);
  double dist = 0.0;
  for (double t = 0.0; t < t_max; t += dt) {
    const VesselState n = model.step(s, {0.0, 0.0}, {}, dt);
    const double step = distance(s.position, n.position);
    if (n.u <= 0.0) {  // stopped inside this step: interpolate on u
      const double f = s.u > n.u ? s.u / (s.u - n.u) : 1.0;
      return dist + f * step;
    }
    dist += step;
    s = n;
  }
  return dist;
}

}  // namespace usvplan
