// The Ceres baselines' registrations: the paper's relaxed QP posed to Ceres (a cross-check) and
// the spline-ZMP planner on Ceres.
#include "baselines/register.hpp"

#include "baselines/common/baseline_traits.hpp"
#include "baselines/ceres/ceres_interval_solver.hpp"
#include "baselines/ceres/ceres_spline_planner.hpp"
#include "baselines/spline/spline_zmp_options.hpp"

namespace pedilab {

void register_ceres_solvers(Registries& registries) {
  registries.solvers.add({"ceres", "relaxed QP (16)-(20) as least squares on D xi = s, solved by Ceres",
                          cross_check_traits(1e-6, false, "Ceres trust-region steps"), {}, plain_factory<CeresIntervalSolver>()});
}

void register_ceres_planners(Registries& registries) {
  registries.planners.add({"nls-ceres", spline_nlp_description("Ceres in an augmented Lagrangian"),
                           spline_nlp_traits("Ceres least squares in an augmented Lagrangian",
                                      "Ceres trust-region steps, summed over the semismooth Newton steps and "
                                      "augmented-Lagrangian rounds"),
                           spline_zmp_options_schema().descriptors(),
                           typed_factory<CeresSplinePlanner>(spline_zmp_options_schema())});
}

}  // namespace pedilab
