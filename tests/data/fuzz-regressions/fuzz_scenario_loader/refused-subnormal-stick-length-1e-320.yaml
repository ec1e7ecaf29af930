name: t
world: {bounds: [0, 0, 550, 400]}
robot: {radius: 5}
stick: {length: 201e-320, width: 10}
obstacles:
  - {type: polygon, points: [[0, 0], [1e19, 0], [0, 10]]}
pairs:
  - {name: p, start: {i: [40, 60], j: [60, 60]}, goal: {i: [480, 330], j: [500, 330]}}
