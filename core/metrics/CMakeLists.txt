target_sources(pedilab_planning PRIVATE lipm_zmp_margin.cpp lock_wait.cpp margin_profile.cpp plan_metrics.cpp timing.cpp)
