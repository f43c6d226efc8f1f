# usvplan scenario (format 1): Imazu problem 1 (docs/encounters.md); written by `usvplan bench --encounters --emit`.
# The own ship sails north along x = 0 at 10 m/s from (0, -1000) to (0, 1000): it is at y = -1000 + 10 t.
# Every ship holds its velocity (none reacts); each comment says what it would do if nobody altered.
# Rerun as the benchmark does: usvplan simulate THIS.yaml --global astar --local proposed
format: 1
name: imazu-01
description: "Imazu problem 1: 1 ship (head-on), all meeting the own ship at (0, 0) at t = 100 s"
bounds: [[-1202.5, -1202.5], [1202.5, 1202.5]]
start: {position: [0.000, -1000.000], heading: 1.5707963267948966}
goal: {position: [0.000, 1000.000], tolerance: 10}
vessel: {speed: 10, max_yaw_rate: 0.8, max_accel: 2.0, max_yaw_accel: 1.6, radius: 3}
ships:
  - {name: TS1, radius: 5, start: [0.000, 1000.000], velocity: [0.0000, -10.0000]}  # head-on: Table 4 (X 6.000, Y 0.000 NM, course 180), 10 m/s
