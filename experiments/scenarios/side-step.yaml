# Side steps to the right: the right foot steps outward and the left foot follows, twice, then a stop; lateral motion only.
name: side-step
description: two side steps of 5 cm to the right (right foot out, left foot follows), then stand
initial:
  right_foot: [0.0, -0.047, 0.0]
  left_foot:  [0.0,  0.047, 0.0]
  com:        [0.0,  0.0,   0.29]
weights:
  x: [10, 0.1, 1, 20]
  y: [20, 0.12, 1, 20]
defaults: {T: 0.6, beta: 0.5, lift: 0.02, alpha: [1.0, 1.0], com_height: 0.29}
steps:
  - {foot: R, target: [0.0, -0.097, 0.0]}
  - {foot: L, target: [0.0, -0.003, 0.0]}
  - {foot: R, target: [0.0, -0.147, 0.0]}
  - {foot: L, target: [0.0, -0.053, 0.0], alpha: [0.0, 0.0]}
  - {foot: S, target: [0.0, -0.1], T: 0.4, alpha: [0.0, 0.0]}
