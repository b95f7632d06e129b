pedilab_test(cli_tests
  csv_test.cpp
  default_robot_cli_test.cpp
  exit_status_cli_test.cpp
  solve_cli_test.cpp
  urdf_cli_test.cpp
  version_cli_test.cpp
)
