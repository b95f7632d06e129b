target_sources(pedilab_config PRIVATE option_reader.cpp yaml_reader.cpp)
