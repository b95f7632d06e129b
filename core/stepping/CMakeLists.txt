target_sources(pedilab_planning PRIVATE
  capture_point_stepping.cpp
  step_limits.cpp
  register_stepping.cpp
  stepping_layer.cpp
  stepping_settings_for.cpp
)
