# robot: the robot model (robot.yaml + MJCF or URDF through MuJoCo 2.2) and its per-thread data.
target_sources(pedilab_core PRIVATE
  planner_settings.cpp
  robot_data.cpp
  robot_model.cpp
  robot_settings.cpp
  urdf_model.cpp
)
# MuJoCo's types appear in the robot model's interface; yaml-cpp only inside robot_settings.cpp.
target_link_libraries(pedilab_core PUBLIC mujoco::mujoco PRIVATE yaml-cpp urdfdom::urdfdom_model)
