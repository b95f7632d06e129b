# Whole-body tests (robot model and its conversion, COM Jacobian, IK, inverse dynamics, outputs).
pedilab_test(wholebody_tests
  com_jacobian_test.cpp
  inverse_dynamics_test.cpp
  joint_trajectory_test.cpp
  violation_convergence_test.cpp
  model_conversion_test.cpp
  robot_model_test.cpp
  urdf_model_test.cpp
  whole_body_ik_test.cpp
  whole_body_output_test.cpp
)
# The regeneration test runs the converter with the arguments models/CMakeLists.txt uses.
set(quoted_args ${PEDILAB_UT_MU2_CONVERTER_ARGS})
list(TRANSFORM quoted_args PREPEND "'")
list(TRANSFORM quoted_args APPEND "'")
list(JOIN quoted_args " " converter_args)
target_compile_definitions(wholebody_tests PRIVATE
  PEDILAB_ZTK2MJCF="$<TARGET_FILE:pedilab-ztk2mjcf>"
  PEDILAB_UT_MU2_CONVERTER_ARGS="${converter_args}")
target_link_libraries(wholebody_tests PRIVATE pedilab_ztk)
add_dependencies(wholebody_tests pedilab-ztk2mjcf)

pedilab_bench_sources(whole_body_bench.cpp)
