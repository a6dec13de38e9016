# bad model: an exact power whose exponent is small but whose value has millions of digits
model: bad
parameters:
  g: {value: 9.81, doc: gravity}
  m: {value: 1.0, doc: bob mass}
  l: {value: (10^300)^400, doc: rod length}
coordinates:
  - q1: swing angle
frames:
  - {name: link, parent: world, theta: q1, a: l}
bodies:
  - {name: bob, frame: link, mass: m}
contacts:
  - {name: tip, frame: link}
