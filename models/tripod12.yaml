# tripod12: the tripod rooted at stance foot A (thesis Table 3.2), foot A
# pinned at the world origin. The links of leg A are walked from the foot
# up; every joint turns about its frame's x axis (alpha), links lie along z,
# a = 0 in every row, s = sqrt(3) r is the hip-to-hip distance.
# q6 (leg A hip yaw) turns the platform and both other hips: it appears in
# the three sibling rows R4, B1, C1 (one joint, split by the branches).
model: tripod12
description: tripod rooted at stance foot A, 12 coordinates (thesis Table 3.2)

# Every parameter is baked (folded into the generated code as a constant): the
# fastest code. Delete "baked: true" to make one a runtime field of Params.
parameters:
  g:  {value: 9.81, baked: true, doc: gravity}
  r:  {value: 0.12, baked: true, doc: "platform radius: hip-yaw axis to platform centre"}
  d1: {value: 0.1, baked: true,  doc: hip link length}
  d2: {value: 0.4, baked: true,  doc: thigh length}
  d3: {value: 0.4, baked: true,  doc: shank length}
  M:  {value: 1.0, baked: true,  doc: platform mass}
  m1: {value: 0.1, baked: true,  doc: hip link mass}
  m2: {value: 0.5, baked: true,  doc: thigh mass}
  m3: {value: 0.5, baked: true,  doc: shank mass}
  t:  {value: 0.02, baked: true, doc: link and platform thickness}

derived:
  s: sqrt(3)*r                   # hip-to-hip distance
  IP_normal: M*r^2/2
  IP_plane: M*(3*r^2 + t^2)/12
  I1_axial: m1*t^2/6
  I1_cross: m1*(d1^2 + t^2)/12
  I2_axial: m2*t^2/6
  I2_cross: m2*(d2^2 + t^2)/12
  I3_axial: m3*t^2/6
  I3_cross: m3*(d3^2 + t^2)/12

coordinates:
  - q1: foot A yaw
  - q2: foot A tilt
  - q3: foot A twist (shank A about its own axis)
  - q4: leg A knee
  - q5: leg A hip pitch
  - q6: leg A hip yaw
  - q7: leg B hip yaw
  - q8: leg B hip pitch
  - q9: leg B knee
  - q10: leg C hip yaw
  - q11: leg C hip pitch
  - q12: leg C knee

# Foot A on the ground: its yaw, tilt and twist have no actuator.
passive: [q1, q2, q3]

gravity: [0, 0, -g]

frames:
  - {name: R1,  parent: world, theta: q1, alpha: q2}
  - {name: R1t, parent: R1,    theta: q3}
  - {name: R2,  parent: R1t,   d: d3, alpha: q4}
  - {name: R3,  parent: R2,    d: d2, alpha: q5}
  - {name: R4,  parent: R3,    theta: pi/2, d: d1, alpha: q6}
  - {name: B1,  parent: R3,    theta: pi/2, d: d1, alpha: q6 - pi/6}
  - {name: B2,  parent: B1,    d: s,  alpha: q7 - pi/6}
  - {name: B3,  parent: B2,    theta: -pi/2, d: d1, alpha: q8}
  - {name: B4,  parent: B3,    d: d2, alpha: q9}
  - {name: C1,  parent: R3,    theta: pi/2, d: d1, alpha: q6 + pi/6}
  - {name: C2,  parent: C1,    d: s,  alpha: q10 + pi/6}
  - {name: C3,  parent: C2,    theta: -pi/2, d: d1, alpha: q11}
  - {name: C4,  parent: C3,    d: d2, alpha: q12}

bodies:   # links along z: diag(m (L^2+t^2)/12, m (L^2+t^2)/12, m t^2/6); platform normal along R4's x
  - {name: A_shank,    frame: R1t, mass: m3, com: [0, 0, d3/2], inertia: {diag: [I3_cross, I3_cross, I3_axial]}}
  - {name: A_thigh,    frame: R2,  mass: m2, com: [0, 0, d2/2], inertia: {diag: [I2_cross, I2_cross, I2_axial]}}
  - {name: A_hip_link, frame: R3,  mass: m1, com: [0, 0, d1/2], inertia: {diag: [I1_cross, I1_cross, I1_axial]}}
  - {name: platform,   frame: R4,  mass: M,  com: [0, 0, r],    inertia: {diag: [IP_normal, IP_plane, IP_plane]}}
  - {name: B_hip_link, frame: B2,  mass: m1, com: [0, 0, d1/2], inertia: {diag: [I1_cross, I1_cross, I1_axial]}}
  - {name: B_thigh,    frame: B3,  mass: m2, com: [0, 0, d2/2], inertia: {diag: [I2_cross, I2_cross, I2_axial]}}
  - {name: B_shank,    frame: B4,  mass: m3, com: [0, 0, d3/2], inertia: {diag: [I3_cross, I3_cross, I3_axial]}}
  - {name: C_hip_link, frame: C2,  mass: m1, com: [0, 0, d1/2], inertia: {diag: [I1_cross, I1_cross, I1_axial]}}
  - {name: C_thigh,    frame: C3,  mass: m2, com: [0, 0, d2/2], inertia: {diag: [I2_cross, I2_cross, I2_axial]}}
  - {name: C_shank,    frame: C4,  mass: m3, com: [0, 0, d3/2], inertia: {diag: [I3_cross, I3_cross, I3_axial]}}

contacts:
  - {name: foot_B, frame: B4, point: [0, 0, d3]}
  - {name: foot_C, frame: C4, point: [0, 0, d3]}

pinned_contacts: [foot_A]   # the root: foot A is the world origin, always on the ground
