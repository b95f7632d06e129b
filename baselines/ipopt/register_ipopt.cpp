// The Ipopt baselines' registrations: the paper's relaxed QP posed to Ipopt (a cross-check) and
// the spline-ZMP planner on Ipopt.
#include "baselines/register.hpp"

#include "baselines/common/baseline_traits.hpp"
#include "baselines/ipopt/ipopt_interval_solver.hpp"
#include "baselines/ipopt/ipopt_spline_planner.hpp"
#include "baselines/spline/spline_zmp_options.hpp"

namespace pedilab {

void register_ipopt_solvers(Registries& registries) {
  registries.solvers.add({"ipopt", "relaxed QP (16)-(20) posed to Ipopt (interior point, exact Hessian)",
                          cross_check_traits(1e-6, false, "Ipopt iterations"), {}, plain_factory<IpoptIntervalSolver>()});
}

void register_ipopt_planners(Registries& registries) {
  registries.planners.add({"nlp-ipopt", spline_nlp_description("Ipopt"),
                           spline_nlp_traits("Ipopt (interior point)", "Ipopt iterations"),
                           spline_zmp_options_schema().descriptors(),
                           typed_factory<IpoptSplinePlanner>(spline_zmp_options_schema())});
}

}  // namespace pedilab
