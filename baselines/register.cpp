// Registration of the backend-free baselines by name, with their traits and options.
#include "baselines/register.hpp"

#include "baselines/common/backend_registration.hpp"
#include "baselines/common/baseline_traits.hpp"
#include "baselines/dcm/dcm_options.hpp"
#include "baselines/dcm/dcm_planner.hpp"
#include "baselines/mpc/herdt_planner.hpp"
#include "baselines/mpc/mpc_planner.hpp"
#include "baselines/preview/preview_planner.hpp"
#include "baselines/qp/box_qp_planner.hpp"
#include "baselines/qp/kkt_ldlt_backend.hpp"
#include "baselines/qp/qp_spline_backend.hpp"

namespace pedilab {

void register_baseline_solvers(Registries& registries) {
  add_cross_check<KktLdltBackend>(
      registries, {.name = "qp-ldlt",
                   .description = "relaxed QP (16)-(20) as a generic equality QP, KKT system by Eigen LDLT",
                   .iterations = "",
                   .agreement = 1e-9,
                   .allocation_free = true});
}

void register_baseline_planners(Registries& registries) {
  auto& planners = registries.planners;

  PlannerTraits box;
  box.family = PlannerFamily::ConstrainedQp;
  box.reference = "Sugihara & Nakamura 2009's relaxed QP with the ZMP ends boxed into the support region (pedilab)";
  box.zmp_constraint = ZmpConstraintTrait{BoxQpOptions{}.margin, "margin", 0.0};
  box.allocation_free_when_warm = true;
  box.iterations = "active-set iterations";
  planners.add({"qp-box", "stepwise relaxed QP, ZMP ends held in the support region, active set on LDLT", box,
                box_qp_options_schema().descriptors(), typed_factory<BoxQpPlanner>(box_qp_options_schema())});

  // ---- nlp-qp: the same spline-ZMP QP by the project's dense active-set solver ----
  add_spline_planner<DenseQpSplineBackend>(registries,
                                           {.name = "nlp-qp",
                                            .solver = "dense Goldfarb-Idnani QP",
                                            .method = "dense Goldfarb-Idnani dual active set (baselines/qp/dense_qp.hpp)",
                                            .iterations = "active-set changes (rows added or dropped)",
                                            .allocation_free = true});

  PlannerTraits preview;
  preview.family = PlannerFamily::Preview;
  preview.reference = "Kajita et al. 2003, ZMP preview control of the cart-table model with Katayama et al. 1985's "
                      "integral action, run continuously across the intervals: the cart-table state carried "
                      "over the seams, the servo's last jerk reconstructed there";
  preview.allocation_free_when_warm = true;
  planners.add({"preview", "Kajita 2003 ZMP preview control, cart-table, dt 5 ms, preview 1.6 s, continuous across "
                "intervals", preview,
                preview_options_schema().descriptors(), typed_factory<PreviewPlanner>(preview_options_schema())});

  // ---- mpc: linear MPC of the cart-table model (baselines/mpc) ----
  PlannerTraits mpc;
  mpc.family = PlannerFamily::Mpc;
  mpc.reference = "Wieber 2006, ZMP-tracking MPC: receding-horizon QP over piecewise-constant COM jerk, hard ZMP "
                  "support-polygon constraints at the samples; footsteps fixed by the commands, the horizon "
                  "re-seeded at each interval's reached state";
  // Between the 0.1 s samples the cubic ZMP may bulge toward an edge the samples respect: measured
  // 0.17 mm at most on the shipped scenarios (0 with the defaults, whose polygons never bind; 0.17
  // with Herdt's velocity tracking driving the ZMP onto the edges; mpc_planner_test).
  mpc.zmp_constraint = ZmpConstraintTrait{MpcOptions{}.margin, "margin", 5e-4};
  mpc.allocation_free_when_warm = true;
  mpc.iterations = "active-set iterations (rows added or dropped), summed over the interval's horizon QPs";
  planners.add({"mpc", "Wieber 2006 ZMP-tracking MPC with fixed footsteps, cart-table jerk, 16 x 0.1 s, ZMP in the "
                "support polygons",
                mpc, mpc_options_schema().descriptors(), typed_factory<MpcPlanner>(mpc_options_schema())});

  // ---- mpc-herdt: the same model with the footsteps in the QP (baselines/mpc/herdt_*) ----
  PlannerTraits herdt;
  herdt.family = PlannerFamily::Mpc;
  herdt.reference = "Herdt, Diedam, Wieber, Dimitrov, Mombaur, Diehl 2010 (Advanced Robotics): receding-horizon QP "
                    "over COM jerk and the landings in the horizon, COM velocity reference (from the step commands), "
                    "ZMP near the chosen feet and in their soles, each landing in a kinematic rectangle of the "
                    "support foot; stepwise, double support with a sliding sole, no yaw";
  herdt.zmp_constraint = ZmpConstraintTrait{HerdtOptions{}.margin, "margin", 5e-4};
  herdt.chooses_footsteps = true;
  herdt.turns = false;  // its footstep variables live in world-aligned reach boxes (herdt_planner.hpp)
  herdt.allocation_free_when_warm = true;
  herdt.iterations = "active-set iterations (rows added or dropped), summed over the interval's horizon QPs";
  planners.add({"mpc-herdt", "Herdt 2010 MPC with automatic footstep placement: velocity reference, landings in the "
                "QP within the leg's reach, cart-table jerk, 16 x 0.1 s",
                herdt, herdt_options_schema().descriptors(), typed_factory<HerdtPlanner>(herdt_options_schema())});

  // ---- dcm: divergent component of motion (baselines/dcm) ----
  PlannerTraits dcm;
  dcm.family = PlannerFamily::Dcm;
  dcm.reference = "Englsberger et al. 2015, DCM with continuous double support (IROS 2014); planar (eCMP = VRP = "
                  "ZMP, the LIPM height constant per interval), the double support at each interval's start; no "
                  "ZMP constraint";
  dcm.allocation_free_when_warm = true;
  planners.add({"dcm", "Englsberger 2015 DCM: VRP at the sole centres, end-of-step DCMs backwards, cubic DCM blends",
                dcm, dcm_options_schema().descriptors(), typed_factory<DcmPlanner>(dcm_options_schema())});
}

}  // namespace pedilab
