#pragma once
// The dynamic window approach (paper 3.2, eq. 16; DESIGN.md "Eq. 16"; docs/local-planners.md),
// in Nav2 DWB's shape: a trajectory generator proposes (u, r) samples in the dynamic window and
// rolls each out with the vessel model in the live current, with every ship moved along its own
// velocity; a list of critics (critics.hpp) scores or vetoes them. The paper's four variants
// (dwa, dwa-colregs, dwa-dstar, proposed) are four critic lists given to one DwaPlanner.
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "usvplan/local/dwa_params.hpp"
#include "usvplan/local/planner.hpp"

namespace usvplan {

class Critic;

/// The (u, r) commands reachable within one control period from the present (u, r).
struct DynamicWindow {
  double u_min{0}, u_max{0};  ///< m/s, within [0, vessel speed]
  double r_min{0}, r_max{0};  ///< rad/s, within [-max_yaw_rate, max_yaw_rate]
};
/// Window around (own.u, own.r): +-max_accel*dt and +-max_yaw_accel*dt, clipped to the limits.
DynamicWindow dynamicWindow(const VesselState& own, const VesselSpec& spec, double dt);

/// One sample: the command, its rollout and what the generator measured along it once for all
/// critics (so the dist, D*, admissibility and COLREGs critics share one geometry pass).
struct Candidate {
  VesselCommand cmd;
  std::vector<VesselState> states;  ///< states[k] at tau = k * rollout_dt; states[0] is the present
  Vec2 end_ground_velocity;         ///< over ground at the end of the rollout (live current there)
  double rollout_dt{0};
  /// m, smallest distance of the rollout polyline to the inflated islands (the real outlines
  /// when the vessel already is inside an inflated one); +inf when no island is within reach.
  double island_clearance{std::numeric_limits<double>::infinity()};
  double end_island_clearance{std::numeric_limits<double>::infinity()};  ///< m, at the end state
  /// m per ctx.ships entry: smallest hull-to-hull gap over the rollout (centre distance minus
  /// both radii, exact between samples for straight relative motion); <= 0 means contact.
  std::vector<double> ship_clearance;
  std::vector<double> end_ship_clearance;  ///< m per ship, hull-to-hull gap at the end state
  /// s, first rollout time at which it touches an island or a hull (+inf: never in the horizon).
  double contact_time{std::numeric_limits<double>::infinity()};
  bool widened{false};  ///< a dead-end sample (outside the dynamic window)
  // Set by the planner's critic loop:
  bool vetoed{false};
  const char* vetoed_by{nullptr};

  const VesselState& end() const { return states.back(); }
  double horizon() const { return rollout_dt * static_cast<double>(states.size() - 1); }
  /// Nearest obstacle of any kind over the rollout, m (islands and ships' hulls).
  double clearance() const;
};

/// Generates candidates: a grid of dwa_speed_samples x dwa_yaw_samples commands
/// across the window (both ends included, the yaw sample nearest 0 snapped to 0 so "hold
/// course" is always offered; 1 sample = the window's centre), each rolled out over
/// dwa_horizon at dwa_rollout_dt with ctx.model (or a kinematic model of the
/// scenario's vessel) in scenario->current->at(p, t + tau). `out` is reused between calls.
class TrajectoryGenerator {
 public:
  explicit TrajectoryGenerator(const DwaParams& params);
  ~TrajectoryGenerator();
  void generate(const LocalContext& ctx, std::vector<Candidate>& out);
  /// Dead-end samples: command u = 0 (brake) and the low end of the window, with the yaw rate
  /// across the whole [-max_yaw_rate, max_yaw_rate] (turning in place toward free water).
  void generateWidened(const LocalContext& ctx, std::vector<Candidate>& out);
  /// Rolls out the given commands and measures their clearances.
  void generateCommands(const LocalContext& ctx, const std::vector<VesselCommand>& commands,
                        std::vector<Candidate>& out);
  /// Sharpens contact_time from the step it falls in to the instant (bisection on the island
  /// segment, the exact root for a hull), for the dead end's choice among colliding samples.
  void refineContactTimes(const LocalContext& ctx, std::vector<Candidate>& cands) const;
  /// A ship's hull radius as the rollouts measure it: widened by dwa_track_sigmas x the track's
  /// position sigma (0 on the truth).
  double trackedRadius(const ObservedShip& ship) const;

 private:
  void rollout(const LocalContext& ctx, const VesselModel& model, VesselCommand cmd, Candidate& c) const;
  void measureIslands(const LocalContext& ctx, std::vector<Candidate>& out);
  const VesselModel& modelFor(const LocalContext& ctx);
  DwaParams params_;
  std::unique_ptr<VesselModel> fallback_model_;  ///< when ctx.model is null
  /// ctx.model stepping at dwa_model_step (3-DOF: its 0.01 s RK4 was 95 % of a 3-DOF run).
  std::unique_ptr<VesselModel> prediction_model_;
  // The islands within reach of this cycle's rollouts (rebuilt only when the subset changes).
  std::vector<int> island_ids_;
  const ObstacleMap* island_source_{nullptr};
  ObstacleMap near_islands_;
};

/// Options of the critic loop (for ablations and tests).
struct DwaOptions {
  bool normalise{true};  ///< divide each critic's scores by their sum over the surviving samples
};

/// One DWA planner: generator + critics. Scores are benefits (eq. 16's G is maximised):
/// G = sum_k weight_k * score_k / sum_j score_k(j) over the samples no critic vetoed.
class DwaPlanner final : public LocalPlanner {
 public:
  DwaPlanner(std::string name, const DwaParams& params, std::vector<std::unique_ptr<Critic>> critics,
             DwaOptions options = {});
  ~DwaPlanner() override;
  std::string name() const override { return name_; }
  LocalDecision decide(const LocalContext& ctx) override;

  /// The candidates of the last decide() (for tests, pictures and the debrief).
  const std::vector<Candidate>& lastCandidates() const { return candidates_; }
  const std::vector<std::unique_ptr<Critic>>& critics() const { return critics_; }

 private:
  /// Runs every critic over `cands`; returns the index of the best survivor or -1.
  int score(const LocalContext& ctx, std::vector<Candidate>& cands, std::string& note);
  std::string name_;
  DwaParams params_;
  std::vector<std::unique_ptr<Critic>> critics_;
  DwaOptions options_;
  TrajectoryGenerator generator_;
  std::vector<Candidate> candidates_;
  std::vector<std::vector<double>> raw_;  ///< per critic, per candidate
};

}  // namespace usvplan
