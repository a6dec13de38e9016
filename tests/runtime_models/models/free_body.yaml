# free_body: a single rigid body with a floating base and no contact point.
model: free_body
description: one floating rigid body, no contacts

parameters:
  g: {value: 9.81, doc: gravity}
  m: {value: 4, doc: mass}

coordinates: [x, y, z, yaw, pitch, roll]

frames:
  - {name: body, parent: world, floating: [x, y, z, yaw, pitch, roll]}

bodies:
  - {name: body, frame: body, mass: m, com: [0.05, -0.02, 0.01], inertia: [[0.2, 0.01, 0], [0.01, 0.3, 0.02], [0, 0.02, 0.4]]}
