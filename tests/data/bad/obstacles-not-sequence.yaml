# Bad: obstacles as a scalar.
name: base
world:
  bounds: [0, 0, 550, 400]
robot:
  radius: 5
  max_speed: 20
stick:
  length: 20
  width: 10
  tolerance: 0.5
goal_tolerance: 2
obstacles: none
pairs:
  - name: pair1
    start: {i: [40, 60], j: [60, 60]}
    goal:  {i: [480, 330], j: [500, 330]}
  - name: pair2
    start: {i: [40, 340], j: [60, 340]}
    goal:  {i: [480, 80], j: [500, 80]}
