target_sources(pedilab_planning PRIVATE
  com_zmp_stabiliser.cpp
  dcm_tracking_stabiliser.cpp
  realisation_options.cpp
  register_stabilisers.cpp
  stabiliser.cpp
  zmp_realisation.cpp
)
