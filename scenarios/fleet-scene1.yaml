# usvplan scenario; see DESIGN.md for the format and docs/fleet.md for the fleet
format: 1
name: fleet-scene1
description: "Scene 1's map (islands, eddies) surveyed by a fleet of 3 vessels sharing 12 stations, least makespan (docs/fleet.md)."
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
obstacles:
  inflation: 1.3         # outline scale (1 + E) of eq. (2), about each centroid
  static:
    - polygon: [[252.0, 157.8], [277.6, 145.1], [297.7, 160.1], [291.4, 177.6], [265.7, 194.5], [250.7, 177.0]]
    - polygon: [[-308.8, -236.9], [-305.4, -265.6], [-259.2, -279.8], [-238.7, -259.4], [-230.1, -238.5], [-231.2, -208.3], [-266.2, -188.0], [-300.5, -198.9]]
    - polygon: [[-388.8, 139.6], [-414.2, 124.8], [-410.0, 99.3], [-390.1, 82.7], [-356.7, 82.2], [-343.1, 101.6], [-347.5, 139.5], [-366.8, 146.0]]
    - polygon: [[434.8, 136.0], [384.5, 109.5], [378.7, 58.5], [397.6, 29.9], [448.5, 46.0], [461.1, 83.9]]
    - polygon: [[-260.6, 64.5], [-222.1, 53.6], [-197.8, 57.0], [-189.2, 85.7], [-195.6, 121.3], [-219.6, 131.6], [-257.2, 120.0], [-266.9, 91.7]]
    - polygon: [[-65.7, -200.0], [-86.5, -200.1], [-104.6, -228.1], [-87.3, -244.2], [-65.8, -237.5], [-58.7, -224.4]]
    - polygon: [[136.0, 390.2], [176.7, 361.7], [217.6, 376.1], [214.2, 430.1], [158.9, 460.9], [127.5, 442.7]]
    - polygon: [[-341.4, -50.8], [-334.6, -9.5], [-358.4, 7.2], [-389.8, 0.2], [-399.7, -24.1], [-366.3, -60.8]]
    - polygon: [[-183.8, -387.2], [-225.4, -381.6], [-260.9, -404.8], [-265.6, -430.7], [-253.1, -469.6], [-201.6, -485.8], [-181.6, -463.6], [-154.5, -429.8]]
    - polygon: [[0.9, 178.3], [-16.1, 165.4], [-14.3, 145.3], [-0.8, 121.7], [22.3, 118.7], [41.2, 122.4], [54.7, 145.4], [47.7, 177.9], [28.8, 178.8]]
    - polygon: [[102.1, -148.5], [137.8, -144.7], [165.4, -111.4], [143.0, -85.2], [100.9, -79.7], [82.4, -120.6]]
    - polygon: [[-56.4, 291.1], [-80.4, 301.1], [-133.3, 293.2], [-141.8, 254.8], [-114.1, 209.2], [-70.6, 216.7], [-53.3, 245.2]]
    - polygon: [[-202.3, 345.8], [-216.3, 389.9], [-275.5, 388.4], [-294.1, 367.8], [-282.1, 311.9], [-238.4, 316.6]]
    - polygon: [[58.2, 12.2], [52.4, 25.9], [31.0, 30.8], [15.1, 20.0], [4.7, 7.2], [6.6, -17.6], [20.0, -22.5], [37.5, -24.0], [60.9, -10.1]]
planner:               # paper Table 3; any key may be left out
  current_gain: 1.2    # F_oc
  obstacle_gain: 1.1   # F_oo
  range_coefficient: 15  # U_s
  influence_range: 15  # rho_0, m
  heading_weight: 0.08 # alpha
  dist_weight: 0.3     # beta
  velocity_weight: 0.2 # gamma
fleet:                 # each vessel: its own start, optionally its own vessel keys and goal
  - {name: A, start: {position: [-430, -346], heading: 0.7854}}                      # ends at its last station
  - {name: B, start: {position: [420, -430], heading: 2.3}, vessel: {speed: 8.0}, goal: {position: [400, 400], tolerance: 10}}
  - {name: C, start: {position: [-420, 430], heading: -0.7854}}                      # ends at its last station
mission:
  order: optimise        # a fleet always optimises: each vessel's share in its best order
  objective: makespan    # or: total (the sum of the vessels' times)
  targets:               # each reached within its tolerance, left after its dwell (s)
    - {name: S1, position: [-320, 220], tolerance: 20}
    - {name: S2, position: [-150, -250], tolerance: 20}
    - {name: S3, position: [120, -300], tolerance: 20, dwell: 20}
    - {name: S4, position: [300, -150], tolerance: 20}
    - {name: S5, position: [-20, 60], tolerance: 20}
    - {name: S6, position: [200, 20], tolerance: 20}
    - {name: S7, position: [-330, -120], tolerance: 20, dwell: 20}
    - {name: S8, position: [-60, 400], tolerance: 20}
    - {name: S9, position: [300, 300], tolerance: 20}
    - {name: S10, position: [90, 230], tolerance: 20}
    - {name: S11, position: [-440, 320], tolerance: 20}
    - {name: S12, position: [430, -300], tolerance: 20}
