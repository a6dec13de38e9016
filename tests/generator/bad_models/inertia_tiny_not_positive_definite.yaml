# bad model: a tiny inertia that is not positive definite (scaled, not a determinant that underflows)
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
  - {name: bob, frame: link, mass: m, inertia: [[1e-200, 2e-200, 0], [2e-200, 1e-200, 0], [0, 0, 1e-200]]}
contacts:
  - {name: tip, frame: link}
