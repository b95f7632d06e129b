# The Python module `pedilab`: the C++ extension _pedilab (pybind11) and the small pure-Python
# package around it, laid out in build/python/pedilab/ so that PYTHONPATH=build/python imports it,
# and installed into <prefix>/${PEDILAB_PYTHON_INSTALL_DIR}/pedilab.
set(package_dir ${PROJECT_BINARY_DIR}/python/pedilab)

pybind11_add_module(_pedilab MODULE NO_EXTRAS
  module.cpp
  arguments.cpp
  json_convert.cpp
  solve_binding.cpp
  plan_binding.cpp
  drive_binding.cpp
  run_binding.cpp
  python_planner.cpp
  conformance_binding.cpp
  tables.cpp
)
# MPI first, as for the CLI (experiments/CMakeLists.txt: MUMPS's stub MPI symbols).
target_link_libraries(_pedilab PRIVATE $<$<BOOL:${PEDILAB_WITH_MPI}>:MPI::MPI_CXX> pedilab_experiments pedilab_options)
set_target_properties(_pedilab PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})

# The pure-Python part, copied into the package folder (again whenever a file changes).
set(package_files __init__.py _results.py planner.py)
foreach(file IN LISTS package_files)
  configure_file(pedilab/${file} ${package_dir}/${file} COPYONLY)
endforeach()

# Where the default robot is: the source tree's for the build tree; for the installed package the
# installed models, as a path relative to the package (the prefix may move).
execute_process(COMMAND ${Python3_EXECUTABLE} -c
  "import sysconfig; print(sysconfig.get_path('platlib', 'posix_prefix', vars={'base': '.', 'platbase': '.'}))"
  OUTPUT_VARIABLE python_site OUTPUT_STRIP_TRAILING_WHITESPACE)
# Debian's interpreter looks in dist-packages, not site-packages, under a prefix.
if(EXISTS /etc/debian_version)
  string(REPLACE "site-packages" "dist-packages" python_site "${python_site}")
endif()
string(REGEX REPLACE "^\\./" "" python_site "${python_site}")
set(PEDILAB_PYTHON_INSTALL_DIR "${python_site}" CACHE STRING "Where `cmake --install` puts the Python package, relative to the prefix")
set(PEDILAB_PYTHON_ROBOT "${PROJECT_SOURCE_DIR}/models/ut-mu2/robot.yaml")
set(PEDILAB_PYTHON_SCENARIOS "${PROJECT_SOURCE_DIR}/experiments/scenarios")
configure_file(pedilab/_paths.py.in ${package_dir}/_paths.py @ONLY)
file(RELATIVE_PATH PEDILAB_PYTHON_ROBOT "/prefix/${PEDILAB_PYTHON_INSTALL_DIR}/pedilab"
  "/prefix/${CMAKE_INSTALL_DATADIR}/pedilab/models/ut-mu2/robot.yaml")
set(PEDILAB_PYTHON_SCENARIOS "scenarios")  # the shipped scenarios, installed into the package
configure_file(pedilab/_paths.py.in ${CMAKE_CURRENT_BINARY_DIR}/installed/_paths.py @ONLY)

list(TRANSFORM package_files PREPEND ${package_dir}/)
install(TARGETS _pedilab LIBRARY DESTINATION ${PEDILAB_PYTHON_INSTALL_DIR}/pedilab)
install(FILES ${package_files} ${CMAKE_CURRENT_BINARY_DIR}/installed/_paths.py
  DESTINATION ${PEDILAB_PYTHON_INSTALL_DIR}/pedilab)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/experiments/scenarios/ DESTINATION ${PEDILAB_PYTHON_INSTALL_DIR}/pedilab/scenarios
  FILES_MATCHING PATTERN "*.yaml")

if(PEDILAB_BUILD_TESTS)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/python ${PROJECT_BINARY_DIR}/tests/python)
endif()
