# narrow-gap: a wall 20 px thick across the world at x = 265..285 with one gap, y = 189..211 (22 px).
# The pair (two 5 px discs 20 px apart, stick 10 px wide: 30 px long, 10 px wide) starts and ends with
# its stick vertical, which does not fit through the gap; it must turn its stick horizontal and pass
# end-first (6 px of clearance on either side), then turn back.
name: narrow-gap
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
obstacles:
  - {type: rectangle, center: [275, 94.5], size: [20, 189]}    # lower wall, y = 0..189
  - {type: rectangle, center: [275, 305.5], size: [20, 189]}   # upper wall, y = 211..400
pairs:
  - name: pair1
    start: {i: [100, 190], j: [100, 210]}
    goal:  {i: [450, 190], j: [450, 210]}
