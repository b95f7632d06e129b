#include "baselines/common/baseline_traits.hpp"

#include <utility>

#include "baselines/spline/spline_zmp_options.hpp"

namespace pedilab {

PlannerTraits cross_check_traits(double agreement, bool allocation_free, std::string iterations) {
  PlannerTraits t;
  t.family = kCrossCheckFamily;
  t.reference = "Sugihara & Nakamura 2009, the relaxed QP (16)-(20) solved generically";
  t.agreement_with_bcr = agreement;
  t.allocation_free_when_warm = allocation_free;
  t.iterations = std::move(iterations);
  return t;
}

PlannerTraits spline_nlp_traits(std::string solver, std::string iterations) {
  PlannerTraits t;
  t.family = "spline-nlp";
  t.reference = "spline-ZMP optimisation with the exact LIPM COM (as in Nishiwaki & Kagami 2002), support polygon "
                "shrunk by a margin at samples, the paper's goal terms, ZMP centring and smoothness; " +
                std::move(solver);
  // The region shrunk by the margin is imposed at 33 samples per interval; between them the ZMP
  // may cross a shrunk edge by a fraction of a millimetre (the cubic's bulge over a quarter
  // segment): measured 0.37 mm at most on the shipped scenarios with the defaults, the same for
  // all four solvers (spline_planner_test, against the region the formulation imposes at each
  // sample, every 0.1 ms).
  t.zmp_constraint = ZmpConstraintTrait{SplineZmpOptions{}.support_margin, "support_margin", 5e-4};
  t.iterations = std::move(iterations);
  return t;
}

std::string spline_nlp_description(const std::string& solver) {
  return "spline ZMP (9 knots/axis), exact LIPM COM, support polygon constraints, " + solver;
}

}  // namespace pedilab
