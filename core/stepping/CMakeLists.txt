target_sources(pedilab_planning PRIVATE
  capture_point_stepping.cpp
  register_stepping.cpp
  stepping_layer.cpp
  stepping_settings_for.cpp
)
