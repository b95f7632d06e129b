# pedilab_registry: the registries' assembly, every planner, interval solver, stabiliser and
# stepping layer of this build in one place (default_registries.hpp), plugin loading, and the
# readers of a robot's stabiliser and stepping choices. The CLI, the runner, the Python module and
# the tests that need the planner list link this, not the runner.
set(backend_registrations ${CMAKE_CURRENT_BINARY_DIR}/generated/backend_registrations.cpp)
get_property(backends GLOBAL PROPERTY PEDILAB_BASELINE_BACKENDS)
set(declarations "")
set(solver_calls "")
set(planner_calls "")
foreach(backend IN LISTS backends)
  string(APPEND declarations "void register_${backend}_solvers(Registries& registries);\n"
                             "void register_${backend}_planners(Registries& registries);\n")
  string(APPEND solver_calls "  register_${backend}_solvers(registries);\n")
  string(APPEND planner_calls "  register_${backend}_planners(registries);\n")
endforeach()
file(CONFIGURE OUTPUT ${backend_registrations} @ONLY CONTENT [=[
// Generated from the optional backends of baselines/CMakeLists.txt (pedilab_baseline_backend), in
// their order there; a backend configured out registers its names as unavailable. Do not edit.
#include "experiments/registry/backend_registrations.hpp"

namespace pedilab {

@declarations@
void register_backend_solvers(Registries& registries) {
@solver_calls@}

void register_backend_planners(Registries& registries) {
@planner_calls@}

}  // namespace pedilab
]=])

add_library(pedilab_registry
  default_registries.cpp
  stabiliser_options.cpp
  stepping_options.cpp
  ${backend_registrations}
)
target_link_libraries(pedilab_registry
  PUBLIC pedilab_config pedilab_planners pedilab_baselines PRIVATE pedilab_options ${CMAKE_DL_LIBS})
list(TRANSFORM backends PREPEND pedilab_ OUTPUT_VARIABLE backend_libraries)
target_link_libraries(pedilab_registry PUBLIC ${backend_libraries})
