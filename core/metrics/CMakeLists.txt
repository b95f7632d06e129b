target_sources(pedilab_core PRIVATE margin_profile.cpp plan_metrics.cpp timing.cpp)
