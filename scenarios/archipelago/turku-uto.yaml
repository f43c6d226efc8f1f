# usvplan real-voyage scenario (docs/real-data.md, "The archipelago voyage"): Turku to Utö through
# the Turku archipelago (Saaristomeri), Finland, about 92 km by water.
#   coastline: GSHHG at full resolution through GMT (Debian gmt-gshhg-full): about 3000 islands,
#              34 000 vertices inside the bounds after Douglas-Peucker 10 m; 50 m safety margin
#   current:   currents.nc, a SYNTHETIC wind drift turning with the inertial period, 25 hourly
#              steps (scripts/make-archipelago-data.py)
#   traffic:   ais.csv, 20 SYNTHETIC AIS ships along the fairway (fairway.csv) and across the outer
#              archipelago, class A every 10 s and class B every 30 s
# Positions are metres about `origin` (x east, y north).
format: 1
name: archipelago-turku-uto
description: "Real-voyage scenario: a USV sails from Turku to Utö through the Turku archipelago on GSHHG full, in a gridded current, among 20 AIS ships."
origin: {lat: 60.1, lon: 21.75}
bounds: [[-26000, -42000], [26000, 42000]]           # 59.72...60.48 N, 21.28...22.22 E
start: {position: [19422, 34394], heading: -2.0}     # 60.41 N 22.10 E, south of Ruissalo, Turku
goal: {position: [-21087, -36613], tolerance: 200}   # 59.77 N 21.37 E, off Utö
vessel:
  speed: 10.0          # m/s, still water
  max_yaw_rate: 0.3    # rad/s
  max_accel: 1.0       # m/s^2
  max_yaw_accel: 0.3   # rad/s^2
  radius: 5.0          # m
current:
  grid: {file: currents.nc, u: uo, v: vo, start_time: "2024-06-01T00:00:00Z"}
coastlines:
  - gshhg: full        # land; a lake inside an island counts as land (a sea voyage)
    tolerance: 10      # m, Douglas-Peucker
    margin: 50         # m from every shore
ais: {file: ais.csv}   # t = 0 is the current's start_time
planner:               # scaled to an 52 x 84 km map of narrow channels (the paper's are for 1 km)
  step: 500
  sampling_range: 1000
  influence_range: 500
  tree_sublength: 100
  grid_resolution: 100
  reference_resolution: 100
  dwa_horizon: 20
  dwa_rollout_dt: 1.0
  dwa_dist_cap: 60     # m: the channels are a few hundred metres wide
  colregs_range: 2000
  colregs_tcpa_max: 300
  colregs_dcpa_safe: 200
  judge_range: 2000
  judge_tcpa_max: 300
  judge_dcpa_safe: 200
  control_rate: 1
  lookahead: 200
  sim_time_limit: 15000
  replan_period: 3600  # s: the current changes hourly
