# pedilab_planners: the paper's relaxed interval solver (bcr) and its stepwise planner (Sec. III).
add_library(pedilab_planners
  bcr/bcr_solver.cpp
  register.cpp
  stepwise/stepwise_planner.cpp
)
target_link_libraries(pedilab_planners PUBLIC pedilab_core PRIVATE pedilab_options)
