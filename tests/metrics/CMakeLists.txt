# Metrics: the piecewise-linear margin arithmetic, the exact LIPM margin, the plan metrics, each
# against hand-computed cases.
pedilab_test(metrics_tests LAYER pedilab_planning
  lipm_zmp_margin_test.cpp
  margin_profile_test.cpp
  plan_metrics_test.cpp
)
