# pedilab_reports: tables and plots (gnuplot) of plans and results, reused by `pedilab plan` and the
# experiment runner; pedilab_robot_reports: the plots of whole-body checks and drives (the robot
# layer's results).
add_library(pedilab_reports
  gnuplot.cpp
  plan/plan_plots.cpp
  report/against_defaults_table.cpp
  report/document.cpp
  report/driven_summary_figure.cpp
  report/driven_table.cpp
  report/driven_outcome.cpp
  report/fall_statistics.cpp
  report/logistic_fit.cpp
  report/mean_interval.cpp
  report/paired_drives.cpp
  report/headline_table.cpp
  report/report_sections.cpp
  report/report_writer.cpp
  report/results_table.cpp
  report/row_groups.cpp
  report/significant.cpp
  report/summary_figure.cpp
  report/table_column.cpp
  robustness/trial_capacity.cpp
  study/cross_validation_report.cpp
  study/held_out_comparison.cpp
  zmp_figure.cpp
)
target_link_libraries(pedilab_reports PUBLIC pedilab_planning PRIVATE pedilab_options)
# The report's sections from the results, one file each (report/report_sections.hpp).
file(GLOB report_sections CONFIGURE_DEPENDS sections/*_section.cpp)
pedilab_entry_list(pedilab_reports OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/report_section_sources.cpp
  HEADER reports/report/report_sections.hpp TYPE ReportSectionEntry FUNCTION report_section_sources
  BUILT ${report_sections})
target_compile_definitions(pedilab_reports PRIVATE PEDILAB_GNUPLOT="${GNUPLOT_EXECUTABLE}")
if(PEDILAB_WITH_MUJOCO)
  add_library(pedilab_robot_reports)
  target_link_libraries(pedilab_robot_reports PUBLIC pedilab_reports pedilab_robot PRIVATE pedilab_options)
  add_subdirectory(whole_body)
  add_subdirectory(drive)
  add_subdirectory(render)
endif()
