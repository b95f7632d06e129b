# bcr-adaptive's own tests: the exact support-margin prediction, the weight family and score, the
# choice against every candidate pair, and the margin prediction's cost.
pedilab_test(adaptive_tests
  adaptive_planner_test.cpp
  support_margin_test.cpp
  weight_family_test.cpp
)
pedilab_bench_sources(support_margin_bench.cpp)
