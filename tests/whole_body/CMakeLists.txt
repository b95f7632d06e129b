# Whole-body tests (robot model, COM Jacobian, IK, inverse dynamics, outputs, torque limits, the
# URDF route on UT-mu2 and on MuJoCo's humanoid).
pedilab_test(whole_body_tests
  com_jacobian_test.cpp
  humanoid_urdf_test.cpp
  inverse_dynamics_test.cpp
  joint_trajectory_test.cpp
  model_files_test.cpp
  leg_reach_test.cpp
  violation_convergence_test.cpp
  robot_model_test.cpp
  urdf_meshes_test.cpp
  torque_limit_test.cpp
  trunk_yield_test.cpp
  urdf_model_test.cpp
  whole_body_ik_test.cpp
  whole_body_output_test.cpp
)
# The humanoid URDF's regeneration test runs the tool models/CMakeLists.txt regenerates it with.
target_compile_definitions(whole_body_tests PRIVATE PEDILAB_MJCF2URDF="$<TARGET_FILE:pedilab-mjcf2urdf>")
add_dependencies(whole_body_tests pedilab-mjcf2urdf)
pedilab_bench_sources(robot_load_bench.cpp whole_body_bench.cpp)
