#pragma once
// The bounded heading controller shared by the planners that choose a heading rather than a
// yaw rate (the path follower, vo-colregs): one place, so both steer alike.
#include "usvplan/vessel/spec.hpp"

namespace usvplan {

/// Yaw-rate command for a heading error e (rad, > 0: the wanted heading is to port):
/// proportional near the target, never faster than the rate from which the yaw acceleration
/// limit can still stop the turn at the target (sqrt(2·a·|e|), halved for margin), and within
/// max_yaw_rate. No overshoot, no chatter.
double yawRateToward(double e, const VesselSpec& spec);

}  // namespace usvplan
