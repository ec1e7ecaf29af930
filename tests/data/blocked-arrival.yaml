# A pair within one step of its goal, with a thin wall between: it must go round the wall's end (about 60 px
# away) instead of waiting for the straight motion to its goal. tests/planners/test_twin_mcs.cpp uses it.
name: blocked-arrival
world:
  bounds: [0, 0, 220, 220]
robot:
  radius: 5
  max_speed: 20
stick:
  length: 20
  width: 10
  tolerance: 0.5
goal_tolerance: 2
obstacles:
  - {type: rectangle, center: [109, 110], size: [2, 100]}
pairs:
  - name: pair1
    start: {i: [100, 100], j: [100, 120]}
    goal:  {i: [118, 100], j: [118, 120]}
