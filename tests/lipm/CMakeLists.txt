pedilab_test(lipm_tests LAYER pedilab_planning
  axis_trajectory_test.cpp
  boundary_map_test.cpp
  polynomial_entry_test.cpp
  relaxed_problem_test.cpp
  support_region_test.cpp
)
