# The dense QP solver (against the KKT conditions and Ipopt) and the mpc planner's own tests.
pedilab_test(mpc_tests
  ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cpp
  dense_qp_test.cpp
  mpc_planner_test.cpp
)
# The dense QP against Ipopt on the same problems: needs Ipopt.
if(PEDILAB_WITH_IPOPT)
  target_sources(mpc_tests PRIVATE dense_qp_ipopt_test.cpp)
  target_link_libraries(mpc_tests PRIVATE PkgConfig::IPOPT)
else()
  message(STATUS "tests: dense_qp_ipopt_test skipped (PEDILAB_WITH_IPOPT=OFF)")
endif()
pedilab_bench_sources(mpc_bench.cpp)
