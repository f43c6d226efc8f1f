# usvplan scenario (format 1): a mission whose stations come from a GPX file (a chart
# plotter's route), in the order of least sailing time; docs/missions.md.
format: 1
name: mission-gpx
description: "Four sampling stations from stations.gpx, visited in the best order in a steady set to the north-east, back to the start."
origin: {lat: 55.2950, lon: 10.9200}      # x = y = 0
bounds: [[-1500, -1200], [2000, 2000]]
start: {position: [-1000, -800], heading: 0.6}
vessel: {speed: 5.0, max_yaw_rate: 0.5, max_accel: 1.0, max_yaw_accel: 0.8, radius: 2.0}
current:
  uniform: [0.6, 0.4]                     # m/s
obstacles:
  static:
    - circle: {center: [800, 300], radius: 120}   # a shoal between the stations
mission:
  targets_file: stations.gpx              # route points, names kept (needs origin)
  order: optimise
  return_to_start: true
