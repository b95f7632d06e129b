# pedilab's per-robot settings for MuJoCo's humanoid (DeepMind, Apache-2.0; see README.md here for
# its origin and every change made to it): 40.8 kg, 1.57 m, 21 joints driven by position servos.
# Only what the model cannot say: the MJCF gives the servos (gains, torque limits), the soles'
# contact with the floor (friction, softness) and its timestep; the driver takes them from there
# (docs/robots.md "Settings file (robot.yaml)").
# Conventions the code relies on: the trunk frame is upright (z up, x forward) when its orientation
# is the identity, and each foot frame is level (z up, x forward) when its sole is flat on the ground.

model: humanoid.xml          # MJCF, relative to this file
trunk: torso                 # the free-floating body

feet:
  # Sole rectangle in the foot frame [m], the support pedilab plans on and measures against: the
  # box sole that replaced the two capsules (x -0.097 .. 0.167; y the capsules' outer edges,
  # -0.047 .. 0.067 on the left foot), cut to what the ankles can hold: a CoP d from the ankle (at
  # the foot frame's origin) under the weight asks d m g of it, and the 20 N m ankle pitch and roll
  # hold d <= 20 / (40.844 x 9.81) = 49.9 mm (docs/robots.md "A second robot"). z: the sole's bottom.
  left:
    body: left_foot
    sole: {x: [-0.0499, 0.0499], y: [-0.047, 0.0499], z: -0.027}
  right:
    body: right_foot
    sole: {x: [-0.0499, 0.0499], y: [-0.0499, 0.047], z: -0.027}

# Knees bent by 40 deg, away from the straight-leg singularity, the soles level (hip pitch + ankle
# pitch = knee: the knee's axis is -y). Joints not listed are at 0 (arms in the model's guard pose).
nominal_posture_deg:
  right_hip_y: -20
  right_knee: -40
  right_ankle_y: -20
  left_hip_y: -20
  left_knee: -40
  left_ankle_y: -20

# The hips adduct 5 deg (hip_x range -25 .. 5): an upright pelvis cannot carry the COM more than
# about 45 mm towards a stance sole 0.1 m out, less than a ZMP at the sole's centre asks. Where
# the legs cannot reach, the IK lets the trunk roll, at most this far (docs/robots.md "A second robot").
trunk_yield_deg: 5

# The narrowest stance it walks on [m], lateral distance of the sole centres (the landings a
# planner or stepping layer chooses keep to it; soles side by side would be 0.097). The same
# hips stop an upright pelvis short of a stance sole: the IK carries the COM no nearer than
# 33-45 mm to it in single support at 0.09-0.2 m stances (tests/mpc/herdt_reach_test.cpp), and a
# walk narrower than this brings the COM's sway that near. mpc-herdt, which chooses its landings
# and keeps them as narrow as it may, at 0.107 m stopped online (the IK: the trunk would roll
# beyond 5 deg, the COM 8 mm from the stance sole); at 0.117 m still stopped, from 0.122 m walked
# played back and online with either stabiliser (docs/robots.md "A second robot").
narrowest_stance: 0.12

# Joints the walking IK keeps at the nominal posture: the abdomen (the trunk is guided as a whole)
# and the arms (not used for balance).
held_joints: [abdomen_z, abdomen_y, abdomen_x,
              right_shoulder1, right_shoulder2, right_elbow, left_shoulder1, left_shoulder2, left_elbow]

# The balance stabiliser `pedilab drive` uses when none is named. Its desired CoP may ask the whole
# of an ankle's torque limit (the default 0.8 of it): the 20 N m ankles hold the CoP within 49 mm
# of the ankle under the full weight, and 80 % of that leaves the online closing step's stop out
# of reach (docs/stabilisers.md "Stabilisers"). A foot's contact counts once it has held 6 ms: the swing foot's
# ankle sensor rings (+-190 N at 100 Hz in the air before landing), which counted as an early
# touchdown, held the foot 266 ms above the floor and felled bcr-adaptive's walk.
stabiliser: {kind: dcm-tracking, options: {ankle_limit_share: 1.0, touchdown_dwell_ms: 6}}
