# A long forward walk that drifts to the right (issue 23): from standing, fifteen alternating steps of 8 cm, each 5 mm to the right of the last, one closing the stance, then a stop: 17 intervals ending 1.2 m ahead and 7.5 cm to the right. nlp-ipopt stopped at steps[11] here (numerical_failure: Search_Direction_Becomes_Too_Small) while nlp-qp, nlp-nlopt and nls-ceres solved it.
name: walk-lateral-drift
description: from standing, fifteen alternating steps of 8 cm drifting 5 mm to the right each (T = 0.7 s), the last one closing the stance, then stand
initial:
  right_foot: [0.0, -0.047, 0.0]
  left_foot:  [0.0,  0.047, 0.0]
  com:        [0.0,  0.0,   0.29]
weights:
  x: [16, 0.1, 2, 18]
  y: [20, 0.12, 1, 20]
defaults: {T: 0.7, beta: 0.5, lift: 0.02, alpha: [1.0, 1.0], com_height: 0.29}
steps:
  - {foot: L, target: [0.08,  0.042, 0.0]}
  - {foot: R, target: [0.16, -0.057, 0.0]}
  - {foot: L, target: [0.24,  0.032, 0.0]}
  - {foot: R, target: [0.32, -0.067, 0.0]}
  - {foot: L, target: [0.40,  0.022, 0.0]}
  - {foot: R, target: [0.48, -0.077, 0.0]}
  - {foot: L, target: [0.56,  0.012, 0.0]}
  - {foot: R, target: [0.64, -0.087, 0.0]}
  - {foot: L, target: [0.72,  0.002, 0.0]}
  - {foot: R, target: [0.80, -0.097, 0.0]}
  - {foot: L, target: [0.88, -0.008, 0.0]}
  - {foot: R, target: [0.96, -0.107, 0.0]}
  - {foot: L, target: [1.04, -0.018, 0.0]}
  - {foot: R, target: [1.12, -0.117, 0.0]}
  - {foot: L, target: [1.20, -0.028, 0.0]}
  - {foot: R, target: [1.20, -0.122, 0.0], alpha: [0.0, 0.0]}
  - {foot: S, target: [1.20, -0.075], T: 0.4, alpha: [0.0, 0.0]}
