# whole_body: the whole-body files of a run folder (joints.csv, dynamics.csv, metrics, plots).
target_sources(pedilab_experiments PRIVATE whole_body_output.cpp)
# The robot `--robot` selects by default is found relative to the executable
# (default_robot_settings_path(), experiments/run/build_info.hpp.in; installed below).
