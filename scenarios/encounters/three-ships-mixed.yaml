# usvplan scenario (format 1); an encounter of the local-planner suite (docs/local-planners.md).
# Own ship sails east along y = 0 at 10 m/s from (-400, 0): it is at x = -400 + 10 t.
format: 1
name: three-ships-mixed
description: "Three ships: overtaking a slow ship (t = 30 s), a port crossing (t = 50 s), a starboard-bow crossing (t = 65 s)."
bounds: [[-500, -500], [500, 500]]
start: {position: [-400, 0], heading: 0.0}
goal: {position: [400, 0], tolerance: 10.0}
vessel: {speed: 10.0, max_yaw_rate: 0.8, max_accel: 2.0, max_yaw_accel: 1.6, radius: 3.0}
ships:
  - {name: TS1, radius: 5.0, start: [-190.0, 0.0], velocity: [3.000, 0.000]}  # ahead at 3 m/s, caught at (-100, 0), t = 30 s
  - {name: TS2, radius: 5.0, start: [100.0, 250.0], velocity: [0.000, -5.000]}  # from port, (100, 0) at t = 50 s
  - {name: TS3, radius: 5.0, start: [479.8, -229.8], velocity: [-3.536, 3.536]}  # from the starboard bow, (250, 0) at t = 65 s
