# whole_body: the whole-body files of a run folder (joints.csv, dynamics.csv, metrics, plots).
target_sources(pedilab_experiments PRIVATE whole_body_output.cpp)
