# bad model: principal moments (0.01, 0.01, 0.03) turned 45 degrees about x: the diagonal (0.01, 0.02, 0.02) alone looks fine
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
  - {name: bob, frame: link, mass: m, inertia: [[0.01, 0, 0], [0, 0.02, 0.01], [0, 0.01, 0.02]]}
contacts:
  - {name: tip, frame: link}
