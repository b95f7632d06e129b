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
  // The ends are where the shipped scenarios stop solving (tests/conformance/option_range_test.cpp):
  // from a 30 mm margin (UT-mu2's 69 mm wide sole keeps 9 mm, the humanoid's 114 mm one 54 mm) and
  // with a lift deadline at 0.25 T or earlier, no ZMP ends meet the boxes, the deadline and the
  // capture point together in any of them (docs/planners.md, "The planners").
  s.real("margin", &BoxQpOptions::margin, {.lower = 0.0, .upper = 0.025, .unit = "m", .doc = "kept from every sole edge"});
  s.real("lift_deadline_share", &BoxQpOptions::lift_deadline_share,
         {.lower = 0.3, .upper = 1.0, .doc = "L/R steps: share of T by which the ZMP must be inside the support sole"});
  return s;
}

namespace {

// Whether some xZ0 in `start` and xZT in `end` put E xZ0 + (1 - E) xZT inside `end` as well.
bool can_enter(const Range& start, const Range& end, double E) {
  const Range reach{E * start.lower + (1.0 - E) * end.lower, E * start.upper + (1.0 - E) * end.upper};
  return reach.lower <= end.upper && end.lower <= reach.upper;
}

// The capture point at T as a row on the ZMP ends: x(T) + v(T)/w = L xi0 + c . [xZ0, xZT] with
// L = e^{wT}, E = e^{-beta w T}, xi0 = x0 + v0/w, c = [-(L - E)/(1 + beta), 1 - L + (L - E)/(1 + beta)]
// (from the general solution, x + x'/w = 2 C1 e^{wt} - (xZT - xZ0)/(1 + beta) e^{-beta w t} + xZT;
// exact for every beta, the resonant 1/(beta^2 - 1) cancels in it).
struct CaptureRow {
  Eigen::Vector2d coefficients;
  double growth = 0.0;  // L
};

CaptureRow capture_row(const IntervalPlan& plan) {
  const double L = std::exp(plan.omega * plan.T);
  const double E = std::exp(-plan.command.beta * plan.omega * plan.T);
  const double share = (L - E) / (1.0 + plan.command.beta);
  return {{-share, 1.0 - L + share}, L};
}

// free: the relaxed QP's own xi = [xZ0, xZT, xGT, vT/w] without rows, per axis.
std::array<ZmpEndConstraints, 2> end_constraints(const IntervalPlan& plan,
                                                 const std::array<Eigen::Vector4d, 2>& free,
                                                 const SoleGeometry& sole, const BoxQpOptions& options) {
  const StepCommand& c = plan.command;
  const Feet& feet = plan.start.feet;
  const Eigen::Vector2d free_start(free[0](0), free[1](0));
  const Eigen::Vector2d free_end(free[0](1), free[1](1));
  SupportBox start = double_support_box_containing(feet, sole, free_start);
  SupportBox end = double_support_box_containing(feet, sole, free_end);
  double entry_weight = 0.0;  // E = e^{-beta w t_e}: zmp(t_e) = E xZ0 + (1 - E) xZT
  const bool stepping = c.foot != StepFoot::Stay;
  if (stepping) {
    end = sole_box(feet, other_foot(c.foot), sole);
    entry_weight = std::exp(-c.beta * plan.omega * options.lift_deadline_share * plan.T);
    // A start box the ZMP cannot enter the support sole from by t_e would make the rows
    // infeasible; the inscribed box always can (it spans the support sole on one axis and
    // overlaps it on the other).
    if (!can_enter(start.x, end.x, entry_weight) || !can_enter(start.y, end.y, entry_weight)) {
      start = double_support_box(feet, sole);
    }
  }
  start = shrink(start, options.margin);
  end = shrink(end, options.margin);
  const CaptureRow capture = capture_row(plan);
  std::array<ZmpEndConstraints, 2> rows;
  for (int a = 0; a < 2; ++a) {
    ZmpEndConstraints& r = rows[static_cast<std::size_t>(a)];
    r.add({1.0, 0.0}, start.axis(a));
    r.add({0.0, 1.0}, end.axis(a));
    if (stepping) r.add({entry_weight, 1.0 - entry_weight}, end.axis(a));
    // The capture point no farther from the goal's (dxGT + dvT/w) than the relaxed QP's own
    // (evaluated as the row is, so that the relaxed QP's ends satisfy it exactly).
    const IntervalProblem& p = plan.axes[static_cast<std::size_t>(a)].problem;
    const double goal = p.desired.com_end + p.desired.velocity_end / plan.omega -
                        capture.growth * (p.initial.position + p.initial.velocity / plan.omega);
    const double relaxed = capture.coefficients.dot(free[static_cast<std::size_t>(a)].head<2>());
    r.add(capture.coefficients, {std::min(relaxed, 2.0 * goal - relaxed), std::max(relaxed, 2.0 * goal - relaxed)});
  }
  return rows;
}

// The fallback of the capture-point row (the last of `rows`) where the goal's cannot hold with the
// support boxes: the capture point inside the landed feet's support (the box in their hull that
// holds the relaxed QP's own capture point if the hull does), shrunk by `margin`; from there the
// next interval can hold the COM over the feet.
ZmpEndConstraints capture_in_support(const IntervalPlan& plan, int axis, const ZmpEndConstraints& rows,
                                     const std::array<Eigen::Vector4d, 2>& free, const SoleGeometry& sole,
                                     double margin) {
  const Eigen::Vector2d free_capture(free[0](2) + free[0](3), free[1](2) + free[1](3));
  const SupportBox landed = shrink(
      double_support_box_containing(plan.feet_end, sole, free_capture),
      margin);
  const IntervalProblem& p = plan.axes[static_cast<std::size_t>(axis)].problem;
  const double grown = capture_row(plan).growth * (p.initial.position + p.initial.velocity / plan.omega);
  ZmpEndConstraints out = rows;
  out.rows[static_cast<std::size_t>(out.count - 1)].range = {landed.axis(axis).lower - grown, landed.axis(axis).upper - grown};
  return out;
}

}  // namespace

