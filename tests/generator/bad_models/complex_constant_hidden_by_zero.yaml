# bad model: a complex constant times a parameter that is 0 at its default (fine at the defaults, complex anywhere else)
model: bad
parameters:
  g: {value: 9.81, doc: gravity}
  m: {value: 1.0, doc: bob mass}
  l: {value: 0, doc: rod length}
coordinates:
  - q1: swing angle
frames:
  - {name: link, parent: world, theta: q1, a: 1 + l*log(-1)}
bodies:
  - {name: bob, frame: link, mass: m}
contacts:
  - {name: tip, frame: link}
