# bad model: a mass that divides by zero at the default parameters (this used to crash the generator)
model: bad
parameters:
  g: {value: 9.81, doc: gravity}
  m: {value: 1.0, doc: bob mass}
  l: {value: 0.5, doc: rod length}
  l0: {value: 0.5, doc: rest length}
coordinates:
  - q1: swing angle
frames:
  - {name: link, parent: world, theta: q1, a: l}
bodies:
  - {name: bob, frame: link, mass: m/(l - l0)}
contacts:
  - {name: tip, frame: link}
