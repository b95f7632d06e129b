target_sources(pedilab_core PRIVATE csv.cpp)
