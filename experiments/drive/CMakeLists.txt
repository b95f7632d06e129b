# drive: `pedilab drive` (the planned motion on the simulated robot), its output files and the
# experiment runner's drive stage.
target_sources(pedilab_experiments PRIVATE
  drive_mode.cpp
  drive_output.cpp
  drive_run.cpp
  push_option.cpp
  stabiliser_choice.cpp
  ../cli/drive_command.cpp
  ../run/stages/drive_stage.cpp
)
