# The stabiliser contract over every registered stabiliser (no robot model) and, with the robot
# layer, stabilised drives on the simulated robot.
pedilab_test(stabiliser_tests LAYER pedilab_registry stabiliser_conformance_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cpp)
if(PEDILAB_WITH_MUJOCO)
  pedilab_test(stabilised_drive_tests stabilised_drive_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cpp)
else()
  message(STATUS "tests: stabilised_drive_tests skipped (PEDILAB_WITH_MUJOCO=OFF)")
endif()
