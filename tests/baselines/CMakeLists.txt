# Baseline solver and planner tests.
pedilab_test(baselines_tests COST 110
  allocation_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cpp
  box_qp_test.cpp
  cross_check_solver_test.cpp
  dcm_test.cpp
  equality_qp_test.cpp
  preview_test.cpp
  spline_drift_walk_test.cpp
  spline_planner_test.cpp
  spline_problem_test.cpp
  walk_test.cpp
)
