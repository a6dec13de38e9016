# bad model: the tensor given as three rows differs across the diagonal
model: bad
parameters:
  g: {value: 9.81, doc: gravity}
  m: {value: 1.0, doc: bob mass}
  l: {value: 0.5, doc: rod length}
coordinates:
  - q1: swing angle
frames:
  - {name: link, parent: world, theta: q1, a: l}
bodies:
  - name: bob
    frame: link
    mass: m
    inertia:
      - [0.02, 0.001, 0]
      - [0.002, 0.02, 0]
      - [0, 0, 0.02]
contacts:
  - {name: tip, frame: link}
