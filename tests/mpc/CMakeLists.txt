# The dense QP solver (against the KKT conditions and Ipopt) and the mpc planner's own tests.
pedilab_test(mpc_tests
  ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cpp
  dense_qp_test.cpp
  dense_qp_ipopt_test.cpp
  mpc_planner_test.cpp
)
target_link_libraries(mpc_tests PRIVATE PkgConfig::IPOPT)
pedilab_bench_sources(mpc_bench.cpp)
