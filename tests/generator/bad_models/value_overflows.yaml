# bad model: a product that overflows double precision (would be emitted as inf)
model: bad
parameters:
  g: {value: 9.81, doc: gravity}
  m: {value: 1.0, doc: bob mass}
  l: {value: 1e300*1e300, doc: rod length}
coordinates:
  - q1: swing angle
frames:
  - {name: link, parent: world, theta: q1, a: l}
bodies:
  - {name: bob, frame: link, mass: m}
contacts:
  - {name: tip, frame: link}
