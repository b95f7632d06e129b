# pedilab_experiments: the registries' assembly and the command-line front end. Links everything.
add_library(pedilab_experiments
  cli/list_command.cpp
  cli/plan_command.cpp
  cli/solve_command.cpp
  output/csv_writer.cpp
  output/output_folder.cpp
  output/plan_tables.cpp
  plan/plan_runner.cpp
  registry/default_registries.cpp
  scenario/scenario.cpp
)
target_link_libraries(pedilab_experiments
  PUBLIC pedilab_core pedilab_planners pedilab_baselines pedilab_reports
         nlohmann_json::nlohmann_json
  PRIVATE pedilab_options)

add_executable(pedilab cli/main.cpp)
target_link_libraries(pedilab PRIVATE pedilab_experiments CLI11::CLI11 pedilab_options)
set_target_properties(pedilab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PEDILAB_TOP_BINARY_DIR})
