# Metrics: the piecewise-linear margin arithmetic, the exact LIPM margin, the plan metrics, each
# against hand-computed cases.
pedilab_test(metrics_tests
  margin_profile_test.cpp
)
