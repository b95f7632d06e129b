# The Python module (python/, PEDILAB_BUILD_PYTHON): pybind11 over Debian's /usr/bin/python3 (the
# interpreter whose python3-numpy, -scipy, -pytest the module and its tests use; a python3 earlier
# on PATH, e.g. pyenv's, sees none of them). Found here, before the libraries, because the module
# is a shared library linking the static layers: with it they are compiled position-independent.
set(PEDILAB_PYTHON_ENABLED OFF)
if(PEDILAB_BUILD_PYTHON AND PEDILAB_SANITIZE)
  # An instrumented extension cannot be loaded into an uninstrumented interpreter.
  message(STATUS "pedilab Python module: skipped in the sanitizer build")
elseif(PEDILAB_BUILD_PYTHON AND NOT PEDILAB_WITH_MUJOCO)
  # plan(whole_body=True), drive and run are built on the robot layer.
  message(STATUS "pedilab Python module: skipped without the robot layer (PEDILAB_WITH_MUJOCO=OFF)")
elseif(PEDILAB_BUILD_PYTHON)
  if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  if(Python3_FOUND)
    find_package(pybind11 CONFIG QUIET)
  endif()
  if(Python3_FOUND AND pybind11_FOUND)
    set(PEDILAB_PYTHON_ENABLED ON)
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
    # PIC without giving up inlining of global functions within their own file (GCC assumes any
    # of them may be interposed under -fPIC otherwise): the code stays as fast as the PIE default.
    add_compile_options(-fno-semantic-interposition)
    message(STATUS "pedilab Python module: ${Python3_EXECUTABLE} (${Python3_VERSION}), pybind11 ${pybind11_VERSION}")
  else()
    message(STATUS "pedilab Python module: skipped (needs python3-dev and pybind11-dev for ${Python3_EXECUTABLE})")
  endif()
endif()
