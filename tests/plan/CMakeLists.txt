pedilab_test(plan_tests
  com_reach_test.cpp
  foot_heading_test.cpp
  lock_wait_test.cpp
  plan_cli_test.cpp
  paper_walk_test.cpp
  scenario_file_test.cpp
  stepwise_rules_test.cpp
  swing_retarget_test.cpp
  velocity_steps_test.cpp
)
pedilab_bench_sources(plan_bench.cpp swing_bench.cpp)
