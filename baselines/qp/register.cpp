// Registration of the QP baselines: the LDLT cross-check of bcr's problem, qp-box (the relaxed QP
// with the ZMP ends boxed in) and nlp-qp (the spline-ZMP QP by the dense active-set solver).
#include "baselines/register.hpp"

#include "baselines/common/backend_registration.hpp"
#include "baselines/common/baseline_traits.hpp"
#include "baselines/qp/box_qp_planner.hpp"
#include "baselines/qp/kkt_ldlt_backend.hpp"
#include "baselines/qp/qp_spline_backend.hpp"

namespace pedilab {

void register_qp_solvers(Registries& registries) {
  add_cross_check<KktLdltBackend>(
      registries, {.name = "qp-ldlt",
                   .description = "relaxed QP (16)-(20) as a generic equality QP, KKT system by Eigen LDLT",
                   .iterations = "",
                   .agreement = 1e-9,
                   .allocation_free = true});
}

void register_qp_planners(Registries& registries) {
  auto& planners = registries.planners;
  PlannerTraits box;
  box.family = "constrained-qp";
  box.reference = "Sugihara & Nakamura 2009's relaxed QP with the ZMP ends boxed into the support region (pedilab)";
  box.zmp_constraint = ZmpConstraintTrait{BoxQpOptions{}.margin, "margin", 0.0};
  box.allocation_free_when_warm = true;
  box.iterations = "active-set iterations";
  planners.add({"qp-box", "stepwise relaxed QP, ZMP ends held in the support region, active set on LDLT", box,
                box_qp_options_schema().descriptors(), typed_factory<BoxQpPlanner>(box_qp_options_schema())});


  // nlp-qp: the spline-ZMP QP by the project's dense active-set solver
  add_spline_planner<DenseQpSplineBackend>(registries,
                                           {.name = "nlp-qp",
                                            .solver = "dense Goldfarb-Idnani QP",
                                            .method = "dense Goldfarb-Idnani dual active set (baselines/qp/dense_qp.hpp)",
                                            .iterations = "active-set changes (rows added or dropped)",
                                            .allocation_free = true});
}

}  // namespace pedilab
