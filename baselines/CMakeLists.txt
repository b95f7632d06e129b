# pedilab_baselines: generic QP, NLP (Ipopt, NLopt), least squares (Ceres) and preview control,
# all behind the contracts of core/. Never includes anything from planners/.
add_library(pedilab_baselines
  register.cpp
  common/solve_outcome.cpp
  qp/kkt_ldlt_solver.cpp
  ipopt/ipopt_session.cpp
  ipopt/ipopt_interval_solver.cpp
  nlopt/nlopt_status.cpp
  nlopt/nlopt_interval_solver.cpp
  ceres/ceres_status.cpp
  ceres/ceres_interval_solver.cpp
  ceres/ceres_spline_planner.cpp
  dcm/dcm_blend.cpp
  dcm/dcm_options.cpp
  dcm/dcm_planner.cpp
  dcm/dcm_reference.cpp
  common/support_boxes.cpp
  ipopt/ipopt_spline_planner.cpp
  nlopt/nlopt_spline_planner.cpp
  preview/footstep_reference.cpp
  preview/preview_gains.cpp
  preview/preview_planner.cpp
  qp/box_qp.cpp
  qp/box_qp_planner.cpp
  spline/spline_zmp_options.cpp
  spline/spline_zmp_problem.cpp
  qp/dense_qp.cpp
  qp/qp_spline_planner.cpp
  mpc/cart_table_prediction.cpp
  mpc/horizon_qp.cpp
  mpc/mpc_options.cpp
  mpc/mpc_planner.cpp
  mpc/support_schedule.cpp
)
target_link_libraries(pedilab_baselines
  PUBLIC pedilab_core
  PRIVATE pedilab_options PkgConfig::IPOPT NLopt::nlopt Ceres::ceres)
