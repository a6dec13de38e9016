# bad model: a leg mounted on a frame that a coordinate moves
model: bad
parameters:
  g: {value: 9.81, doc: gravity}
  r: {value: 0.1, doc: mount radius}
  l: {value: 0.5, doc: link length}
  m: {value: 1.0, doc: link mass}
coordinates:
  - q1: yaw
  - q2: pitch
frames:
  - {name: mount, parent: world, theta: q1, a: r}
  - {name: hip, parent: mount, theta: 0, alpha: -pi/2}
  - {name: link, parent: hip, theta: q2, a: l}
bodies:
  - {name: rod, frame: link, mass: m, com: [-l/2, 0, 0]}
contacts:
  - {name: foot, frame: link}
legs:
  - {name: A, contact: foot, mount: mount}
