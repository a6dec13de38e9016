# A passive coordinate must be one of the model's coordinates, each named once.
model: passive
parameters: {g: 9.81}
coordinates: [q1, q2]
frames:
  - {name: L1, parent: world, theta: q1, a: 0.5}
  - {name: L2, parent: L1, theta: q2, a: 0.5}
bodies:
  - {name: link, frame: L2, mass: 1.0, com: [-0.25, 0, 0]}
passive: [q2, phi9, q2]
