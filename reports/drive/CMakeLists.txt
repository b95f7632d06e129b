# drive: the measured ZMP against the planned one (cf. Fig. 7) and the COM of a drive.
target_sources(pedilab_robot_reports PRIVATE drive_plots.cpp)
