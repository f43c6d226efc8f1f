#pragma once
// Every tunable parameter of usvplan in one documented struct, with the paper's Table 3 values
// as defaults. The scenario's `planner:` block may override any of them by name; the table
// returned by parameterTable() is the single source for names, defaults, ranges and docs
// (the loader, `usvplan sweep`, `usvplan tune` and docs/parameters.md all read it).
#include <string>
#include <vector>

namespace usvplan {

struct PlannerParams {
  // --- COC-RRT* virtual fields (eqs. 7-13), paper Table 3 ---
  double current_gain{1.2};        ///< F_oc
  double obstacle_gain{1.1};       ///< F_oo
  double range_coefficient{15};    ///< U_s
  double influence_range{15};      ///< rho_0, m
  // --- sampling planners ---
  double sampling_range{60};       ///< M, m: SOCMFSample radius and the neighbour radius cap
  double step{30};                 ///< p, m: Steer's extension step
  double current_limit{9.0};       ///< 2·B_s, m/s: OCConstraints rejects where |c| exceeds it
  double constraint_samples{8};    ///< e: OCConstraints' random probes per new node
  double goal_bias{0.1};           ///< Algorithm 2: probability of returning the goal
  double uniform_ratio{0.5};       ///< share of uniform samples mixed into SOCMFSample (docs/coc-rrtstar.md)
  double rrt_iterations{5000};     ///< default iteration budget of rrt / rrtstar / coc-rrtstar (docs/coc-rrtstar.md)
  double rrtstar_gamma{0};         ///< RRT* neighbour-radius constant; 0 = from the map's free area
  double tree_sublength{10};       ///< m, sub-leg length of coc-rrtstar's in-tree sailing times (eq. 6)
  double polish_rounds{1};         ///< coc-rrtstar: rounds per scale of moving path vertices downhill in sailing time
  // --- grid planners ---
  double grid_resolution{5};       ///< m, astar / astar-time cell size
  double time_directions{32};      ///< astar-time neighbourhood (16 or 32)
  double reference_resolution{2.5};///< m, reference lattice spacing
  double reference_directions{32}; ///< reference lattice directions (32 or 64)
  // --- DWA (eq. 16), paper Table 3 ---
  double heading_weight{0.08};     ///< alpha
  double dist_weight{0.3};         ///< beta
  double velocity_weight{0.2};     ///< gamma
  double dwa_speed_samples{7};     ///< u samples across the dynamic window
  double dwa_yaw_samples{15};      ///< r samples across the dynamic window
  double dwa_horizon{6.0};         ///< s, rollout horizon
  double dwa_rollout_dt{0.25};     ///< s, rollout integration step
  double dwa_dist_cap{60.0};       ///< m, clearance beyond which the dist critic saturates
  // --- COLREGs (Rules 13-17) ---
  double colregs_range{200};       ///< m, ships farther than this are not classified
  double colregs_tcpa_max{60};     ///< s, encounters with TCPA beyond this are ignored
  double colregs_dcpa_safe{40};    ///< m, CPA below which an encounter is a risk of collision
  double headon_sector{0.2618};    ///< rad (15 deg): half-width of the head-on sector (Rule 14)
  double overtaking_sector{1.1781};///< rad (67.5 deg): half-width of the astern sector, 22.5 deg abaft the beam (Rule 13)
  // --- simulation ---
  double control_rate{10};         ///< Hz, local-planner decisions
  double lookahead{40};            ///< m, line-of-sight lookahead on the global path
  double sim_time_limit{600};      ///< s, run ends here if the goal was not reached
  double replan_period{5};         ///< s, replanning in a time-varying current (scene 3)
  double replan_iterations{1000};  ///< iteration budget of a warm-started replan; 0 = the first plan's (docs/simulation.md)
};

struct ParamInfo {
  const char* name;
  double PlannerParams::*member;
  double min, max;
  const char* doc;
  bool integer{false};
};

/// Every parameter: name (the `planner:` key), member, valid range and a one-line doc.
const std::vector<ParamInfo>& parameterTable();
const ParamInfo* findParameter(const std::string& name);

}  // namespace usvplan
