// The three sampling planners as parts plugged into one loop (sampling_planner.hpp).
//   rrt:         LaValle 1998, distance cost, stops at the first path into the goal region.
//   rrtstar:     Karaman & Frazzoli 2011, distance cost, the paper's RRT* baseline.
//   coc-rrtstar: the paper's Algorithms 1-3 with sailing-time cost (docs/coc-rrtstar.md).
#include <cmath>

#include "coc_rrtstar.hpp"
#include "factories.hpp"
#include "route_polisher.hpp"
#include "sampling_planner.hpp"

namespace usvplan::detail {
namespace {

SamplingParts uniformDistanceParts(const PlanRequest& r, const SamplingParams& p) {
  SamplingParts parts;
  parts.sampler = std::make_unique<UniformGoalSampler>(r.scenario->bounds, p.goal_bias);
  parts.cost = std::make_unique<DistanceCost>();
  return parts;
}

/// rrt and rrtstar: uniform goal-biased samples, distance cost; `optimise` rewires (RRT*).
std::unique_ptr<GlobalPlanner> makeDistancePlanner(const char* name, bool optimise, const ParamValues& values) {
  const SamplingParams p = SamplingParams::from(values);
  SamplingPlannerSpec spec;
  spec.name = name;
  spec.optimise = optimise;
  spec.make_parts = [p](const PlanRequest& r) { return uniformDistanceParts(r, p); };
  return std::make_unique<SamplingPlanner>(std::move(spec), p);
}

}  // namespace

std::unique_ptr<GlobalPlanner> makeRrt(const ParamValues& values) { return makeDistancePlanner("rrt", false, values); }

std::unique_ptr<GlobalPlanner> makeRrtStar(const ParamValues& values) {
  return makeDistancePlanner("rrtstar", true, values);
}

std::unique_ptr<GlobalPlanner> makeCocRrtStar(const ParamValues& values) {
  const SamplingParams p = SamplingParams::from(values);
  SamplingPlannerSpec spec;
  spec.name = "coc-rrtstar";
  spec.optimise = true;
  spec.make_parts = [p](const PlanRequest& r) {
    SamplingParts parts;
    parts.sampler = std::make_unique<SocmfSampler>(*r.scenario, p);
    parts.constraint = std::make_unique<OcConstraints>(*r.scenario->current, p);
    parts.cost = std::make_unique<SailingTimeCost>(*r.scenario, p.tree_sublength, r.t0);
    return parts;
  };
  spec.post_process = [step = p.step, rounds = p.polish_rounds](std::vector<Vec2>& path, const PlanRequest& r,
                                              const std::function<bool()>& out_of_time,
                                              std::vector<std::pair<std::string, double>>& extra) {
    polishInSailingTime(path, r, step, rounds, out_of_time, extra);
  };
  return std::make_unique<SamplingPlanner>(std::move(spec), p);
}

}  // namespace usvplan::detail
