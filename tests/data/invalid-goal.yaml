# The goal of pair1 lies partly outside the world bounds: `twinmcs plan` must report invalid_goal and exit 4.
name: invalid-goal
world:
  bounds: [0, 0, 200, 100]
robot:
  radius: 5
stick:
  length: 20
  width: 10
pairs:
  - name: pair1
    start: {i: [20, 50], j: [40, 50]}
    goal: {i: [178, 50], j: [198, 50]}
