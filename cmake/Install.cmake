# `cmake --install`: the libraries, their headers under include/pedilab/ (a consumer writes
# #include <pedilab/core/...>), the CLI, the robot data under share/pedilab/ (models/CMakeLists.txt)
# and the CMake package: find_package(pedilab CONFIG REQUIRED) gives the pedilab::<layer> targets.
include(CMakePackageConfigHelpers)

set(pedilab_libraries pedilab_planning pedilab_config pedilab_planners pedilab_baselines
  pedilab_ipopt pedilab_nlopt pedilab_ceres pedilab_registry pedilab_reports pedilab_experiments)
if(PEDILAB_WITH_MUJOCO)  # the robot layer and what is built on it
  list(APPEND pedilab_libraries pedilab_robot pedilab_robot_reports pedilab_render)
endif()
foreach(library IN LISTS pedilab_libraries)
  string(REPLACE "pedilab_" "" exported ${library})
  set_target_properties(${library} PROPERTIES EXPORT_NAME ${exported})
  add_library(pedilab::${exported} ALIAS ${library})
endforeach()
# The warning flags target is a link-only dependency of the static libraries: exported, never applied.
set_target_properties(pedilab_options PROPERTIES EXPORT_NAME build_options)
install(TARGETS ${pedilab_libraries} pedilab_options EXPORT pedilabTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# Without the robot layer its folders' headers are not installed (render_size.hpp is, for the
# render options every build parses).
set(robot_layer_folders "^$")
if(NOT PEDILAB_WITH_MUJOCO)
  set(robot_layer_folders "/(core/(robot|whole_body|driver)|reports/(whole_body|drive|render)|experiments/(whole_body|drive))(/|$)")
  install(FILES reports/render/render_size.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/pedilab/reports/render)
endif()
foreach(folder core planners baselines reports experiments)
  install(DIRECTORY ${folder} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/pedilab FILES_MATCHING PATTERN "*.hpp"
    REGEX "${robot_layer_folders}" EXCLUDE)
endforeach()
install(FILES ${PROJECT_BINARY_DIR}/generated/core/planning/pedilab_version.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/pedilab/core/planning)

set(config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/pedilab)
install(EXPORT pedilabTargets NAMESPACE pedilab:: DESTINATION ${config_dir})
configure_package_config_file(cmake/pedilabConfig.cmake.in ${PROJECT_BINARY_DIR}/pedilabConfig.cmake
  INSTALL_DESTINATION ${config_dir} PATH_VARS CMAKE_INSTALL_DATADIR)
# A plugin must match the loader's version exactly (core/planning/plugin.hpp).
write_basic_package_version_file(${PROJECT_BINARY_DIR}/pedilabConfigVersion.cmake COMPATIBILITY ExactVersion)
install(FILES ${PROJECT_BINARY_DIR}/pedilabConfig.cmake ${PROJECT_BINARY_DIR}/pedilabConfigVersion.cmake
  DESTINATION ${config_dir})
