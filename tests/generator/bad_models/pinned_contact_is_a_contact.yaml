# A pinned contact must be a foot the model has no coordinates for, not one of its contacts.
model: pinned
parameters: {g: 9.81}
coordinates: [q1]
frames:
  - {name: L1, parent: world, theta: q1, a: 0.5}
bodies:
  - {name: link, frame: L1, mass: 1.0, com: [-0.25, 0, 0]}
contacts:
  - {name: tip, frame: L1}
pinned_contacts: [base_foot, tip]
