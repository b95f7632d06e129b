target_sources(pedilab_core PRIVATE
  interval_plan.cpp
  plan_sequence.cpp
  planner.cpp
  settings.cpp
  step_command.cpp
  step_targets.cpp
  trajectory_sampling.cpp
)
