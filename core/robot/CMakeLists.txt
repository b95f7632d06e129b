# robot: the robot model (robot.yaml + MJCF or URDF through MuJoCo 2.2) and its per-thread data.
target_sources(pedilab_robot PRIVATE
  mesh_file.cpp
  model_files.cpp
  package_path.cpp
  model_planner_settings.cpp
  robot_data.cpp
  robot_model.cpp
  robot_sensors.cpp
  urdf_model.cpp
)
# The URDF route (urdf_model.cpp); TinyXML, which urdfdom parses with, also scans an MJCF's files.
target_link_libraries(pedilab_robot PRIVATE urdfdom::urdfdom_model)
