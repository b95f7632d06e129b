target_sources(pedilab_planning PRIVATE
  com_reach.cpp
  foot_support.cpp
  interval_plan.cpp
  options.cpp
  plan_sequence.cpp
  planner.cpp
  planner_traits.cpp
  settings.cpp
  state.cpp
  step_command.cpp
  step_targets.cpp
  trajectory_sampling.cpp
)
