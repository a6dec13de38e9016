# bad model: a division by an exact zero in a value (GiNaC throws, and leaks, unless it is caught before)
model: bad
parameters:
  g: {value: 9.81, doc: gravity}
  m: {value: 1.0, doc: bob mass}
  l: {value: 1/(0.1 + 0.2 - 0.3), doc: rod length}
coordinates:
  - q1: swing angle
frames:
  - {name: link, parent: world, theta: q1, a: l}
bodies:
  - {name: bob, frame: link, mass: m}
contacts:
  - {name: tip, frame: link}
