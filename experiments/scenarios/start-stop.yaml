# Sudden start and sudden stop: from standing still, one step forward and a closing step that stops the walk in one interval (alpha = 0), with no preparatory interval on either side.
name: start-stop
description: stand, step forward with the left foot, close with the right foot stopping at once, stand
initial:
  right_foot: [0.0, -0.047, 0.0]
  left_foot:  [0.0,  0.047, 0.0]
  com:        [0.0,  0.0,   0.29]
weights:
  x: [10, 0.1, 1, 20]
  y: [10, 0.1, 1, 20]
defaults: {T: 0.5, beta: 0.5, lift: 0.02, alpha: [1.0, 1.0], com_height: 0.29}
steps:
  - {foot: S, target: [0.0, 0.0], T: 0.3, alpha: [0.0, 0.0]}
  - {foot: L, target: [0.06,  0.047, 0.0]}
  - {foot: R, target: [0.06, -0.047, 0.0], alpha: [0.0, 0.0]}
  - {foot: S, target: [0.06, 0.0], T: 0.4, alpha: [0.0, 0.0]}
