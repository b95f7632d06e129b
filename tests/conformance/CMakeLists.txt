# Both load the plugins PEDILAB_TEST_PLUGINS names before their suites are instantiated.
pedilab_test(conformance_tests COST 370 planner_conformance_test.cpp cross_check_plan_test.cpp workspace_ownership_test.cpp
  option_range_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/test_plugins.cpp)
# The option ranges are thinned under the sanitizers (option_range_test.cpp); 0 or 1, so both
# branches compile in every build.
if(PEDILAB_SANITIZE)
  target_compile_definitions(conformance_tests PRIVATE PEDILAB_SANITIZED=1)
else()
  target_compile_definitions(conformance_tests PRIVATE PEDILAB_SANITIZED=0)
endif()
if(PEDILAB_WITH_MUJOCO)  # every planner driven on the simulated robot
  pedilab_test(conformance_drive_tests planner_drive_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/test_plugins.cpp)
else()
  message(STATUS "tests: conformance_drive_tests skipped (PEDILAB_WITH_MUJOCO=OFF)")
endif()

# A suite instantiated over zero planners must fail (GoogleTest's uninstantiated-suite check; no
# suite here may opt out of it with GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST).
add_executable(empty_suite_probe empty_suite_probe.cpp)
target_link_libraries(empty_suite_probe PRIVATE GTest::gtest_main pedilab_options)
add_test(NAME EmptySuiteInstantiationFails COMMAND empty_suite_probe)
set_tests_properties(EmptySuiteInstantiationFails PROPERTIES WILL_FAIL TRUE)
