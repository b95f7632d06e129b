# pedilab_planners: the paper's relaxed interval solver (bcr), its stepwise planner (Sec. III) and
# the stepwise planner with weights chosen per interval (bcr-adaptive).
add_library(pedilab_planners
  adaptive/adaptive_options.cpp
  adaptive/adaptive_planner.cpp
  adaptive/candidate_score.cpp
  adaptive/support_margin.cpp
  adaptive/weight_family.cpp
  bcr/bcr_solver.cpp
  register.cpp
  stepwise/stepwise_options.cpp
  stepwise/stepwise_planner.cpp
)
target_link_libraries(pedilab_planners PUBLIC pedilab_planning PRIVATE pedilab_options)
