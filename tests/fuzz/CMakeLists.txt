# Standalone build of the libFuzzer targets with clang (only the parser's sources, so CI does not
# build the whole project a third time):
#   cmake -S tests/fuzz -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ && cmake --build build-fuzz
#   build-fuzz/scenario_fuzzer -max_total_time=60 tests/fuzz/corpus
cmake_minimum_required(VERSION 3.25)
project(pedilab_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp 0.7 REQUIRED)
find_package(fmt 9 REQUIRED)
set(root ${CMAKE_CURRENT_SOURCE_DIR}/../..)
add_executable(scenario_fuzzer
  scenario_fuzzer.cpp
  ${root}/experiments/scenario/scenario.cpp
  ${root}/experiments/scenario/velocity_steps.cpp
  ${root}/core/config/yaml_reader.cpp
  ${root}/core/planning/state.cpp
)
target_include_directories(scenario_fuzzer PRIVATE ${root})
target_compile_options(scenario_fuzzer PRIVATE -g -O1 -fsanitize=fuzzer,address,undefined
  -fno-sanitize-recover=undefined)
target_link_options(scenario_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(scenario_fuzzer PRIVATE Eigen3::Eigen yaml-cpp fmt::fmt)
