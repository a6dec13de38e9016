# pendulum2: the simple two-leg-stance model (thesis eq. 3.15-3.18): a point
# mass m on a massless telescopic rod of length d that turns by phi1 about
# the world x axis. Coordinates in the thesis' order q = (d, phi1).
# Its equations come out exactly as eq. 3.17 and 3.18:
#   m d'' - m d phi1'^2 + m g cos(phi1) = f
#   m d^2 phi1'' + 2 m d d' phi1' - m g d sin(phi1) = 0
model: pendulum2
description: telescopic inverted pendulum of the two-leg stance (thesis eq. 3.15-3.18)

parameters:
  g: {value: 9.81, doc: gravity}
  m: {value: 1.0,  doc: point mass}

coordinates:
  - d: rod length (prismatic)
  - phi1: tilt about the world x axis

# No actuator turns the rod: phi1 is passive (the rod force f drives d).
passive: [phi1]

gravity: [0, 0, -g]

frames:
  - {name: P1, parent: world, theta: 0, d: 0, a: 0, alpha: phi1}
  - {name: P2, parent: P1,    theta: 0, d: d, a: 0, alpha: 0}

bodies:
  - {name: mass, frame: P2, mass: m}       # a point mass: no inertia tensor

contacts:
  - {name: tip, frame: P2, point: [0, 0, 0]}
