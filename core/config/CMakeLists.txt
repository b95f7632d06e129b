target_sources(pedilab_core PRIVATE option_reader.cpp yaml_reader.cpp)
target_link_libraries(pedilab_core PUBLIC yaml-cpp)
