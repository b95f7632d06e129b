pedilab_test(plan_tests
  lock_wait_test.cpp
  plan_cli_test.cpp
  paper_walk_test.cpp
  scenario_file_test.cpp
  stepwise_rules_test.cpp
)
pedilab_bench_sources(plan_bench.cpp)
