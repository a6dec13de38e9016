# bad model: a parameter named I: GiNaC's reader would take it for the imaginary unit
model: bad
parameters:
  g: {value: 9.81, doc: gravity}
  m: {value: 1.0, doc: bob mass}
  l: {value: 0.5, doc: rod length}
  I: {value: 0.001, doc: bob inertia}
coordinates:
  - q1: swing angle
frames:
  - {name: link, parent: world, theta: q1, a: l}
bodies:
  - {name: bob, frame: link, mass: m, inertia: {diag: [I, I, I]}}
contacts:
  - {name: tip, frame: link}
