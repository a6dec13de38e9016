# arm2_free: a planar two-link arm on a fixed base with runtime parameters and
# no contact point (a URDF arm imports like this).
model: arm2_free
description: two-link arm, fixed base, no contacts

parameters:
  g: {value: 9.81, doc: gravity}
  l1: {value: 0.5, doc: upper link length}
  m1: {value: 1.5, doc: upper link mass}
  m2: {value: 0.8, doc: lower link mass}

coordinates:
  - q1: shoulder
  - q2: elbow

frames:
  - {name: upper, parent: world, steps: [{ry: q1}]}
  - {name: lower, parent: upper, steps: [{tz: -l1}, {ry: q2}]}

bodies:
  - {name: upper, frame: upper, mass: m1, com: [0, 0, -l1/2], inertia: {diag: [0.03, 0.03, 0.002]}}
  - {name: lower, frame: lower, mass: m2, com: [0, 0, -0.2], inertia: {diag: [0.01, 0.01, 0.001]}}
