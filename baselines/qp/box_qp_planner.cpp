// qp-box: rows on the ZMP ends from the feet, the relaxed QP per axis under them, its exponential ZMP.
#include "baselines/qp/box_qp_planner.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "baselines/common/solve_outcome.hpp"
#include "baselines/common/support_boxes.hpp"
#include "baselines/qp/box_qp.hpp"

namespace pedilab {

OptionsSchema<BoxQpOptions> box_qp_options_schema() {
  OptionsSchema<BoxQpOptions> s;
  s.real("margin", &BoxQpOptions::margin, {.lower = 0.0, .upper = 0.03, .unit = "m", .doc = "kept from every sole edge"});
  s.real("lift_deadline_share", &BoxQpOptions::lift_deadline_share,
         {.lower = 0.05, .upper = 1.0, .doc = "L/R steps: share of T by which the ZMP must be inside the support sole"});
  return s;
}

namespace {

// Whether some xZ0 in `start` and xZT in `end` put E xZ0 + (1 - E) xZT inside `end` as well.
bool can_enter(const Range& start, const Range& end, double E) {
  const Range reach{E * start.lower + (1.0 - E) * end.lower, E * start.upper + (1.0 - E) * end.upper};
  return reach.lower <= end.upper && end.lower <= reach.upper;
}

// free: the ends [xZ0, xZT] the relaxed QP reaches without rows, per axis.
std::array<ZmpEndConstraints, 2> end_constraints(const IntervalPlan& plan,
                                                 const std::array<Eigen::Vector2d, 2>& free,
                                                 const SoleGeometry& sole, const BoxQpOptions& options) {
  const StepCommand& c = plan.command;
  const Eigen::Vector2d left = plan.start.feet.left.head<2>();
  const Eigen::Vector2d right = plan.start.feet.right.head<2>();
  const Eigen::Vector2d free_start(free[0](0), free[1](0));
  const Eigen::Vector2d free_end(free[0](1), free[1](1));
  SupportBox start = double_support_box_containing(left, right, sole, free_start);
  SupportBox end = double_support_box_containing(left, right, sole, free_end);
  double entry_weight = 0.0;  // E = e^{-beta w t_e}: zmp(t_e) = E xZ0 + (1 - E) xZT
  const bool stepping = c.foot != StepFoot::Stay;
  if (stepping) {
    end = sole_box(plan.start.feet.of(other_foot(c.foot)).head<2>(), sole);
    entry_weight = std::exp(-c.beta * plan.omega * options.lift_deadline_share * plan.T);
    // A start box the ZMP cannot enter the support sole from by t_e would make the rows
    // infeasible; the inscribed box always can (it spans the support sole on one axis and
    // overlaps it on the other).
    if (!can_enter(start.x, end.x, entry_weight) || !can_enter(start.y, end.y, entry_weight)) {
      start = double_support_box(left, right, sole);
    }
  }
  start = shrink(start, options.margin);
  end = shrink(end, options.margin);
  std::array<ZmpEndConstraints, 2> rows;
  for (int a = 0; a < 2; ++a) {
    ZmpEndConstraints& r = rows[static_cast<std::size_t>(a)];
    r.add({1.0, 0.0}, start.axis(a));
    r.add({0.0, 1.0}, end.axis(a));
    if (stepping) r.add({entry_weight, 1.0 - entry_weight}, end.axis(a));
  }
  return rows;
}

}  // namespace

void BoxQpPlanner::plan_axes(const PlanRequest&, PlannerWorkspace&, IntervalPlan& out) const {
  std::array<RelaxedProblem, 2> relaxed;
  std::array<Eigen::Vector2d, 2> free;
  for (std::size_t a = 0; a < 2; ++a) {
    pose_relaxed_problem(out.axes[a].problem, relaxed[a]);
    BoxQpResult unconstrained;
    solve_box_qp(relaxed[a], ZmpEndConstraints{}, 0, unconstrained);
    free[a] = unconstrained.xi.head<2>();
  }
  const std::array<ZmpEndConstraints, 2> rows = end_constraints(out, free, settings().sole, options_);
  PlanDiagnostics& diagnostics = out.diagnostics;
  diagnostics.detail = "active set on KKT LDLT";
  for (int a = 0; a < 2; ++a) {
    AxisPlan& axis = out.axes[static_cast<std::size_t>(a)];
    BoxQpResult result;
    solve_box_qp(relaxed[static_cast<std::size_t>(a)], rows[static_cast<std::size_t>(a)],
                 settings().solver.max_iterations, result);
    IntervalSolution solution;
    solution_from_xi(relaxed[static_cast<std::size_t>(a)], result.xi, solution);
    const bool finite = result.xi.allFinite() && std::isfinite(solution.C1) && std::isfinite(solution.C2);
    const SolveStatus status =
        classify_outcome(result.status, finite, result.violation, kRelaxedConstraintTolerance);
    axis.trajectory.set_exponential(axis.problem, solution);
    axis.planned = solution.boundary;
    diagnostics.iterations += result.iterations;
    diagnostics.constraint_violation = std::max(diagnostics.constraint_violation, result.violation);
    if (diagnostics.status == SolveStatus::Solved && status != SolveStatus::Solved) {
      diagnostics.status = status;  // keep the first failure
      diagnostics.detail = to_string(status);
    }
  }
}

}  // namespace pedilab
