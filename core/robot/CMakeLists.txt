# robot: the robot model (robot.yaml + MJCF or URDF through MuJoCo 2.2) and its per-thread data.
target_sources(pedilab_robot PRIVATE
  planner_settings.cpp
  robot_data.cpp
  robot_model.cpp
  robot_sensors.cpp
  urdf_model.cpp
)
target_link_libraries(pedilab_robot PRIVATE urdfdom::urdfdom_model)  # the URDF route (urdf_model.cpp)
