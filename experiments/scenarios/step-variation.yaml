# The paper's pivot-invariant step variation (Fig. 11-13, 15): the left foot steps forward, back, outward, back, backward and back while the right foot supports throughout; paper weights and beta = 0.6.
name: step-variation
description: the same (left) foot steps six times without support alternation, then two stops
initial:
  right_foot: [0.0, -0.047, 0.0]
  left_foot:  [0.0,  0.047, 0.0]
  com:        [0.0,  0.0,   0.29]
weights:
  x: [3, 0.1, 1, 9]
  y: [10, 0.12, 1, 20]
defaults: {T: 0.6, beta: 0.6, lift: 0.02, alpha: [1.0, 1.0], com_height: 0.29}
steps:
  - {foot: L, target: [0.05,  0.047, 0.0]}
  - {foot: L, target: [0.0,   0.047, 0.0]}
  - {foot: L, target: [0.0,   0.09,  0.0]}
  - {foot: L, target: [0.0,   0.047, 0.0]}
  - {foot: L, target: [-0.04, 0.047, 0.0]}
  - {foot: L, target: [0.0,   0.047, 0.0]}
  - {foot: S, target: [0.0, 0.0], T: 0.3, alpha: [0.0, 0.0]}
  - {foot: S, target: [0.0, 0.0], T: 0.3, alpha: [0.0, 0.0]}
