# MuJoCo's humanoid from its URDF (humanoid.urdf, made from humanoid.xml by pedilab-mjcf2urdf): a
# robot.yaml with only what the model cannot say. pedilab converts the URDF to MJCF in memory (a free
# joint on the trunk, a level floor, the soles below, a torque motor per joint limited by its
# <limit effort>, the MJCF servos' forcerange); the driver derives the motors' gains from the model
# and takes pedilab's defaults for the contact and the physics step (docs/robots.md, "URDF").
# The links are at the MJCF bodies' frames, so everything below is robot.yaml's.

model: humanoid.urdf
trunk: torso

# The soles as robot.yaml's: the box sole cut to what the 20 N m ankles hold (49.9 mm of the ankle).
feet:
  left:
    body: left_foot
    sole: {x: [-0.0499, 0.0499], y: [-0.047, 0.0499], z: -0.027}
  right:
    body: right_foot
    sole: {x: [-0.0499, 0.0499], y: [-0.0499, 0.047], z: -0.027}

nominal_posture_deg:
  right_hip_y: -20
  right_knee: -40
  right_ankle_y: -20
  left_hip_y: -20
  left_knee: -40
  left_ankle_y: -20

# As robot.yaml: the hips adduct 5 deg; where the legs cannot reach, the trunk may roll this far.
trunk_yield_deg: 5

held_joints: [abdomen_z, abdomen_y, abdomen_x,
              right_shoulder1, right_shoulder2, right_elbow, left_shoulder1, left_shoulder2, left_elbow]
