# usvplan real-data demo (docs/real-data.md): the Great Belt (Storebaelt), Denmark.
#   coastline: GSHHG at full resolution through GMT (Debian gmt-gshhg-full, libgmt), 150 m
#              safety margin from every shore (a true offset), Douglas-Peucker 10 m;
#              demo-crude.yaml is the same voyage on the crude coastline with eq. 2's 1.02
#   current:   currents.nc, a SYNTHETIC CMEMS-style field (tidal-like flow plus two eddies,
#              land as _FillValue, int16 packed) made by scripts/make-demo-data.py
#   traffic:   ais.csv, three AIS-style ships in MarineCadastre's CSV layout
# Positions are metres about `origin` (x east, y north); the comments give them in degrees.
format: 1
name: demo-coast
description: "Real-data demo: a USV sails north up the Great Belt past Langeland through a gridded current, meeting AIS traffic."
origin: {lat: 55.2, lon: 10.85}
bounds: [[-25000, -40000], [25000, 45000]]       # 54.84...55.60 N, 10.46...11.24 E
start: {position: [9630, -36727], heading: 1.5708}  # 54.87 N 11.00 E, heading north
goal: {position: [0, 38966], tolerance: 300}         # 55.55 N 10.85 E
vessel:
  speed: 10.0          # m/s, still water
  max_yaw_rate: 0.3    # rad/s
  max_accel: 1.0       # m/s^2
  max_yaw_accel: 0.3   # rad/s^2
  radius: 5.0          # m
current:
  grid: {file: currents.nc, u: uo, v: vo, start_time: "2024-01-01T00:00:00Z"}
coastlines:
  - gshhg: full        # GSHHG level 1 (land); lakes inside it count as land: a sea voyage
    tolerance: 10      # m, Douglas-Peucker (4090 -> 3483 vertices in the bounds)
    margin: 150        # m from every shore, the islets' as the mainland's
ais: {file: ais.csv}   # t = 0 is the current's start_time
planner:               # the paper's parameters are for a 1 km map; this one is 50 x 85 km
  step: 2000
  sampling_range: 4000
  influence_range: 1000
  tree_sublength: 250
  grid_resolution: 250
  reference_resolution: 250
  dwa_horizon: 40
  dwa_rollout_dt: 1.0
  dwa_dist_cap: 300    # m: with 1500 the dist critic (beta 0.3 > alpha 0.08) turns the ship back
                       # from an overtaken AIS ship for hours (docs/real-data.md)
  colregs_range: 4000
  colregs_tcpa_max: 600
  colregs_dcpa_safe: 800
  judge_range: 4000    # the judge's own thresholds, at the same scale as the planner's
  judge_tcpa_max: 600
  judge_dcpa_safe: 800
  control_rate: 1
  lookahead: 800
  sim_time_limit: 14000
  replan_period: 3600  # s: the current changes hourly
