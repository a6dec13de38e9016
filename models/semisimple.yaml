# semisimple: two-leg stance with knee masses (thesis 3.1.4, 3.2.5,
# Fig. 3.8-3.9). Feet A and B are pinned; the stance legs are locked at
# (0, theta_s2, theta_s3); the whole robot turns about the line through the
# two feet by the passive tilt phi0. Legs are massless except a point mass
# mk at each knee; the platform is a disc of mass M. World: origin midway
# between feet A and B, x from foot B to foot A, z up. Feet A and B land at
# world (+-rho sqrt(3)/2, 0, 0) for every phi0.
model: semisimple
description: two-leg stance, knee point masses, passive tilt phi0 about the A-B foot line

parameters:
  g:  {value: 9.81, doc: gravity}
  r:  {value: 0.12, doc: "platform radius: hip-yaw axis to platform centre"}
  d1: {value: 0.1,  doc: hip link length}
  d2: {value: 0.4,  doc: thigh length}
  d3: {value: 0.4,  doc: shank length}
  M:  {value: 1.0,  doc: platform mass}
  mk: {value: 0.5,  doc: knee point mass}
  t:  {value: 0.02, doc: platform thickness}
  theta_s2: {value: pi/6, doc: stance legs' locked hip pitch}
  theta_s3: {value: pi/3, doc: stance legs' locked knee}
  theta_c3: {value: pi/3, doc: "leg C's locked knee (default theta_s3)"}

derived:
  h: d2*sin(theta_s2) + d3*sin(theta_s2 + theta_s3)          # platform height
  rho: r + d1 + d2*cos(theta_s2) + d3*cos(theta_s2 + theta_s3)  # reach of a stance foot
  IP_normal: M*r^2/2
  IP_plane: M*(3*r^2 + t^2)/12

coordinates:
  - phi0: passive tilt about the world x axis (the A-B foot line)
  - theta1c: leg C hip yaw
  - theta2c: leg C hip pitch

# The tilt about the A-B foot line has no actuator; leg C's hip joints do.
passive: [phi0]
# Leg C in the stance legs' posture: where the analyses freeze it by default.
posture: {theta1c: 0, theta2c: theta_s2}

gravity: [0, 0, -g]

frames:
  - {name: S1, parent: world, alpha: phi0}
  - {name: P,  parent: S1, theta: -pi/2, d: h, a: rho/2}
  # stance leg A (placement 2 pi / 3), locked at (0, theta_s2, theta_s3)
  - {name: A_mount, parent: P,       theta: 2*pi/3, a: r}
  - {name: A_hip,   parent: A_mount, theta: 0, a: d1, alpha: -pi/2}
  - {name: A_thigh, parent: A_hip,   theta: theta_s2, a: d2}
  - {name: A_shank, parent: A_thigh, theta: theta_s3, a: d3}
  # stance leg B (placement -2 pi / 3)
  - {name: B_mount, parent: P,       theta: -2*pi/3, a: r}
  - {name: B_hip,   parent: B_mount, theta: 0, a: d1, alpha: -pi/2}
  - {name: B_thigh, parent: B_hip,   theta: theta_s2, a: d2}
  - {name: B_shank, parent: B_thigh, theta: theta_s3, a: d3}
  # swing leg C (placement 0): hip yaw and pitch free, knee locked at theta_c3
  - {name: C_mount, parent: P,       theta: 0, a: r}
  - {name: C_hip,   parent: C_mount, theta: theta1c, a: d1, alpha: -pi/2}
  - {name: C_thigh, parent: C_hip,   theta: theta2c, a: d2}
  - {name: C_shank, parent: C_thigh, theta: theta_c3, a: d3}

bodies:
  - {name: platform, frame: P, mass: M, inertia: {diag: [IP_plane, IP_plane, IP_normal]}}
  - {name: A_knee, frame: A_thigh, mass: mk}
  - {name: B_knee, frame: B_thigh, mass: mk}
  - {name: C_knee, frame: C_thigh, mass: mk}

contacts:
  - {name: foot_C, frame: C_shank}
  - {name: foot_A, frame: A_shank}
  - {name: foot_B, frame: B_shank}
