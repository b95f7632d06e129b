# The Python module's pytest suite, one CTest test per file, run by the interpreter the module
# was built for (Debian's /usr/bin/python3: the one with python3-numpy, -pytest, -scipy) with
# PYTHONPATH=build/python, as a user would import it.
foreach(name solve plan drive python_planner run examples)
  add_test(NAME python.${name}
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py)
  set_tests_properties(python.${name} PROPERTIES TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PEDILAB_EXE=$<TARGET_FILE:pedilab>;PEDILAB_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg")
endforeach()
