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
  mpc/cart_table_prediction.cpp
  mpc/footstep_schedule.cpp
  mpc/herdt_options.cpp
  mpc/herdt_planner.cpp
  mpc/herdt_qp.cpp
  mpc/horizon_qp.cpp
  mpc/mpc_options.cpp
  mpc/mpc_planner.cpp
  mpc/receding_horizon.cpp
  mpc/support_schedule.cpp
  preview/footstep_reference.cpp
  preview/preview_gains.cpp
  preview/preview_planner.cpp
  qp/box_qp.cpp
  qp/box_qp_planner.cpp
  qp/dense_qp.cpp
  qp/kkt_ldlt_backend.cpp
  qp/qp_spline_backend.cpp
  spline/spline_zmp_options.cpp
  spline/spline_zmp_problem.cpp
)
target_link_libraries(pedilab_baselines PUBLIC pedilab_planning PRIVATE pedilab_options)

# pedilab_baseline_backend(<name> <WITH option> SOURCES ... LIBRARIES ...)
function(pedilab_baseline_backend name enabled)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "" "SOURCES;LIBRARIES")
  if(${enabled})
    add_library(pedilab_${name} ${arg_SOURCES})
    target_link_libraries(pedilab_${name} PUBLIC pedilab_baselines PRIVATE ${arg_LIBRARIES} pedilab_options)
  else()
    add_library(pedilab_${name} ${name}/${name}_unavailable.cpp)
    target_link_libraries(pedilab_${name} PUBLIC pedilab_planning PRIVATE pedilab_options)
  endif()
endfunction()

pedilab_baseline_backend(ipopt PEDILAB_WITH_IPOPT
  SOURCES ipopt/ipopt_session.cpp ipopt/ipopt_relaxed_backend.cpp ipopt/ipopt_spline_backend.cpp
  LIBRARIES PkgConfig::IPOPT)
pedilab_baseline_backend(nlopt PEDILAB_WITH_NLOPT
  SOURCES nlopt/nlopt_status.cpp nlopt/nlopt_relaxed_backend.cpp nlopt/nlopt_spline_backend.cpp
  LIBRARIES NLopt::nlopt)
pedilab_baseline_backend(ceres PEDILAB_WITH_CERES
  SOURCES ceres/ceres_status.cpp ceres/ceres_relaxed_backend.cpp ceres/ceres_spline_backend.cpp
  LIBRARIES Ceres::ceres)
