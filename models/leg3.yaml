# leg3: one 3-DOF insect leg on a fixed platform (thesis §3.1.3, Table 3.1).
# The platform frame is the world: z up. The leg's hip-yaw axis stands at
# distance r from the platform centre, along the platform x axis.
model: leg3
description: one 3-DOF insect leg on a fixed platform (thesis 3.1.3, Table 3.1)

parameters:              # SI units; runtime = a field of the generated Params struct
  g:  {value: 9.81, doc: gravity}
  r:  {value: 0.12, doc: "platform radius: hip-yaw axis to platform centre"}
  d1: {value: 0.1,  doc: hip link length}
  d2: {value: 0.4,  doc: thigh length}
  d3: {value: 0.4,  doc: shank length}
  m1: {value: 0.1,  doc: hip link mass}
  m2: {value: 0.5,  doc: thigh mass}
  m3: {value: 0.5,  doc: shank mass}
  t:  {value: 0.02, doc: link thickness (square section t x t)}

derived:                 # slender links: m t^2/6 about the long axis, m (L^2 + t^2)/12 across
  I1_axial: m1*t^2/6
  I1_cross: m1*(d1^2 + t^2)/12
  I2_axial: m2*t^2/6
  I2_cross: m2*(d2^2 + t^2)/12
  I3_axial: m3*t^2/6
  I3_cross: m3*(d3^2 + t^2)/12

coordinates:
  - q1: hip yaw
  - q2: hip pitch
  - q3: knee

gravity: [0, 0, -g]

frames:                  # standard D-H rows: A = Rz(theta) Tz(d) Tx(a) Rx(alpha)
  - {name: hip_mount, parent: world,     theta: 0,  d: 0, a: r,  alpha: 0}
  - {name: hip,       parent: hip_mount, theta: q1, d: 0, a: d1, alpha: -pi/2}
  - {name: thigh,     parent: hip,       theta: q2, d: 0, a: d2, alpha: 0}
  - {name: shank,     parent: thigh,     theta: q3, d: 0, a: d3, alpha: 0}

bodies:                  # each link lies along its frame's x axis, centre of mass mid-link
  - {name: hip_link, frame: hip,   mass: m1, com: [-d1/2, 0, 0], inertia: {diag: [I1_axial, I1_cross, I1_cross]}}
  - {name: thigh,    frame: thigh, mass: m2, com: [-d2/2, 0, 0], inertia: {diag: [I2_axial, I2_cross, I2_cross]}}
  - {name: shank,    frame: shank, mass: m3, com: [-d3/2, 0, 0], inertia: {diag: [I3_axial, I3_cross, I3_cross]}}

contacts:
  - {name: foot, frame: shank, point: [0, 0, 0]}

legs:                    # the generated header's `legs`: the leg's coordinates and mount
  - {name: leg, contact: foot, mount: hip_mount}