void BoxQpPlanner::plan_axes(const PlanRequest&, PlannerWorkspace&, IntervalPlan& out) const {
  std::array<RelaxedProblem, 2> relaxed;
  std::array<Eigen::Vector4d, 2> free;
  for (std::size_t a = 0; a < 2; ++a) {
    pose_relaxed_problem(out.axes[a].problem, relaxed[a]);
    BoxQpResult unconstrained;
    solve_box_qp(relaxed[a], ZmpEndConstraints{}, 0, unconstrained);
    free[a] = unconstrained.xi;
  }
  const std::array<ZmpEndConstraints, 2> rows = end_constraints(out, free, settings().sole, options_);
  PlanDiagnostics& diagnostics = out.diagnostics;
  diagnostics.detail = "active set on KKT LDLT";
  for (int a = 0; a < 2; ++a) {
    AxisPlan& axis = out.axes[static_cast<std::size_t>(a)];
    BoxQpResult result;
    solve_box_qp(relaxed[static_cast<std::size_t>(a)], rows[static_cast<std::size_t>(a)],
                 settings().solver.max_iterations, result);
    if (result.status == SolveStatus::Infeasible) {
      const int iterations = result.iterations;
      solve_box_qp(relaxed[static_cast<std::size_t>(a)],
                   capture_in_support(out, a, rows[static_cast<std::size_t>(a)], free, settings().sole, options_.margin),
                   settings().solver.max_iterations, result);
      result.iterations += iterations;
    }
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
      diagnostics.detail = status == SolveStatus::Infeasible
                               ? (a == 0 ? "x: no ZMP ends meet the support boxes, the lift deadline and the capture point"
                                         : "y: no ZMP ends meet the support boxes, the lift deadline and the capture point")
                               : to_string(status);
    }
  }
}

}  // namespace pedilab
