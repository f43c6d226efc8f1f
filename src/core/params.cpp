#include "usvplan/core/params.hpp"

#include <algorithm>

namespace usvplan {

const std::vector<ParamInfo>& parameterTable() {
  using P = PlannerParams;
  static const std::vector<ParamInfo> table = {
      {"current_gain", &P::current_gain, 0, 100, "F_oc, ocean-current gain of the virtual field (eq. 7; Table 3: 1.2)"},
      {"obstacle_gain", &P::obstacle_gain, 0, 100, "F_oo, obstacle gain of the virtual field (eq. 8; Table 3: 1.1)"},
      {"range_coefficient", &P::range_coefficient, 1e-6, 1e6, "U_s, range coefficient of SOCMFSample (eqs. 12-13; Table 3: 15)"},
      {"influence_range", &P::influence_range, 0, 1e4, "rho_0, m, influence range of the obstacle field (eq. 8; Table 3: 15)"},
      {"sampling_range", &P::sampling_range, 1e-3, 1e5, "M, m, SOCMFSample radius and neighbour-radius cap"},
      {"step", &P::step, 1e-3, 1e5, "p, m, Steer's extension step"},
      {"current_limit", &P::current_limit, 0, 1e3, "2*B_s, m/s, OCConstraints rejects a node where the current exceeds it"},
      {"constraint_samples", &P::constraint_samples, 0, 1000, "e, random probes of OCConstraints per new node", true},
      {"goal_bias", &P::goal_bias, 0, 1, "probability that a sample is the goal (Algorithm 2: 0.1)"},
      {"uniform_ratio", &P::uniform_ratio, 0, 1, "share of uniform samples mixed into SOCMFSample (probabilistic completeness)"},
      {"rrt_iterations", &P::rrt_iterations, 1, 1e8, "default iteration budget of rrt, rrtstar and coc-rrtstar", true},
      {"rrtstar_gamma", &P::rrtstar_gamma, 0, 1e7, "RRT* neighbour-radius constant gamma; 0 = derived from the free area"},
      {"tree_sublength", &P::tree_sublength, 0.1, 1e4, "m, sub-leg length of coc-rrtstar's in-tree sailing times (eq. 6)"},
      {"polish_rounds", &P::polish_rounds, 0, 1000, "rounds per scale of coc-rrtstar's downhill vertex moves on the best path", true},
      {"grid_resolution", &P::grid_resolution, 0.1, 1e4, "m, cell size of astar and astar-time"},
      {"time_directions", &P::time_directions, 8, 64, "neighbourhood of astar-time: 8, 16 or 32 directions", true},
      {"reference_resolution", &P::reference_resolution, 0.1, 1e4, "m, lattice spacing of the reference solver"},
      {"reference_directions", &P::reference_directions, 8, 64, "directions of the reference lattice (32 or 64)", true},
      {"heading_weight", &P::heading_weight, 0, 100, "alpha, DWA heading weight (eq. 16; Table 3: 0.08)"},
      {"dist_weight", &P::dist_weight, 0, 100, "beta, DWA dist weight (eq. 16; Table 3: 0.3)"},
      {"velocity_weight", &P::velocity_weight, 0, 100, "gamma, DWA velocity weight (eq. 16; Table 3: 0.2)"},
      {"dwa_speed_samples", &P::dwa_speed_samples, 1, 200, "surge-speed samples across the dynamic window", true},
      {"dwa_yaw_samples", &P::dwa_yaw_samples, 1, 400, "yaw-rate samples across the dynamic window", true},
      {"dwa_horizon", &P::dwa_horizon, 0.1, 120, "s, DWA rollout horizon"},
      {"dwa_rollout_dt", &P::dwa_rollout_dt, 0.01, 10, "s, DWA rollout integration step"},
      {"dwa_dist_cap", &P::dwa_dist_cap, 0.1, 1e4, "m, clearance beyond which the dist critic saturates"},
      {"colregs_range", &P::colregs_range, 0, 1e5, "m, ships farther than this are not classified"},
      {"colregs_tcpa_max", &P::colregs_tcpa_max, 0, 1e4, "s, encounters with a larger TCPA are not yet a risk"},
      {"colregs_dcpa_safe", &P::colregs_dcpa_safe, 0, 1e4, "m, a CPA below this is a risk of collision (Rule 7)"},
      {"headon_sector", &P::headon_sector, 0, 1.5708, "rad, half-width of the head-on sector (Rule 14; 15 deg)"},
      {"overtaking_sector", &P::overtaking_sector, 0, 3.1416, "rad, half-width of the astern sector (Rule 13; 67.5 deg)"},
      {"control_rate", &P::control_rate, 0.1, 1000, "Hz, local-planner decision rate"},
      {"lookahead", &P::lookahead, 0.1, 1e4, "m, line-of-sight lookahead on the global path"},
      {"sim_time_limit", &P::sim_time_limit, 1, 1e6, "s, a run that has not reached the goal ends here"},
      {"replan_period", &P::replan_period, 0.1, 1e5, "s, replanning period in a time-varying current"},
      {"replan_iterations", &P::replan_iterations, 0, 1e8,
       "iterations of a replan warm-started from the rest of the plan (sampling planners); 0 = the first plan's budget", true},
  };
  return table;
}

const ParamInfo* findParameter(const std::string& name) {
  const auto& t = parameterTable();
  auto it = std::find_if(t.begin(), t.end(), [&](const ParamInfo& p) { return name == p.name; });
  return it == t.end() ? nullptr : &*it;
}

}  // namespace usvplan
