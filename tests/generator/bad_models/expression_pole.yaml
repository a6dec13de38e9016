# bad model: log(0) of an exact zero (GiNaC throws at the pole, and leaks, unless it is caught before)
model: bad
parameters:
  g: {value: 9.81, doc: gravity}
  m: {value: 1.0, doc: bob mass}
  l: {value: 0.5, doc: rod length}
  z: {value: 0, baked: true}
coordinates:
  - q1: swing angle
frames:
  - {name: link, parent: world, theta: q1, a: l + log(z)}
bodies:
  - {name: bob, frame: link, mass: m}
contacts:
  - {name: tip, frame: link}
