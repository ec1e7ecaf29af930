# Bad: zero robot radius.
name: base
world:
  bounds: [0, 0, 550, 400]
robot:
  radius: 0
  max_speed: 20
stick:
  length: 20
  width: 10
  tolerance: 0.5
goal_tolerance: 2
obstacles:
  - {type: circle, center: [300, 100], radius: 20}
  - {type: rectangle, center: [120, 200], size: [40, 60], angle: 0.3}
  - {type: polygon, points: [[400, 50], [460, 60], [430, 120]]}
  - type: circle
    center: [200, 300]
    radius: 15
    motion: {type: linear, velocity: [3, -2]}
  - type: rectangle
    center: [350, 250]
    size: [30, 30]
    motion: {type: waypoints, points: [[350, 250], [350, 150]], speed: 10, cycle: pingpong}
pairs:
  - name: pair1
    start: {i: [40, 60], j: [60, 60]}
    goal:  {i: [480, 330], j: [500, 330]}
  - name: pair2
    start: {i: [40, 340], j: [60, 340]}
    goal:  {i: [480, 80], j: [500, 80]}
