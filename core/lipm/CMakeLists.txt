target_sources(pedilab_planning PRIVATE
  axis_trajectory.cpp
  boundary_map.cpp
  interval_problem_check.cpp
  polynomial_entry.cpp
  relaxed_problem.cpp
)
