# tripod15_rt: tripod15 with its masses and link lengths as runtime parameters
# (M, m1, m2, m3, d1, d2, d3), for parameter studies such as the three-leg-stance
# torques at M = 0.5, with massless legs or on the prototype's 0.2 m links (tripodyn torques three-leg, docs/three-leg-stance.md). Same
# robot, same rows as models/tripod15.yaml (tests compare the two); tripod15
# keeps every parameter baked for speed. A variant: generated into the build
# tree (generated/CMakeLists.txt), not committed, not in `tripodyn list`.
# q1..q3: platform centre position in the world; q4..q6: Z-Y-X Euler angles,
# platform orientation R = Rz(q4) Ry(q5) Rx(q6); then three legs, each the
# rows of leg3 with row 0's theta replaced by the leg's placement angle.
model: tripod15_rt
description: tripod15 with runtime masses M, m1, m2, m3 and lengths d1, d2, d3 (parameter studies)

# r, t and gravity baked as in tripod15; the masses and link lengths are runtime fields of Params.
parameters:
  g:  {value: 9.81, baked: true, doc: gravity}
  r:  {value: 0.12, baked: true, doc: "platform radius: hip-yaw axis to platform centre"}
  d1: {value: 0.1,  doc: hip link length}
  d2: {value: 0.4,  doc: thigh length}
  d3: {value: 0.4,  doc: shank length}
  M:  {value: 1.0,  doc: platform mass}
  m1: {value: 0.1,  doc: hip link mass}
  m2: {value: 0.5,  doc: thigh mass}
  m3: {value: 0.5,  doc: shank mass}
  t:  {value: 0.02, baked: true, doc: link and platform thickness}

derived:
  IP_normal: M*r^2/2             # disc about its normal
  IP_plane: M*(3*r^2 + t^2)/12   # disc about an in-plane axis
  I1_axial: m1*t^2/6
  I1_cross: m1*(d1^2 + t^2)/12
  I2_axial: m2*t^2/6
  I2_cross: m2*(d2^2 + t^2)/12
  I3_axial: m3*t^2/6
  I3_cross: m3*(d3^2 + t^2)/12

coordinates:
  - q1: platform x
  - q2: platform y
  - q3: platform z
  - q4: platform yaw (about z)
  - q5: platform pitch (about y)
  - q6: platform roll (about x)
  - q7: leg A hip yaw
  - q8: leg A hip pitch
  - q9: leg A knee
  - q10: leg B hip yaw
  - q11: leg B hip pitch
  - q12: leg B knee
  - q13: leg C hip yaw
  - q14: leg C hip pitch
  - q15: leg C knee

gravity: [0, 0, -g]

frames:
  - {name: platform, parent: world, floating: [q1, q2, q3, q4, q5, q6]}
  # leg A, placed at 2 pi / 3
  - {name: A_mount, parent: platform, theta: 2*pi/3, a: r}
  - {name: A_hip,   parent: A_mount,  theta: q7, a: d1, alpha: -pi/2}
  - {name: A_thigh, parent: A_hip,    theta: q8, a: d2}
  - {name: A_shank, parent: A_thigh,  theta: q9, a: d3}
  # leg B, placed at -2 pi / 3
  - {name: B_mount, parent: platform, theta: -2*pi/3, a: r}
  - {name: B_hip,   parent: B_mount,  theta: q10, a: d1, alpha: -pi/2}
  - {name: B_thigh, parent: B_hip,    theta: q11, a: d2}
  - {name: B_shank, parent: B_thigh,  theta: q12, a: d3}
  # leg C, placed at 0
  - {name: C_mount, parent: platform, theta: 0, a: r}
  - {name: C_hip,   parent: C_mount,  theta: q13, a: d1, alpha: -pi/2}
  - {name: C_thigh, parent: C_hip,    theta: q14, a: d2}
  - {name: C_shank, parent: C_thigh,  theta: q15, a: d3}

bodies:
  - {name: platform, frame: platform, mass: M, inertia: {diag: [IP_plane, IP_plane, IP_normal]}}
  - {name: A_hip_link, frame: A_hip,   mass: m1, com: [-d1/2, 0, 0], inertia: {diag: [I1_axial, I1_cross, I1_cross]}}
  - {name: A_thigh,    frame: A_thigh, mass: m2, com: [-d2/2, 0, 0], inertia: {diag: [I2_axial, I2_cross, I2_cross]}}
  - {name: A_shank,    frame: A_shank, mass: m3, com: [-d3/2, 0, 0], inertia: {diag: [I3_axial, I3_cross, I3_cross]}}
  - {name: B_hip_link, frame: B_hip,   mass: m1, com: [-d1/2, 0, 0], inertia: {diag: [I1_axial, I1_cross, I1_cross]}}
  - {name: B_thigh,    frame: B_thigh, mass: m2, com: [-d2/2, 0, 0], inertia: {diag: [I2_axial, I2_cross, I2_cross]}}
  - {name: B_shank,    frame: B_shank, mass: m3, com: [-d3/2, 0, 0], inertia: {diag: [I3_axial, I3_cross, I3_cross]}}
  - {name: C_hip_link, frame: C_hip,   mass: m1, com: [-d1/2, 0, 0], inertia: {diag: [I1_axial, I1_cross, I1_cross]}}
  - {name: C_thigh,    frame: C_thigh, mass: m2, com: [-d2/2, 0, 0], inertia: {diag: [I2_axial, I2_cross, I2_cross]}}
  - {name: C_shank,    frame: C_shank, mass: m3, com: [-d3/2, 0, 0], inertia: {diag: [I3_axial, I3_cross, I3_cross]}}

contacts:
  - {name: foot_A, frame: A_shank}
  - {name: foot_B, frame: B_shank}
  - {name: foot_C, frame: C_shank}

# The legs, as the analyses address them (the generated header's `legs`):
# leg C is the back leg of the thesis' motions (§3.2).
legs:
  - {name: A, contact: foot_A, mount: A_mount}
  - {name: B, contact: foot_B, mount: B_mount}
  - {name: C, contact: foot_C, mount: C_mount}
