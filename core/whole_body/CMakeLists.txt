# whole_body: IK including the COM, the inverse-dynamics checker and the pipeline running both.
target_sources(pedilab_robot PRIVATE
  inverse_dynamics.cpp
  joint_trajectory.cpp
  whole_body_ik.cpp
  whole_body_metrics.cpp
  whole_body_pipeline.cpp
  whole_body_target.cpp
)
