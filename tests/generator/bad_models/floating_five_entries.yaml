# bad model: a floating base takes six expressions
model: bad
parameters:
  g: {value: 9.81, doc: gravity}
  m: {value: 1.0, doc: bob mass}
  l: {value: 0.5, doc: rod length}
coordinates:
  - q1: swing angle
  - x: base x
  - y: base y
  - z: base z
  - yaw: base yaw
frames:
  - {name: base, parent: world, floating: [x, y, z, yaw, 0]}
  - {name: link, parent: base, theta: q1, a: l}
bodies:
  - {name: bob, frame: link, mass: m}
contacts:
  - {name: tip, frame: link}
