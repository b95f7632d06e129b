# A walk commanded by velocities (the paper's sudden start and stop; turn-walk.yaml turns): from standing, 0.1 m/s forward from t = 0, a stop command at 2.1 s, then at rest.
name: velocity-walk
description: from standing, velocity commands 0.1 m/s forward, then a stop at 2.1 s
initial:
  right_foot: [0.0, -0.047, 0.0]
  left_foot:  [0.0,  0.047, 0.0]
  com:        [0.0,  0.0,   0.29]
weights:
  x: [16, 0.1, 2, 18]
  y: [20, 0.12, 1, 20]
defaults: {T: 0.7, beta: 0.5, lift: 0.02, alpha: [1.0, 1.0], com_height: 0.29}
velocity_commands:
  - {t: 0.0, vx: 0.1, vy: 0.0}
  - {t: 2.1, vx: 0.0, vy: 0.0}
