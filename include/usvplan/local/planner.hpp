#pragma once
// The local planner interface. Every control step the simulator hands the planner what its
// sensors would see (own state, live current, ships' positions and velocities, the global
// path and the lookahead point); the planner returns a (u, r) command. A planner object serves
// one run and may keep state between calls (latched COLREGs encounters).
#include <memory>
#include <string>
#include <vector>

#include "usvplan/core/vec2.hpp"
#include "usvplan/env/traffic.hpp"
#include "usvplan/scenario/scenario.hpp"
#include "usvplan/vessel/model.hpp"

namespace usvplan {

struct ObservedShip {
  std::string name;
  double radius{0};
  Vec2 position;
  Vec2 velocity;
};

struct LocalContext {
  const Scenario* scenario{nullptr};
  const VesselModel* model{nullptr};
  double t{0};
  VesselState own;
  std::vector<ObservedShip> ships;
  const std::vector<Vec2>* global_path{nullptr};
  std::size_t path_index{0};  ///< index of the next path vertex ahead
  Vec2 lookahead;             ///< line-of-sight point on the global path
  Vec2 goal;
  double dt{0.1};             ///< control period, s
};

struct LocalDecision {
  VesselCommand command;
  std::string note;  ///< e.g. "dead end: slowing", "give-way TS1"
};

class LocalPlanner {
 public:
  virtual ~LocalPlanner() = default;
  virtual std::string name() const = 0;
  virtual LocalDecision decide(const LocalContext& ctx) = 0;
};

/// Names accepted by makeLocalPlanner (the CLI's --local): none, dwa, dwa-colregs, dwa-dstar, proposed.
std::vector<std::string> localPlannerNames();
std::unique_ptr<LocalPlanner> makeLocalPlanner(const std::string& name, const PlannerParams& params);

/// The pure path follower (`--local none`): steers at the lookahead point at full speed,
/// crabbing against the current, and ignores every ship.
std::unique_ptr<LocalPlanner> makePathFollower(const PlannerParams& params);

}  // namespace usvplan
