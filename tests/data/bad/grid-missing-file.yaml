format: 1
name: bad-example
bounds: [[0, 0], [100, 100]]
start: {position: [10, 10], heading: 0}
goal: {position: [90, 90], tolerance: 5}
vessel: {speed: 2}
current:
  grid: {file: currents.nc, u: uo, v: vo}
  eddies:
    - {center: [30, 70], a: [20, 20], core_radius: 8}
obstacles:
  inflation: 1.2
  static:
    - polygon: [[40, 40], [60, 40], [60, 60], [40, 60]]
ships:
  - {name: A, radius: 2, start: [0, 50], velocity: [1, 0]}
