# A safety margin in metres (docs/scenario-format.md, `obstacles`): every island's planning
# outline is a true offset of its shore, 25 m here, with round corners. The U-shaped island's
# 40 m bay closes (narrower than twice the margin); the gap between the islet and the U (70 m)
# stays open with 20 m to spare. Collisions are still judged against the real shores.
#   usvplan plan scenarios/margin-demo.yaml --planner astar-time --png margin.png
format: 1
name: margin-demo
description: "A 25 m safety margin about a U-shaped island, an islet and a round rock."
bounds: [[-300, -200], [300, 200]]
start: {position: [-260, -150], heading: 0.5}
goal: {position: [260, 150], tolerance: 5}
vessel: {speed: 5, max_yaw_rate: 0.8, max_accel: 1, max_yaw_accel: 1, radius: 3}
obstacles:
  margin: 25
  static:
    - polygon: [[-120, -100], [20, -100], [20, 60], [-30, 60], [-30, -60], [-70, -60], [-70, 60], [-120, 60]]
    - polygon: [[90, -60], [130, -80], [150, -30], [110, -10]]
    - circle: {center: [120, 110], radius: 20}
