target_sources(pedilab_core PRIVATE lock_wait.cpp plan_metrics.cpp timing.cpp)
