pedilab_test(bcr_tests LAYER pedilab_planners
  bcr_allocation_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cpp
  bcr_solver_test.cpp
)
pedilab_bench_sources(interval_solve_bench.cpp)
