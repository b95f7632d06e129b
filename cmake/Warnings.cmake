# Project-wide compile settings, applied through the pedilab_options interface target so that
# third-party code is never compiled with our warning flags.
add_library(pedilab_options INTERFACE)
target_compile_options(pedilab_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion)
# GCC 12 reports -Wrestrict inside libstdc++'s std::string at -O3 (GCC bug 105329), not in our code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(pedilab_options INTERFACE -Wno-restrict)
endif()
# GCC's -Wextra also flags C++20 designated initializers that leave members at their defaults
# (`{.lower = 0, .doc = "..."}` for an OptionRange), which is what they are for.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(pedilab_options INTERFACE -Wno-missing-field-initializers)
endif()
if(PEDILAB_WERROR)
  target_compile_options(pedilab_options INTERFACE -Werror)
endif()
if(PEDILAB_SANITIZE)
  target_compile_options(pedilab_options INTERFACE -fsanitize=address,undefined
    -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(pedilab_options INTERFACE -fsanitize=address,undefined)
endif()
# Without the robot layer nothing may include MuJoCo, even where its headers are installed: its
# main header is shadowed by one that stops the compiler.
if(NOT PEDILAB_WITH_MUJOCO)
  target_include_directories(pedilab_options INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/cmake/no-mujoco>)
endif()
