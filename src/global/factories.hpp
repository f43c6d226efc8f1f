#pragma once
// Internal: one factory per planner, defined next to each planner, collected by registry.cpp.
#include <memory>

#include "usvplan/global/planner.hpp"

namespace usvplan::detail {

std::unique_ptr<GlobalPlanner> makeAStar(const PlannerParams& p);          // astar.cpp
std::unique_ptr<GlobalPlanner> makeAStarBSpline(const PlannerParams& p);   // astar.cpp / bspline.cpp
std::unique_ptr<GlobalPlanner> makeAStarTime(const PlannerParams& p);      // astar.cpp
std::unique_ptr<GlobalPlanner> makeReference(const PlannerParams& p);      // reference.cpp
std::unique_ptr<GlobalPlanner> makeRrt(const PlannerParams& p);            // rrt.cpp
std::unique_ptr<GlobalPlanner> makeRrtStar(const PlannerParams& p);        // rrt.cpp
std::unique_ptr<GlobalPlanner> makeCocRrtStar(const PlannerParams& p);     // rrt.cpp / coc_rrtstar.cpp
#ifdef USVPLAN_HAVE_OMPL
std::unique_ptr<GlobalPlanner> makeOmplRrtStar(const PlannerParams& p);         // ompl_planners.cpp
std::unique_ptr<GlobalPlanner> makeOmplInformedRrtStar(const PlannerParams& p); // ompl_planners.cpp
std::unique_ptr<GlobalPlanner> makeOmplBitStar(const PlannerParams& p);         // ompl_planners.cpp
#endif

}  // namespace usvplan::detail
