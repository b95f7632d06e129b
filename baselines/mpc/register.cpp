// Registration of the linear MPCs: Wieber 2006 (fixed footsteps) and Herdt 2010 (footsteps in the QP).
#include "baselines/register.hpp"

#include "baselines/mpc/herdt_planner.hpp"
#include "baselines/mpc/mpc_planner.hpp"

namespace pedilab {

void register_mpc_planners(Registries& registries) {
  auto& planners = registries.planners;
  // mpc: fixed footsteps
  PlannerTraits mpc;
  mpc.family = "mpc";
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

  // mpc-herdt: the same model with the footsteps in the QP (herdt_*)
  PlannerTraits herdt;
  herdt.family = "mpc";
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
}

}  // namespace pedilab
