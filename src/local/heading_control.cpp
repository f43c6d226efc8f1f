#include "usvplan/local/heading_control.hpp"

#include <algorithm>
#include <cmath>

namespace usvplan {

double yawRateToward(double e, const VesselSpec& spec) {
  constexpr double kGain = 1.5;  // 1/s: heading-error time constant of 2/3 s
  const double braking = spec.max_yaw_accel > 0.0 ? std::sqrt(spec.max_yaw_accel * std::abs(e)) : spec.max_yaw_rate;
  const double mag = std::min({spec.max_yaw_rate, kGain * std::abs(e), braking});
  return std::copysign(mag, e);
}

}  // namespace usvplan
