# pedilab_reports: tables and plots (gnuplot), reused by `pedilab plan` and the experiment runner.
add_library(pedilab_reports INTERFACE)
