# concave-trap: a U-shaped polygon (outer x = 200..320, y = 120..280) whose pocket (x = 200..290,
# y = 160..240) opens to the left, away from the goal. The pair starts inside the pocket facing the
# goal, which lies straight behind the U's closed back: greedy motion toward the goal gets stuck
# against the back wall; the pair has to leave through the opening and go around.
name: concave-trap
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
  - type: polygon
    points: [[200, 120], [320, 120], [320, 280], [200, 280], [200, 240], [290, 240], [290, 160], [200, 160]]
pairs:
  - name: pair1
    start: {i: [250, 200], j: [270, 200]}
    goal:  {i: [470, 200], j: [490, 200]}
