# A plain forward walk of about 10 s (the robot driver's timing run): from standing, fourteen steps of 5 cm with T = 0.7 s, the last one closing the stance, then a stop.
name: walk-long
description: from standing, fourteen alternating steps of 5 cm (T = 0.7 s), the last one closing the stance, then stand
initial:
  right_foot: [0.0, -0.047, 0.0]
  left_foot:  [0.0,  0.047, 0.0]
  com:        [0.0,  0.0,   0.29]
weights:
  x: [16, 0.1, 2, 18]
  y: [20, 0.12, 1, 20]
defaults: {T: 0.7, beta: 0.5, lift: 0.02, alpha: [1.0, 1.0], com_height: 0.29}
steps:
  - {foot: L, target: [0.05,  0.047, 0.0]}
  - {foot: R, target: [0.10, -0.047, 0.0]}
  - {foot: L, target: [0.15,  0.047, 0.0]}
  - {foot: R, target: [0.20, -0.047, 0.0]}
  - {foot: L, target: [0.25,  0.047, 0.0]}
  - {foot: R, target: [0.30, -0.047, 0.0]}
  - {foot: L, target: [0.35,  0.047, 0.0]}
  - {foot: R, target: [0.40, -0.047, 0.0]}
  - {foot: L, target: [0.45,  0.047, 0.0]}
  - {foot: R, target: [0.50, -0.047, 0.0]}
  - {foot: L, target: [0.55,  0.047, 0.0]}
  - {foot: R, target: [0.60, -0.047, 0.0]}
  - {foot: L, target: [0.65,  0.047, 0.0]}
  - {foot: R, target: [0.65, -0.047, 0.0], alpha: [0.0, 0.0]}
  - {foot: S, target: [0.65, 0.0], T: 0.4, alpha: [0.0, 0.0]}
