# slider1_contact: one prismatic coordinate with one contact point and no
# runtime parameter (the smallest model with a contact).
model: slider1_contact
description: one-coordinate slider with a contact point, no runtime parameters

coordinates:
  - s: height

gravity: [0, 0, -9.81]

frames:
  - {name: carriage, parent: world, steps: [{tz: s}]}

bodies:
  - {name: block, frame: carriage, mass: 3}

contacts:
  - {name: pad, frame: carriage, point: [0, 0, -0.1]}
