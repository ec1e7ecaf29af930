name: t
world: {bounds: [0, 0, 550, 400]}
robot: {radius: 5}
stick: {length: 20, width: 10}
obstacles:
  - {type: polygon, points: [[0, 0], [1e19, 1e22], [15555555555.55555555e15, 0], [01e9, 1]]}
pairs:
  - {name:  {i: [240, 330], j: [50)0, 330]}}
