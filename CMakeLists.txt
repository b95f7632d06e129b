cmake_minimum_required(VERSION 3.25)
project(pedilab VERSION 0.1.0 LANGUAGES CXX)

# pedilab: planner-comparison framework around Sugihara & Nakamura's boundary condition relaxation
# method. One library per folder; the dependency direction is core <- planners/baselines <- experiments.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PEDILAB_WERROR "Treat compiler warnings as errors" OFF)
option(PEDILAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PEDILAB_BUILD_TESTS "Build the GoogleTest suite" ON)
option(PEDILAB_BUILD_BENCHMARKS "Build pedilab-bench (Google Benchmark)" ON)
option(PEDILAB_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
option(PEDILAB_BUILD_PYTHON "Build the Python module pedilab (pybind11; python/)" ON)
# Optional backends: with one OFF the project builds without that dependency, its planners vanish
# from the registry (an experiment naming one skips it with a message) and its tests are skipped.
option(PEDILAB_WITH_IPOPT "Ipopt baselines (ipopt cross-check, nlp-ipopt)" ON)
option(PEDILAB_WITH_NLOPT "NLopt baselines (nlopt cross-check, nlp-nlopt)" ON)
option(PEDILAB_WITH_CERES "Ceres baselines (ceres cross-check, nls-ceres)" ON)
option(PEDILAB_WITH_MPI "MPI for `mpirun -np N pedilab run` (without it a run is one process)" ON)
# The robot layer (core/robot, core/whole_body, core/driver, reports/render): without it pedilab
# plans, solves and runs LIPM-level experiments; `drive`, `plan --whole-body` and the robot stages
# are refused or skipped with a message.
option(PEDILAB_WITH_MUJOCO "MuJoCo robot layer (model, whole-body IK, inverse dynamics, driver, rendering)" ON)

include(GNUInstallDirs)
include(cmake/Warnings.cmake)
include(cmake/Dependencies.cmake)
include(cmake/Python.cmake)
include(cmake/EntryList.cmake)

# The CLI and the benchmark land at the top of the build tree (build/pedilab, build/pedilab-bench).
set(PEDILAB_TOP_BINARY_DIR ${PROJECT_BINARY_DIR})

add_subdirectory(core)
add_subdirectory(planners)
add_subdirectory(baselines)
add_subdirectory(reports)
add_subdirectory(models)
add_subdirectory(experiments)
include(cmake/Install.cmake)

if(PEDILAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(PEDILAB_PYTHON_ENABLED)
  add_subdirectory(python)  # after tests: its pytest suite registers with CTest
endif()
