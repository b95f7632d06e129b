pedilab_test(run_tests COST 140 report_test.cpp run_cli_test.cpp robustness_test.cpp stabiliser_factor_test.cpp study_test.cpp
  replan_factor_test.cpp stepping_factor_test.cpp tuning_files_test.cpp unbuilt_stages_test.cpp figure_registry_test.cpp report_sections_test.cpp trial_capacity_test.cpp
  column_table_test.cpp ensemble_test.cpp generated_motions_test.cpp cross_validation_test.cpp against_defaults_test.cpp)
# Empty without MPI: the MPI test then skips.
target_compile_definitions(run_tests PRIVATE PEDILAB_MPIEXEC="$<$<BOOL:${PEDILAB_WITH_MPI}>:${MPIEXEC_EXECUTABLE}>")
