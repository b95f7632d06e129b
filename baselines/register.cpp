// Registration of every baseline by name: the only place that knows the baselines' names.
#include "baselines/register.hpp"

#include "baselines/ceres/ceres_interval_solver.hpp"
#include "baselines/ceres/ceres_spline_planner.hpp"
#include "baselines/ipopt/ipopt_interval_solver.hpp"
#include "baselines/ipopt/ipopt_spline_planner.hpp"
#include "baselines/nlopt/nlopt_interval_solver.hpp"
#include "baselines/nlopt/nlopt_spline_planner.hpp"
#include "baselines/preview/preview_planner.hpp"
#include "baselines/qp/box_qp_planner.hpp"
#include "baselines/qp/kkt_ldlt_solver.hpp"

namespace pedilab {

void register_baseline_solvers(Registries& registries) {
  auto& solvers = registries.solvers;
  solvers.add("qp-ldlt", "relaxed QP (16)-(20) as a generic equality QP, KKT system by Eigen LDLT",
              [](const SolverSettings&) -> std::unique_ptr<const IntervalSolver> {
                return std::make_unique<KktLdltSolver>();
              });
  solvers.add("ipopt", "relaxed QP (16)-(20) posed to Ipopt (interior point, exact Hessian)",
              [](const SolverSettings& s) -> std::unique_ptr<const IntervalSolver> {
                return std::make_unique<IpoptIntervalSolver>(s);
              });
  solvers.add("nlopt", "relaxed QP (16)-(20) posed to NLopt SLSQP, analytic gradients",
              [](const SolverSettings& s) -> std::unique_ptr<const IntervalSolver> {
                return std::make_unique<NloptIntervalSolver>(s);
              });
  solvers.add("ceres", "relaxed QP (16)-(20) as least squares on D xi = s, solved by Ceres",
              [](const SolverSettings& s) -> std::unique_ptr<const IntervalSolver> {
                return std::make_unique<CeresIntervalSolver>(s);
              });
}

void register_baseline_planners(Registries& registries) {
  using Made = std::unique_ptr<const Planner>;
  auto& planners = registries.planners;
  planners.add("qp-box", "stepwise relaxed QP, ZMP ends held in the support region, active set on LDLT",
               [](const PlannerSettings& s) -> Made {
                 return std::make_unique<BoxQpPlanner>(s, BoxQpOptions{});
               });
  planners.add("nlp-ipopt", "spline ZMP (9 knots/axis), exact LIPM COM, support polygon constraints, Ipopt",
               [](const PlannerSettings& s) -> Made {
                 return std::make_unique<IpoptSplinePlanner>(s, SplineZmpOptions{});
               });
  planners.add("nlp-nlopt", "spline ZMP (9 knots/axis), exact LIPM COM, support polygon constraints, SLSQP",
               [](const PlannerSettings& s) -> Made {
                 return std::make_unique<NloptSplinePlanner>(s, SplineZmpOptions{});
               });
  planners.add("nls-ceres", "spline ZMP as bounded least squares (knots boxed in the support), Ceres",
               [](const PlannerSettings& s) -> Made {
                 return std::make_unique<CeresSplinePlanner>(s, SplineZmpOptions{});
               });
  planners.add("preview", "Kajita 2003 ZMP preview control, cart-table, dt 5 ms, preview 1.6 s",
               [](const PlannerSettings& s) -> Made {
                 return std::make_unique<PreviewPlanner>(s, PreviewOptions{});
               });
}

}  // namespace pedilab
