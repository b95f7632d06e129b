# The dense QP solver (against the KKT conditions and Ipopt) and the mpc planners' own tests.
pedilab_test(mpc_tests
  ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cpp
  dense_qp_test.cpp
  herdt_planner_test.cpp
  mpc_planner_test.cpp
)
# mpc-herdt's kinematic polygon against the robot's legs (the whole-body IK): needs the robot layer.
if(PEDILAB_WITH_MUJOCO)
  target_sources(mpc_tests PRIVATE herdt_reach_test.cpp)
endif()
# The dense QP against Ipopt on the same problems: needs Ipopt.
if(PEDILAB_WITH_IPOPT)
  target_sources(mpc_tests PRIVATE dense_qp_ipopt_test.cpp)
  target_link_libraries(mpc_tests PRIVATE PkgConfig::IPOPT)
else()
  message(STATUS "tests: dense_qp_ipopt_test skipped (PEDILAB_WITH_IPOPT=OFF)")
endif()
pedilab_bench_sources(mpc_bench.cpp)
