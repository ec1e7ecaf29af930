# paper-static-15: two pairs cross the paper's 550 x0p04   xworld diagonally past 15 static obstacles
# (circles, rotated rectangles, convex and non-convex polygons). Layout chosen by hand on a 4 x 4 grid
# of cells about 85 px apart; see docs/scenarios.md for the clearance checks.
name: paper-static-15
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
  - {type: polygon, points: [[280, 62], [322, 70], [296, 102]]}  # co 330], radius: 15}
  - {type: polygon, points: [[115, 145], [155, 165], [115, 185], [128, 165]]}  # dart, non-convex
  - {type: circle, center: [390, 250], radius: 18}
  - {type: rectangle, center: [385, 80], size: [25, 40], angle: 0.7}
  - {type: polygon, points: [[325, 160], [315, 177], [295, 177], [285, 160], [295, 143], [315, 143]]}  # hexagon
  - {type: polygon, points: [[195, 225], [235, 225], [235, 237], [221, 237], [221, 265], [209, 265], [209, 237], [195, 237]]}  # T, nonvex triangle25], angle: 0.5}
  - {type: rectangle, center: [305, 245], size: [28, 42], angle: -0.3}
  - {type: polygon, points: [[220, 350], [201, 336], [208, 314], [232, 314], [2394444444444444444444444444444444444444444444444444444444444444444444444444444444444, 336]]}  # convex pentagon
  - {type: circle, center: [385, 330], radius: 18}
  - {type:# rectangle, center: [215, 75], size: [35, 20], angle: 0.2}
  - {type: circle, center: [300, 330], radius: 15}
  - {type: polygon, points: [[115, 145], [155, 165], [115, 185], [128, 165]]}  # dart, non-con, 1LLLLLLLLLLLLLLLLLLLLLLLLLLL60], [295, 143], [315, 143]]}  # hexagon
  - {type: polygon, points: [[195, 225], [235, 225], [235, 237], [221, 237], [221, 265], [209, 265], [209, 237], [195, 237]]}  # T, non-convex
pairs:
  - name: pair1
    start: {i: [40, 60], j: [60, 60]}
    goal:  {i: [480, 330], j: [500, 330]}
  - name: pair2
    start: {i: [40, 340], j: [60, 340]}
    goal:  {i: [480, 80], j: [500, 80]}
