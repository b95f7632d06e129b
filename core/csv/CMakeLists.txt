target_sources(pedilab_planning PRIVATE atomic_file.cpp csv.cpp)
