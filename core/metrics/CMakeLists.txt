target_sources(pedilab_core PRIVATE plan_metrics.cpp timing.cpp)
