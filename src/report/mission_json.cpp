#include "usvplan/report/mission_json.hpp"

#include "usvplan/cost/sailing_time.hpp"
#include "usvplan/report/plan_json.hpp"

namespace usvplan {
namespace {

nlohmann::json orderFigures(const MissionOrder& o, nlohmann::json& j, bool timings) {
  j["order_method"] = o.method;
  j["order_estimate"] = numberOrNull(o.estimate);
  j["order_lower_bound"] = numberOrNull(o.lower_bound);
  j["proven_optimal"] = o.proven_optimal;
  if (timings) {
    j["matrix_cpu"] = o.matrix_cpu;
    j["order_cpu"] = o.order_cpu;
  }
  return j;
}

}  // namespace

nlohmann::json missionPlanToJson(const MissionPlan& plan, bool timings) {
  nlohmann::json j;
  nlohmann::json order = nlohmann::json::array();
  for (std::size_t t : plan.order.order) order.push_back(plan.points[t + 1].name);
  j["order"] = std::move(order);
  nlohmann::json legs = nlohmann::json::array();
  for (const MissionLeg& leg : plan.legs) {
    const VoyagePoint& to = plan.points[leg.to];
    legs.push_back({{"from", plan.points[leg.from].name},
                    {"to", to.name},
                    {"sailing_time", numberOrNull(leg.plan.sailing_time)},
                    {"path_length", numberOrNull(leg.plan.path_length)},
                    {"arrival_time", numberOrNull(leg.plan.feasible ? leg.arrive : kInfinity)},
                    {"departure_time", leg.depart}});
  }
  j["legs"] = std::move(legs);
  j["total_time"] = numberOrNull(plan.total_time);
  return orderFigures(plan.order, j, timings);
}

nlohmann::json missionRunToJson(const MissionRun& run) {
  nlohmann::json j;
  j["order"] = run.order;
  nlohmann::json legs = nlohmann::json::array();
  for (const MissionRunLeg& leg : run.legs)
    legs.push_back({{"from", leg.from},
                    {"to", leg.to},
                    {"sailing_time", numberOrNull(leg.sailing_time)},
                    {"path_length", leg.path_length},
                    {"arrival_time", numberOrNull(leg.arrival_time)},
                    {"departure_time", leg.departure_time}});
  j["legs"] = std::move(legs);
  j["total_time"] = numberOrNull(run.total_time);
  j["targets_reached"] = run.targets_reached;
  j["order_method"] = run.order_method;
  j["order_estimate"] = numberOrNull(run.order_estimate);
  j["order_lower_bound"] = numberOrNull(run.order_lower_bound);
  return j;
}

}  // namespace usvplan
