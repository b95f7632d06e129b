pedilab_test(run_tests report_test.cpp run_cli_test.cpp robustness_test.cpp study_test.cpp tuning_files_test.cpp)
target_compile_definitions(run_tests PRIVATE PEDILAB_MPIEXEC="${MPIEXEC_EXECUTABLE}")
