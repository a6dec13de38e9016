# bad model: a derived parameter that divides by zero at the default parameters (the generated code would hold NaN)
model: bad
parameters:
  g: {value: 9.81, doc: gravity}
  m: {value: 1.0, doc: bob mass}
  l: {value: 0.5, doc: rod length}
  l0: {value: 0.5, doc: rest length}
derived:
  k: m/(l - l0)
coordinates:
  - q1: swing angle
frames:
  - {name: link, parent: world, theta: q1, a: l}
bodies:
  - {name: bob, frame: link, mass: m, com: [k, 0, 0]}
contacts:
  - {name: tip, frame: link}
