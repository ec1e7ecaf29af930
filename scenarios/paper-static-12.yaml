# paper-static-12: two pairs cross the paper's 550 x 400 px world diagonally past 12 static obstacles
# (circles, rotated rectangles, convex and non-convex polygons). Layout chosen by hand on a 4 x 4 grid
# of cells about 85 px apart; see docs/scenarios.md for the clearance checks.
name: paper-static-12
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
  - {type: circle, center: [130, 80], radius: 18}
  - {type: polygon, points: [[280, 62], [322, 70], [296, 102]]}  # convex triangle
  - {type: circle, center: [220, 160], radius: 22}
  - {type: polygon, points: [[370, 145], [410, 145], [410, 158], [385, 158], [385, 187], [370, 187]]}  # L, non-convex
  - {type: rectangle, center: [130, 250], size: [40, 25], angle: 0.5}
  - {type: rectangle, center: [305, 245], size: [28, 42], angle: -0.3}
  - {type: polygon, points: [[220, 350], [201, 336], [208, 314], [232, 314], [239, 336]]}  # convex pentagon
  - {type: circle, center: [385, 330], radius: 18}
  - {type: rectangle, center: [215, 75], size: [35, 20], angle: 0.2}
  - {type: circle, center: [300, 330], radius: 15}
  - {type: polygon, points: [[115, 145], [155, 165], [115, 185], [128, 165]]}  # dart, non-convex
  - {type: circle, center: [390, 250], radius: 18}
pairs:
  - name: pair1
    start: {i: [40, 60], j: [60, 60]}
    goal:  {i: [480, 330], j: [500, 330]}
  - name: pair2
    start: {i: [40, 340], j: [60, 340]}
    goal:  {i: [480, 80], j: [500, 80]}
