// `--local none`: the pure path follower. It steers at the line-of-sight point on the global
// path at full speed, crabbing against the live current (the heading that holds the track
// toward that point, as in eq. 6), and ignores every ship: the baseline that shows what
// the local planners add.
#include "usvplan/cost/sailing_time.hpp"
#include "usvplan/local/heading_control.hpp"
#include "usvplan/local/planner.hpp"

namespace usvplan {
namespace {

class PathFollower final : public LocalPlanner {
 public:
  PathFollower() = default;
  std::string name() const override { return "none"; }

  LocalDecision decide(const LocalContext& ctx) override {
    const VesselSpec& spec = ctx.scenario->vessel;
    const Vec2 p = ctx.own.position;
    const Vec2 to = ctx.lookahead - p;
    const double dist = to.norm();
    LocalDecision out;
    out.command.u = spec.speed;
    if (dist < 1e-9) return out;  // on the point: hold course
    const Vec2 current = ctx.scenario->current->at(p, ctx.t);
    const double wanted = crabHeading(current, to / dist, spec.speed);
    out.command.r = yawRateToward(angleDiff(wanted, ctx.own.heading), spec);
    return out;
  }
};

}  // namespace

std::unique_ptr<LocalPlanner> makePathFollower(const ParamValues& /*params*/) {
  return std::make_unique<PathFollower>();
}

}  // namespace usvplan
