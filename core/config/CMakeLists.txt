target_sources(pedilab_config PRIVATE option_reader.cpp planner_settings.cpp robot_settings.cpp yaml_reader.cpp)
