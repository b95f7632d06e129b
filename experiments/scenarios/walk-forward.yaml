# The paper's forward walk (Sec. V, Fig. 6-9): from standing, four steps, then the sudden stop given three times (t = 2.0 to 2.6 s).
name: walk-forward
description: from standing, four steps of 5 cm, the last one closing the stance, then three stop commands
initial:
  right_foot: [0.0, -0.047, 0.0]
  left_foot:  [0.0,  0.047, 0.0]
  com:        [0.0,  0.0,   0.29]
weights:
  x: [16, 0.1, 2, 18]
  y: [20, 0.12, 1, 20]
defaults: {T: 0.5, beta: 0.5, lift: 0.02, alpha: [1.0, 1.0], com_height: 0.29}
steps:
  - {foot: L, target: [0.05,  0.047, 0.0]}
  - {foot: R, target: [0.10, -0.047, 0.0]}
  - {foot: L, target: [0.15,  0.047, 0.0]}
  - {foot: R, target: [0.15, -0.047, 0.0]}
  - {foot: S, target: [0.15, 0.0], T: 0.2, alpha: [0.0, 0.0]}
  - {foot: S, target: [0.15, 0.0], T: 0.2, alpha: [0.0, 0.0]}
  - {foot: S, target: [0.15, 0.0], T: 0.2, alpha: [0.0, 0.0]}
