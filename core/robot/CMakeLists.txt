# robot: the robot model (robot.yaml + MJCF through MuJoCo 2.2) and its per-thread data.
target_sources(pedilab_robot PRIVATE
  planner_settings.cpp
  robot_data.cpp
  robot_model.cpp
  robot_settings.cpp
)
