# An out-of-tree planner: its own CMake project, built against an installed pedilab, loaded by
#   pedilab run compare.yaml --out results/ramp      (the file's `plugins:` names the library)
#   pedilab plan <scenario> --plugin <build>/libramp_zmp_planner.so --planner ramp-zmp --out out
cmake_minimum_required(VERSION 3.25)
project(ramp_zmp_planner LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(pedilab CONFIG REQUIRED)

add_library(ramp_zmp_planner MODULE ramp_zmp_planner.cpp)
# The contract layer only: Eigen, fmt and pedilab's planner interface.
target_link_libraries(ramp_zmp_planner PRIVATE pedilab::planning)
# Only the two entry points are exported (PEDILAB_PLUGIN marks them visible).
set_target_properties(ramp_zmp_planner PROPERTIES CXX_VISIBILITY_PRESET hidden PREFIX "lib")
