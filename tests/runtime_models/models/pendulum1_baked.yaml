# pendulum1_baked: one revolute coordinate, every parameter baked (no runtime
# parameter at all) and no contact point.
model: pendulum1_baked
description: one-coordinate pendulum, no runtime parameters, no contacts

parameters:
  g: {value: 9.81, baked: true}
  l: {value: 0.7, baked: true}
  m: {value: 2, baked: true}

coordinates:
  - phi: swing angle

frames:
  - {name: rod, parent: world, steps: [{rx: phi}]}

bodies:
  - {name: bob, frame: rod, mass: m, com: [0, 0, -l], inertia: {diag: [0.01, 0.01, 0.005]}}
