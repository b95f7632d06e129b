# pedilab_baselines: generic QP, NLP (Ipopt, NLopt), least squares (Ceres) and preview control,
# all behind the contracts of core/. Never includes anything from planners/.
add_library(pedilab_baselines
  register.cpp
)
target_link_libraries(pedilab_baselines PUBLIC pedilab_core PRIVATE pedilab_options)
