// The global planners by name (`--planner`). A planner is its own file plus one row here; a
// planner defined elsewhere (a test, a program) is one registerGlobalPlanner() call.
#include <mutex>

#include "factories.hpp"
#include "usvplan/global/grid_params.hpp"
#include "usvplan/global/planner.hpp"
#include "usvplan/global/sampling_params.hpp"

namespace usvplan {

Registry<GlobalPlannerEntry>& globalPlannerRegistry() {
  static const ParamGroup* sampling = &SamplingParams::group();
  static const ParamGroup* grid = &GridParams::group();
  static Registry<GlobalPlannerEntry> registry(
      "global planner", "--planner",
      {
          {"astar", "the paper's A*: 8-connected grid, shortest distance, current ignored", {grid}, &detail::makeAStar},
          {"astar-bspline", "the paper's A* smoothed by a cubic B-spline", {grid}, &detail::makeAStarBSpline},
          {"astar-time", "A* in sailing time (eq. 6) on a 16/32-direction lattice, then polished", {grid},
           &detail::makeAStarTime},
          {"rrt", "RRT (LaValle 1998), distance cost, first path", {sampling}, &detail::makeRrt},
          {"rrtstar", "RRT* (Karaman & Frazzoli 2011), distance cost: the paper's baseline", {sampling},
           &detail::makeRrtStar},
          {"coc-rrtstar", "the paper's COC-RRT* (Algorithms 1-3), sailing-time cost", {sampling},
           &detail::makeCocRrtStar},
          {"reference", "time-optimal reference: dense lattice A* in sailing time, polished", {grid},
           &detail::makeReference},
#ifdef USVPLAN_HAVE_OMPL
          {"ompl-rrtstar", "OMPL's RRTstar on the same problem (peer)", {sampling}, &detail::makeOmplRrtStar},
          {"ompl-informed-rrtstar", "OMPL's InformedRRTstar (peer)", {sampling}, &detail::makeOmplInformedRrtStar},
          {"ompl-bitstar", "OMPL's BIT* (peer)", {sampling}, &detail::makeOmplBitStar},
#endif
      });
  return registry;
}

GlobalPlannerTraits GlobalPlannerEntry::traits() const {
  // Asked of a planner built with the defaults; planners are cheap to build (the work is in solve()).
  return make(ParamValues{})->traits();
}

std::vector<std::string> globalPlannerNames() { return globalPlannerRegistry().names(); }

std::unique_ptr<GlobalPlanner> makeGlobalPlanner(const std::string& name, const ParamValues& params) {
  return globalPlannerRegistry().get(name).make(params);
}

GlobalPlannerTraits globalPlannerTraits(const std::string& name) { return globalPlannerRegistry().get(name).traits(); }

}  // namespace usvplan
