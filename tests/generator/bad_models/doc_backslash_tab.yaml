# bad model: a doc ending in a backslash and a tab (the backslash would continue the comment onto the next line of code)
model: bad
parameters:
  g: {value: 9.81, doc: gravity}
  m: {value: 1.0, doc: bob mass}
  l: {value: 0.5, doc: rod length}
  k: {value: 1, doc: "spring \\\t"}
coordinates:
  - q1: swing angle
frames:
  - {name: link, parent: world, theta: q1, a: l}
bodies:
  - {name: bob, frame: link, mass: m}
contacts:
  - {name: tip, frame: link}
