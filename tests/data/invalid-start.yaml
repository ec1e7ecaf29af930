# The start of pair1 overlaps the circle: `twinmcs plan` must report invalid_start and exit 4.
# fuzz/corpus/plans/invalid-start.rrt.json is its plan (test_io_fuzz_regressions checks that plan's claim).
name: invalid-start
world:
  bounds: [0, 0, 200, 100]
robot:
  radius: 5
stick:
  length: 20
  width: 10
obstacles:
  - {type: circle, center: [30, 50], radius: 8}
pairs:
  - name: pair1
    start: {i: [20, 50], j: [40, 50]}
    goal: {i: [160, 50], j: [180, 50]}
