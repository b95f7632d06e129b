# whole_body: the whole-body files of a run folder (joints.csv, dynamics.csv, metrics, plots).
target_sources(pedilab_experiments PRIVATE whole_body_output.cpp)
# The robot `--robot` selects by default (read through default_robot_settings_path()).
target_compile_definitions(pedilab_experiments PRIVATE
  PEDILAB_DEFAULT_ROBOT="${PROJECT_SOURCE_DIR}/models/ut-mu2/robot.yaml")
