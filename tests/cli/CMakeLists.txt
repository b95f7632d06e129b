pedilab_test(cli_tests
  solve_cli_test.cpp
)
