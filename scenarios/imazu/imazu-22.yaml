# usvplan scenario (format 1): Imazu problem 22 (docs/encounters.md); written by `usvplan bench --encounters --emit`.
# The own ship sails north along x = 0 at 10 m/s from (0, -1000) to (0, 1000): it is at y = -1000 + 10 t.
# Every ship holds its velocity (none reacts); each comment says what it would do if nobody altered.
# Rerun as the benchmark does: usvplan simulate THIS.yaml --global astar --local proposed
format: 1
name: imazu-22
description: "Imazu problem 22: 3 ships (overtaking, crossing-give-way, crossing-give-way), all meeting the own ship at (0, 0) at t = 100 s"
bounds: [[-1202.5, -1202.5], [1202.5, 1202.5]]
start: {position: [0.000, -1000.000], heading: 1.5707963267948966}
goal: {position: [0.000, 1000.000], tolerance: 10}
vessel: {speed: 10, max_yaw_rate: 0.8, max_accel: 2.0, max_yaw_accel: 1.6, radius: 3}
ships:
  - {name: TS1, radius: 5, start: [0.000, -700.000], velocity: [0.0000, 7.0000]}  # overtaking: Table 4 (X -4.200, Y 0.000 NM, course 000), 7 m/s
  - {name: TS2, radius: 5, start: [707.107, -707.107], velocity: [-7.0711, 7.0711]}  # crossing-give-way: Table 4 (X -4.243, Y 4.243 NM, course 315), 10 m/s
  - {name: TS3, radius: 5, start: [1000.000, 0.000], velocity: [-10.0000, 0.0000]}  # crossing-give-way: Table 4 (X 0.000, Y 6.000 NM, course 270), 10 m/s
