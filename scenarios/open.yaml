# open: one pair crosses the paper's world with no obstacles at all (the planners' baseline).
name: open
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
obstacles: []
pairs:
  - name: pair1
    start: {i: [40, 60], j: [60, 60]}
    goal:  {i: [480, 330], j: [500, 330]}
