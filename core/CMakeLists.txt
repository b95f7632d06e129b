# core/: what every planner shares, in three layers that follow the dependency direction, each
# with only what it needs:
#   pedilab_planning  the LIPM maths, the planner contract and registry, support geometry, plan
#                     metrics, CSV (Eigen and fmt only): enough to write or run a planner;
#   pedilab_config    configuration files: option readers, robot.yaml and the planner settings it
#                     gives (yaml-cpp);
#   pedilab_robot     the robot model, whole-body IK, inverse dynamics and the driver (MuJoCo;
#                     only with PEDILAB_WITH_MUJOCO).
# Each subfolder adds its sources to its layer's library.
add_library(pedilab_planning)
target_include_directories(pedilab_planning PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  # Installed: a consumer writes <pedilab/core/...>; pedilab's own headers include "core/...".
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/pedilab>)
target_link_libraries(pedilab_planning PUBLIC Eigen3::Eigen fmt::fmt PRIVATE pedilab_options)
# A plugin (a shared library) links the contract layer into itself.
set_target_properties(pedilab_planning PROPERTIES POSITION_INDEPENDENT_CODE ON)
configure_file(planning/pedilab_version.hpp.in ${PROJECT_BINARY_DIR}/generated/core/planning/pedilab_version.hpp @ONLY)
target_include_directories(pedilab_planning PUBLIC $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>)
# Eigen refuses to allocate while Eigen::internal::set_is_malloc_allowed(false) is in force: the
# tests use it to prove hot paths allocation-free. The check costs one branch per allocation.
target_compile_definitions(pedilab_planning PUBLIC EIGEN_RUNTIME_NO_MALLOC)

add_library(pedilab_config)
# yaml-cpp appears in the readers' interface (YAML::Node).
target_link_libraries(pedilab_config PUBLIC pedilab_planning yaml-cpp PRIVATE pedilab_options)

add_subdirectory(csv)
add_subdirectory(geometry)
add_subdirectory(lipm)
add_subdirectory(metrics)
add_subdirectory(planning)
add_subdirectory(stabiliser)
add_subdirectory(stepping)
add_subdirectory(config)

if(PEDILAB_WITH_MUJOCO)
  add_library(pedilab_robot)
  # MuJoCo's types appear in the robot model's interface.
  target_link_libraries(pedilab_robot PUBLIC pedilab_config mujoco::mujoco PRIVATE pedilab_options)
  add_subdirectory(robot)
  add_subdirectory(whole_body)
  add_subdirectory(driver)
endif()
