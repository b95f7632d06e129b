target_sources(pedilab_core PRIVATE support_region.cpp)
