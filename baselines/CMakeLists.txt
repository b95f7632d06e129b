# baselines/: the comparison planners, all behind the contracts of core/ (never including anything
# from planners/). pedilab_baselines holds those that need no solver library beyond Eigen; each
# optional backend is its own library, which a build without the backend (PEDILAB_WITH_<X>=OFF)
# replaces by one that lists its planners' names as unavailable.
add_library(pedilab_baselines
  register.cpp
  common/baseline_traits.cpp
  common/solve_outcome.cpp
  common/support_boxes.cpp
  dcm/dcm_blend.cpp
  dcm/dcm_options.cpp
  dcm/dcm_planner.cpp
  dcm/dcm_reference.cpp
  dcm/register.cpp
  mpc/cart_table_prediction.cpp
  mpc/footstep_schedule.cpp
  mpc/herdt_options.cpp
  mpc/herdt_planner.cpp
  mpc/herdt_qp.cpp
  mpc/horizon_qp.cpp
  mpc/mpc_options.cpp
  mpc/mpc_planner.cpp
  mpc/receding_horizon.cpp
  mpc/register.cpp
  mpc/support_schedule.cpp
  preview/footstep_reference.cpp
  preview/preview_gains.cpp
  preview/preview_planner.cpp
  preview/register.cpp
  qp/box_qp.cpp
  qp/box_qp_planner.cpp
  qp/dense_qp.cpp
  qp/kkt_ldlt_backend.cpp
  qp/qp_spline_backend.cpp
  qp/register.cpp
  spline/spline_zmp_options.cpp
  spline/spline_zmp_problem.cpp
)
target_link_libraries(pedilab_baselines PUBLIC pedilab_planning PRIVATE pedilab_options)

# pedilab_baseline_backend(<name> <WITH option> LIBRARY <what it needs> PACKAGE <Debian package>
#   SOLVERS <names> PLANNERS <names> SOURCES <files> LIBRARIES <targets>)
# One optional backend: its library from SOURCES, which define register_<name>_solvers and
# register_<name>_planners (baselines/register.hpp). Configured out, the library is generated
# instead (common/backend_unavailable.cpp.in): it registers the same SOLVERS and PLANNERS names as
# unavailable, saying which option and package would build them.
# Either way the name joins the global PEDILAB_BASELINE_BACKENDS, from which the registries'
# assembly calls each one's registration (experiments/registry/CMakeLists.txt).
function(pedilab_baseline_backend name enabled)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "LIBRARY;PACKAGE" "SOLVERS;PLANNERS;SOURCES;LIBRARIES")
  set_property(GLOBAL APPEND PROPERTY PEDILAB_BASELINE_BACKENDS ${name})
  if(${enabled})
    add_library(pedilab_${name} ${arg_SOURCES})
    target_link_libraries(pedilab_${name} PUBLIC pedilab_baselines PRIVATE ${arg_LIBRARIES} pedilab_options)
  else()
    set(backend ${name})
    set(option ${enabled})
    set(library "${arg_LIBRARY}")
    set(package "${arg_PACKAGE}")
    list(TRANSFORM arg_SOLVERS REPLACE "(.+)" "\"\\1\"" OUTPUT_VARIABLE quoted_solvers)
    list(TRANSFORM arg_PLANNERS REPLACE "(.+)" "\"\\1\"" OUTPUT_VARIABLE quoted_planners)
    list(JOIN quoted_solvers ", " solver_names)
    list(JOIN quoted_planners ", " planner_names)
    set(generated ${CMAKE_CURRENT_BINARY_DIR}/generated/${name}_unavailable.cpp)
    configure_file(common/backend_unavailable.cpp.in ${generated} @ONLY)
    add_library(pedilab_${name} ${generated})
    target_link_libraries(pedilab_${name} PUBLIC pedilab_planning PRIVATE pedilab_options)
  endif()
endfunction()

pedilab_baseline_backend(ipopt PEDILAB_WITH_IPOPT LIBRARY Ipopt PACKAGE coinor-libipopt-dev
  SOLVERS ipopt PLANNERS nlp-ipopt
  SOURCES ipopt/ipopt_session.cpp ipopt/ipopt_relaxed_backend.cpp ipopt/ipopt_spline_backend.cpp
  LIBRARIES PkgConfig::IPOPT)
pedilab_baseline_backend(nlopt PEDILAB_WITH_NLOPT LIBRARY NLopt PACKAGE libnlopt-cxx-dev
  SOLVERS nlopt PLANNERS nlp-nlopt
  SOURCES nlopt/nlopt_status.cpp nlopt/nlopt_relaxed_backend.cpp nlopt/nlopt_spline_backend.cpp
  LIBRARIES NLopt::nlopt)
pedilab_baseline_backend(ceres PEDILAB_WITH_CERES LIBRARY Ceres PACKAGE libceres-dev
  SOLVERS ceres PLANNERS nls-ceres
  SOURCES ceres/ceres_status.cpp ceres/ceres_relaxed_backend.cpp ceres/ceres_spline_backend.cpp
  LIBRARIES Ceres::ceres)
