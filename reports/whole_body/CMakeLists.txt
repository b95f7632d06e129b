# whole_body: Fig. 7 (ZMP check) and Fig. 14 (leg torques) of a whole-body check.
target_sources(pedilab_robot_reports PRIVATE whole_body_plots.cpp)
