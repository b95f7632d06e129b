// The NLopt baselines' registrations: the paper's relaxed QP posed to NLopt (a cross-check) and
// the spline-ZMP planner on NLopt.
#include "baselines/register.hpp"

#include "baselines/common/baseline_traits.hpp"
#include "baselines/nlopt/nlopt_interval_solver.hpp"
#include "baselines/nlopt/nlopt_spline_planner.hpp"
#include "baselines/spline/spline_zmp_options.hpp"

namespace pedilab {

void register_nlopt_solvers(Registries& registries) {
  registries.solvers.add({"nlopt", "relaxed QP (16)-(20) posed to NLopt SLSQP, analytic gradients",
                          cross_check_traits(1e-6, false, "SLSQP objective evaluations"), {}, plain_factory<NloptIntervalSolver>()});
}

void register_nlopt_planners(Registries& registries) {
  registries.planners.add({"nlp-nlopt", spline_nlp_description("SLSQP"),
                           spline_nlp_traits("NLopt SLSQP", "SLSQP objective evaluations"),
                           spline_zmp_options_schema().descriptors(),
                           typed_factory<NloptSplinePlanner>(spline_zmp_options_schema())});
}

}  // namespace pedilab
