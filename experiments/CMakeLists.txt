# pedilab_experiments: the registries' assembly and the command-line front end. Links everything.
add_library(pedilab_experiments
  cli/list_command.cpp
  cli/plan_command.cpp
  cli/solve_command.cpp
  output/csv_writer.cpp
  output/options_json.cpp
  output/output_folder.cpp
  output/plan_tables.cpp
  plan/plan_runner.cpp
  plan/planner_choice.cpp
  cli/run_command.cpp
  registry/default_registries.cpp
  run/cross_check_agreement.cpp
  run/default_stages.cpp
  run/environment.cpp
  run/executor.cpp
  run/experiment_spec.cpp
  run/figures/figure_registry.cpp
  run/figures/lipm_figures.cpp
  run/journal.cpp
  run/mpi_session.cpp
  run/point_evaluator.cpp
  run/points.cpp
  run/progress.cpp
  run/report_columns.cpp
  run/stage.cpp
  run/robustness/fall_statistics.cpp
  run/robustness/robustness_report.cpp
  run/robustness/robustness_run.cpp
  run/robustness/robustness_spec.cpp
  run/robustness/trial_conditions.cpp
  run/robustness/trial_draw.cpp
  run/robustness/trial_runner.cpp
  run/study_spec.cpp
  run/point_pool.cpp
  run/figures/whole_body_figures.cpp
  run/stages/lipm_stage.cpp
  run/stages/whole_body_stage.cpp
  run/study/study_analysis.cpp
  run/study/study_objective.cpp
  run/study/sobol.cpp
  run/study/study_candidates.cpp
  run/study/study_points.cpp
  run/study/study_run.cpp
  scenario/scenario.cpp
)
target_link_libraries(pedilab_experiments
  PUBLIC pedilab_core pedilab_planners pedilab_baselines pedilab_reports
         nlohmann_json::nlohmann_json MPI::MPI_CXX NLopt::nlopt
  PRIVATE pedilab_options)
# For the report's "reproducing this run" table: versions known at configure time.
set(PEDILAB_DEPENDENCY_VERSIONS "Eigen ${Eigen3_VERSION}, MuJoCo ${mujoco_VERSION}, Ipopt ${IPOPT_VERSION}, NLopt ${NLopt_VERSION}, Ceres ${Ceres_VERSION}, yaml-cpp ${yaml-cpp_VERSION}, fmt ${fmt_VERSION}, nlohmann-json ${nlohmann_json_VERSION}, MPI ${MPI_CXX_VERSION}")
configure_file(run/build_info.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/experiments/run/build_info.hpp @ONLY)
target_include_directories(pedilab_experiments PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

add_executable(pedilab cli/main.cpp)
# MPI first: Ipopt's sequential MUMPS (libdmumps_seq) exports stub MPI_Init / MPI_Comm_rank that
# always answer rank 0. The dynamic linker binds each symbol to the first library that defines
# it, in link order, so libmpi must precede libdmumps_seq among the executable's libraries.
target_link_libraries(pedilab PRIVATE MPI::MPI_CXX pedilab_experiments CLI11::CLI11 pedilab_options)
set_target_properties(pedilab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PEDILAB_TOP_BINARY_DIR})
add_subdirectory(whole_body)
add_subdirectory(drive)
