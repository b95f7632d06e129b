# The forward walk of walk-forward.yaml sized for MuJoCo's humanoid (models/mujoco-humanoid: 40.8 kg,
# COM 0.8 m above the soles with the knees bent, hips 0.2 m apart): from standing, four steps of
# 10 cm, the last one closing the stance, then three stop commands. Scenarios of a robot other than
# UT-mu2 live in a folder named after its model folder.
name: humanoid-walk-forward
description: MuJoCo humanoid, from standing, four steps of 10 cm, the last one closing the stance, then three stop commands
initial:
  right_foot: [0.0, -0.10, 0.0]
  left_foot:  [0.0,  0.10, 0.0]
  com:        [0.0,  0.0,  0.80]
weights:
  x: [16, 0.1, 2, 18]
  y: [20, 0.12, 1, 20]
defaults: {T: 0.8, beta: 0.5, lift: 0.04, alpha: [1.0, 1.0], com_height: 0.80}
steps:
  - {foot: L, target: [0.10,  0.10, 0.0]}
  - {foot: R, target: [0.20, -0.10, 0.0]}
  - {foot: L, target: [0.30,  0.10, 0.0]}
  - {foot: R, target: [0.30, -0.10, 0.0]}
  - {foot: S, target: [0.30, 0.0], T: 0.3, alpha: [0.0, 0.0]}
  - {foot: S, target: [0.30, 0.0], T: 0.3, alpha: [0.0, 0.0]}
  - {foot: S, target: [0.30, 0.0], T: 0.3, alpha: [0.0, 0.0]}
