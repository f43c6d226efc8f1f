# usvplan scenario; see DESIGN.md for the format and docs/fleet.md for the fleet
format: 1
name: fleet-scene3
description: "Scene 3's islands, time-varying current and four threat ships with a fleet of 3 vessels sharing 9 stations (docs/fleet.md)."
bounds: [[-500, -500], [500, 500]]  # metres, x east, y north
vessel:
  speed: 10.0          # still-water forward speed u, m/s (paper Table 3)
  max_yaw_rate: 0.8    # r, rad/s (paper Table 3)
  max_accel: 2.0       # m/s^2, bounds the dynamic window
  max_yaw_accel: 1.6   # rad/s^2, bounds the dynamic window
  radius: 3.0          # hull collision radius, m
current:
  eddies:                # eq. (1); core_radius regularises the 1/r singularity
    - {center: [-27, -192], a: [355, 355], core_radius: 77}
    - {center: [242, 232], a: [617, 617], core_radius: 134}
    - {center: [-418, -81], a: [292, -292], core_radius: 64}
  variation:             # paper 4.3: centres wander inside a circle, peak speeds change
    center_jitter: 10.0  # m, radius of the circle each centre moves in
    peak_speed: [0.0, 7.0]  # m/s, each eddy's peak speed drawn uniformly
    period: 5.0          # s between draws
    seed: 3
obstacles:
  inflation: 1.3         # outline scale (1 + E) of eq. (2), about each centroid
  static:
    - polygon: [[-389.9, 74.9], [-355.2, 59.7], [-321.6, 97.1], [-326.8, 134.7], [-372.3, 150.2], [-405.9, 102.6]]
    - polygon: [[45.2, -247.4], [35.4, -231.7], [20.9, -231.6], [3.6, -237.5], [5.2, -250.1], [8.5, -271.2], [19.6, -272.1], [35.5, -269.2], [41.8, -261.5]]
    - polygon: [[-112.1, -341.5], [-147.3, -351.9], [-161.7, -389.8], [-137.6, -419.0], [-92.5, -405.3], [-91.7, -361.9]]
    - polygon: [[303.0, -2.6], [336.2, 13.7], [339.5, 45.5], [319.2, 70.3], [284.4, 77.0], [273.5, 54.5], [272.7, 19.1]]
    - polygon: [[159.8, -185.8], [186.6, -210.5], [231.3, -212.2], [242.1, -186.8], [245.7, -156.4], [228.6, -119.7], [209.3, -116.8], [173.8, -119.0], [167.5, -157.6]]
    - polygon: [[-406.8, 285.0], [-418.2, 258.6], [-411.7, 234.4], [-374.9, 213.0], [-357.2, 232.7], [-342.5, 265.5], [-370.4, 296.5]]
    - polygon: [[60.9, 341.6], [36.3, 293.8], [58.0, 263.1], [96.6, 249.9], [129.3, 255.9], [141.7, 301.9], [120.3, 343.8], [81.5, 354.1]]
    - polygon: [[391.2, -258.6], [422.3, -247.3], [422.2, -216.3], [407.4, -204.7], [375.8, -211.8], [371.4, -236.1]]
    - polygon: [[-188.3, 94.9], [-210.2, 85.3], [-217.9, 58.5], [-219.0, 41.9], [-196.5, 26.8], [-174.7, 25.3], [-160.2, 44.9], [-150.8, 68.0], [-171.4, 88.8]]
    - polygon: [[-169.3, 220.2], [-149.4, 232.0], [-155.3, 277.2], [-167.1, 297.4], [-201.2, 310.6], [-230.9, 277.4], [-230.3, 250.1], [-208.9, 216.5]]
    - polygon: [[-281.1, -127.4], [-275.9, -143.3], [-265.6, -147.8], [-250.5, -146.4], [-242.2, -138.4], [-236.1, -124.5], [-247.2, -109.7], [-261.0, -110.0], [-270.8, -115.1]]
    - polygon: [[-274.6, 433.0], [-275.7, 416.8], [-255.9, 400.8], [-238.2, 407.0], [-229.9, 427.7], [-239.5, 445.4], [-253.7, 452.7]]
ships:
  - {name: TS1, radius: 5.0, start: [-211.5, -269.9], velocity: [0.000, -5.000]}   # -90 deg to the route, meets it at t=16 s
  - {name: TS2, radius: 5.0, start: [-107.0, -152.1], velocity: [4.736, -1.602]}   # -75 deg to the route, meets it at t=40 s
  - {name: TS3, radius: 5.0, speed: 5.0, waypoints: [[394.2, 237.5], [379.8, 199.5], [359.7, 164.6], [333.9, 133.9], [302.1, 109.7], [271.9, 82.9], [249.7, 49.6], [227.5, 16.2], [205.3, -17.1], [183.1, -50.4], [160.8, -83.8], [142.5, -120.0], [123.1, -155.4], [100.8, -188.8], [78.6, -222.1], [56.4, -255.4], [53.6, -259.6]]}   # head-on, sails the route backwards, meets own ship at t=62 s
  - {name: TS4, radius: 5.0, start: [777.3, 133.6], velocity: [-4.967, 0.572]}   # +110 deg to the route, meets it at t=82 s
planner:               # paper Table 3; any key may be left out
  current_gain: 1.2    # F_oc
  obstacle_gain: 1.1   # F_oo
  range_coefficient: 15  # U_s
  influence_range: 15  # rho_0, m
  heading_weight: 0.08 # alpha
  dist_weight: 0.3     # beta
  velocity_weight: 0.2 # gamma
fleet:                 # each vessel: its own start, optionally its own vessel keys and goal
  - {name: A, start: {position: [-410, -410], heading: 0.7854}, goal: {position: [410, 410], tolerance: 10}}  # scene 3's own voyage
  - {name: B, start: {position: [410, -410], heading: 2.3562}}     # ends at its last station
  - {name: C, start: {position: [-410, 410], heading: -0.7854}}    # ends at its last station
mission:
  order: optimise
  objective: makespan
  targets:
    - {name: T1, position: [-300, -250], tolerance: 10}
    - {name: T2, position: [-100, -220], tolerance: 10}
    - {name: T3, position: [100, -350], tolerance: 10}
    - {name: T4, position: [300, -330], tolerance: 10}
    - {name: T5, position: [150, 0], tolerance: 10}
    - {name: T6, position: [-50, 150], tolerance: 10}
    - {name: T7, position: [-300, 0], tolerance: 10}
    - {name: T8, position: [250, 220], tolerance: 10}
    - {name: T9, position: [-100, 380], tolerance: 10}
