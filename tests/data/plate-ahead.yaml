# Two pairs; a thin plate just ahead of pair1, between its robots: a full step east lands clear of it, but the
# stick's sweep crosses it. tests/planners/test_twin_mcs.cpp uses it
# (with obstacle_weight = 0, so that the fitness does not keep the pair away from the plate).
name: plate-ahead
world:
  bounds: [0, 0, 400, 400]
robot:
  radius: 5
  max_speed: 20
stick:
  length: 20
  width: 10
  tolerance: 0.5
goal_tolerance: 2
obstacles:
  - {type: rectangle, center: [106, 110], size: [2, 12]}
pairs:
  - name: pair1
    start: {i: [95, 100], j: [95, 120]}
    goal:  {i: [300, 100], j: [300, 120]}
  - name: pair2
    start: {i: [95, 300], j: [95, 320]}
    goal:  {i: [300, 300], j: [300, 320]}
