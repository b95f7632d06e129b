# The paper's sudden start, turn and stop, commanded by velocities: from standing, 0.05 m/s forward
# for two steps, then turning left at 90/7 deg/s (each landing foot 9 deg past its stance foot's
# heading) for ten steps, a stop at 8.4 s; the heading then 90 deg.
name: turn-walk
description: from standing, 0.05 m/s forward, a 90 degree left turn in ten steps, a stop at 8.4 s
initial:
  right_foot: [0.0, -0.047, 0.0]
  left_foot:  [0.0,  0.047, 0.0]
  com:        [0.0,  0.0,   0.29]
weights:
  x: [16, 0.1, 2, 18]
  y: [20, 0.12, 1, 20]
defaults: {T: 0.7, beta: 0.5, lift: 0.02, alpha: [1.0, 1.0], com_height: 0.29}
velocity_commands:
  - {t: 0.0, vx: 0.05, vy: 0.0}
  - {t: 1.4, vx: 0.05, vy: 0.0, yaw_rate: 12.857142857142858}
  - {t: 8.4, vx: 0.0, vy: 0.0}
