# usvplan scenario (format 1); an encounter of the local-planner suite (docs/local-planners.md).
# Own ship sails east along y = 0 at 10 m/s from (-400, 0): it is at x = -400 + 10 t.
format: 1
name: headon
description: "Rule 14: reciprocal courses, dead ahead; both alter to starboard."
bounds: [[-500, -500], [500, 500]]
start: {position: [-400, 0], heading: 0.0}
goal: {position: [400, 0], tolerance: 10.0}
vessel: {speed: 10.0, max_yaw_rate: 0.8, max_accel: 2.0, max_yaw_accel: 1.6, radius: 3.0}
ships:
  - {name: TS1, radius: 5.0, start: [200.0, 0.0], velocity: [-5.000, 0.000]}  # head-on, meets own ship at (0, 0), t = 40 s
