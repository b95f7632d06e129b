target_sources(pedilab_planning PRIVATE csv.cpp)
