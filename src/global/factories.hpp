#pragma once
// Internal: one factory per planner, defined next to each planner, collected by registry.cpp.
#include <memory>

#include "usvplan/global/planner.hpp"

namespace usvplan::detail {

std::unique_ptr<GlobalPlanner> makeAStar(const ParamValues& p);          // astar.cpp
std::unique_ptr<GlobalPlanner> makeAStarBSpline(const ParamValues& p);   // astar.cpp / bspline.cpp
std::unique_ptr<GlobalPlanner> makeAStarTime(const ParamValues& p);      // astar.cpp
std::unique_ptr<GlobalPlanner> makeReference(const ParamValues& p);      // reference.cpp
std::unique_ptr<GlobalPlanner> makeRrt(const ParamValues& p);            // rrt.cpp
std::unique_ptr<GlobalPlanner> makeRrtStar(const ParamValues& p);        // rrt.cpp
std::unique_ptr<GlobalPlanner> makeCocRrtStar(const ParamValues& p);     // rrt.cpp / coc_rrtstar.cpp
#ifdef USVPLAN_HAVE_OMPL
std::unique_ptr<GlobalPlanner> makeOmplRrtStar(const ParamValues& p);         // ompl_planners.cpp
std::unique_ptr<GlobalPlanner> makeOmplInformedRrtStar(const ParamValues& p); // ompl_planners.cpp
std::unique_ptr<GlobalPlanner> makeOmplBitStar(const ParamValues& p);         // ompl_planners.cpp
#endif

}  // namespace usvplan::detail
