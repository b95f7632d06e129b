pedilab_test(cli_tests
  csv_test.cpp
  default_robot_cli_test.cpp
  exit_status_cli_test.cpp
  robot_layer_cli_test.cpp
  solve_cli_test.cpp
  stabiliser_cli_test.cpp
  stepping_cli_test.cpp
  version_cli_test.cpp
)
if(PEDILAB_WITH_MUJOCO)  # the URDF robots through plan --whole-body and drive
  target_sources(cli_tests PRIVATE published_urdf_cli_test.cpp urdf_cli_test.cpp)
else()
  message(STATUS "tests: urdf_cli_test, published_urdf_cli_test skipped (PEDILAB_WITH_MUJOCO=OFF)")
endif()
