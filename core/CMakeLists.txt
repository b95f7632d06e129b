# pedilab_core: what every planner shares. Depends on nothing of the project.
# Each subfolder adds its own sources (and external dependencies) to this one library.
add_library(pedilab_core)
target_include_directories(pedilab_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pedilab_core PUBLIC Eigen3::Eigen fmt::fmt PRIVATE pedilab_options)
# Eigen refuses to allocate while Eigen::internal::set_is_malloc_allowed(false) is in force: the
# tests use it to prove hot paths allocation-free. The check costs one branch per allocation.
target_compile_definitions(pedilab_core PUBLIC EIGEN_RUNTIME_NO_MALLOC)

add_subdirectory(config)
add_subdirectory(csv)
add_subdirectory(geometry)
add_subdirectory(lipm)
add_subdirectory(metrics)
add_subdirectory(planning)
add_subdirectory(robot)
add_subdirectory(wholebody)
add_subdirectory(driver)
