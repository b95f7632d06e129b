# pedilab's per-robot settings for UT-mu2 "magnum", the robot of Sugihara & Nakamura (T-RO 2009).
# A robot is an MJCF model plus this file; nothing robot-specific lives in the code.
# Conventions the code relies on: the trunk frame is upright (z up, x forward) when its orientation
# is the identity, and each foot frame is level (z up, x forward) when its sole is flat on the ground.

model: ut-mu2.xml            # MJCF, relative to this file (made by pedilab-ztk2mjcf from magnum.ztk)
trunk: body                  # the free-floating body

feet:
  # Sole rectangle in the foot frame [m] (the sole polyhedra of magnum.ztk); z: the sole's bottom.
  left:
    body: left_foot
    sole: {x: [-0.041586, 0.054586], y: [-0.034586, 0.034586], z: 0.0}
  right:
    body: right_foot
    sole: {x: [-0.041586, 0.054586], y: [-0.034586, 0.034586], z: 0.0}

rated_torque: 4.8            # [N m] for a joint without a limit of its own (each motor here has its 4.8 N m ctrlrange)

# Knees bent so that inverse kinematics starts away from the straight-leg singularity [deg].
# Joints not listed are at 0.
nominal_posture_deg:
  left_hip_flexion: 20
  left_knee_flexion: 45
  left_ankle_flexion: 25
  right_hip_flexion: 20
  right_knee_flexion: 45
  right_ankle_flexion: 25

# Joints the walking IK keeps at the nominal posture (the paper guides only the COM, the feet and
# the trunk; the arms are not used for balance).
held_joints: [left_shoulder_flexion, left_shoulder_abduction, left_elbow_rotation, left_elbow_flexion,
              right_shoulder_flexion, right_shoulder_abduction, right_elbow_rotation, right_elbow_flexion]

# How a robot driver runs UT-mu2 (core/driver): its joint servos and, in simulation (MuJoCo), the
# soles' contact with the floor and the physics step.
driver:
  # Joint servos: tau = kp (q_ref - q) + kd (qd_ref - qd), saturated at the rated torque. Stiff
  # position servos: the planned walks need nearly the rated torque at the hips, and a softer servo
  # (kp of a few hundred) sags there until the stance foot rolls and the swing foot lands early;
  # with these the forward walk is tracked within a few millimetres of COM. The simulated servo
  # lowers both gains of a joint whose explicit loop would be unstable at the timestep (the wrists,
  # a swinging ankle): see core/driver/mujoco_robot_settings.hpp.
  servo: {kp: 3000, kd: 2}       # [N m/rad], [N m s/rad]: every joint but those below
  # joint_servos:                # per-joint gains, e.g. left_elbow_flexion: {kp: 500, kd: 0.5}
  friction: 0.9                  # sliding friction of the soles on the floor (rubber on a hard floor)
  torsional_friction: 0.005      # [m] resists a sole spinning about its normal (MuJoCo condim 4)
  # Contact softness of the soles on the floor: MuJoCo's solref time constant [s], critically damped
  # (>= 2 timesteps; MuJoCo's default 0.02 lets a loaded sole sink and roll by millimetres).
  contact_time_constant: 0.002
  timestep: 0.0005               # physics step [s]
  substeps: 2                    # physics steps per control period: 1 ms
