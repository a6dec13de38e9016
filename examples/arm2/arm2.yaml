model: arm2
parameters:
  g:  {value: 9.81}
  l1: {value: 0.5}
  m1: {value: 1.0, baked: true}     # baked: folded into the code as a constant
coordinates: [q1, q2]
frames:                              # D-H rows: A = Rz(theta) Tz(d) Tx(a) Rx(alpha)
  - {name: L1, parent: world, theta: q1, a: l1, alpha: pi/2}
  - {name: L2, parent: L1,    theta: q2, a: 0.4}
bodies:
  - {name: link1, frame: L1, mass: m1, com: [-l1/2, 0, 0], inertia: {diag: [0.001, 0.02, 0.02]}}
  - {name: link2, frame: L2, mass: 0.8, com: [-0.2, 0, 0], inertia: {diag: [0.001, 0.01, 0.01]}}
contacts:
  - {name: tip, frame: L2}
