# driver: the robot driver contract, its MuJoCo implementation, fall detection, the drive loop
# (playback and online replanning) and its metrics.
target_sources(pedilab_robot PRIVATE
  attitude_estimator.cpp
  balance_metrics.cpp
  contact_detector.cpp
  drive.cpp
  drive_metrics.cpp
  drivable_check.cpp
  drive_settings.cpp
  driver_defaults.cpp
  fall_detector.cpp
  joint_references.cpp
  stabilised_references.cpp
  stabiliser_settings_for.cpp
  joint_servo.cpp
  kinematic_com_estimator.cpp
  landing_metrics.cpp
  task_metrics.cpp
  mujoco_robot.cpp
  mujoco_robot_floor.cpp
  mujoco_robot_perturbation.cpp
  mujoco_robot_setup.cpp
  plan_ahead.cpp
  reference_history.cpp
  sensing_metrics.cpp
  sensor_readout.cpp
  tick_statistics.cpp
)
