#pragma once
// The local planner interface. Every control step the simulator hands the planner what its
// sensors would see (own state, live current, ships' positions and velocities, the global
// path and the lookahead point); the planner returns a (u, r) command. A planner object serves
// one run and may keep state between calls (latched COLREGs encounters).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "usvplan/core/registry.hpp"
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
  /// 1-sigma uncertainty of a tracked ship's position (m) and velocity (m/s), from its filter;
  /// 0 when the planner is told the truth (no `sensing:`).
  double position_sigma{0};
  double velocity_sigma{0};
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
  Vec2 goal;                  ///< where the vessel makes for now: the goal, or a mission's next point
  double goal_tolerance{-1};  ///< m, its tolerance; < 0: the scenario's goal tolerance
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

// ---------------------------------------------------------------------------------------------
// The registry (`--local NAME`)

struct LocalPlannerEntry {
  std::string name;
  std::string summary;                   ///< one line for help texts
  std::vector<CriticUse> critics;        ///< a DWA planner's critic list (empty for others)
  std::vector<const ParamGroup*> params; ///< the parameter groups it reads
  std::function<std::unique_ptr<LocalPlanner>(const ParamValues&)> make;
  bool paper{false};                     ///< one of the paper's four variants (Table 6)
};

/// Every local planner: the built-in ones (src/local/registry.cpp: the path follower, the
/// paper's four DWA variants (four critic lists) and the velocity-obstacle peer), then those registered.
Registry<LocalPlannerEntry>& localPlannerRegistry();
/// One line, for a local planner defined outside the library (a test, a program of one's own).
inline const LocalPlannerEntry& registerLocalPlanner(LocalPlannerEntry entry) {
  return localPlannerRegistry().add(std::move(entry));
}
/// The registry's names (the CLI's --local): none, dwa, dwa-colregs, dwa-dstar, proposed, vo-colregs, ...
std::vector<std::string> localPlannerNames();
/// A local planner by name: one the scenario defines (`local_planners:`), else a registered
/// one. Throws InputError for an unknown name (listing the known ones) or critic.
std::unique_ptr<LocalPlanner> makeLocalPlanner(const std::string& name, const ParamValues& params,
                                               const std::vector<LocalPlannerDefinition>& defined = {});
inline std::unique_ptr<LocalPlanner> makeLocalPlanner(const std::string& name, const Scenario& scenario) {
  return makeLocalPlanner(name, scenario.params, scenario.local_planners);
}
/// A DWA planner named `name` whose critics are `critics`, built from the critic registry.
std::unique_ptr<LocalPlanner> makeDwaPlanner(const std::string& name, const std::vector<CriticUse>& critics,
                                             const ParamValues& params);

/// The pure path follower (`--local none`): steers at the lookahead point at full speed,
/// crabbing against the current, and ignores every ship.
std::unique_ptr<LocalPlanner> makePathFollower(const ParamValues& params);

/// The velocity-obstacle planner with COLREGs sectors (`--local vo-colregs`, Kuwata et al.
/// 2014; src/local/velocity_obstacle.cpp): a peer of the DWA on the encounter benchmark.
std::unique_ptr<LocalPlanner> makeVoPlanner(const ParamValues& params);

}  // namespace usvplan
