#pragma once
// What the spline-ZMP tests share: the registered planners of that family, walks planned with
// them, the problem a plan was solved from, the knots its trajectory went through, and the region
// the formulation imposes at each time (shrunk by the margin).

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "baselines/spline/spline_zmp_problem.hpp"
#include "core/planning/plan_sequence.hpp"
#include "experiments/registry/default_registries.hpp"
#include "tests/baselines/forward_walk.hpp"
#include "tests/support/registry_cases.hpp"
#include "tests/support/robot_settings.hpp"

namespace pedilab::test {

inline std::vector<std::string> spline_planners() {
  return planners_where([](const PlannerTraits& t) { return t.family == "spline-nlp"; });
}

inline SplineZmpOptions spline_options(const std::string& planner, const OptionValues& overrides = {}) {
  return spline_zmp_options_schema().build(default_registries().planners.at(planner).options.resolve(overrides));
}

inline std::vector<IntervalPlan> plan_walk(const std::string& planner, const std::vector<StepCommand>& commands,
                                           const PlannerState& start = standing_start(),
                                           const OptionValues& overrides = {},
                                           const PlannerSettings& settings = robot_planner_settings()) {
  const auto p = default_registries().planners.create(planner, settings, overrides);
  auto ws = p->make_workspace();
  std::vector<IntervalPlan> plans;
  plan_sequence(*p, *ws, start, commands, plans);
  return plans;
}

// The knots a plan's trajectory went through: each piece starts at one, the last is zmp(T).
inline SplineVariables knots_of(const IntervalPlan& plan) {
  SplineVariables p;
  for (int a = 0; a < 2; ++a) {
    const AxisPlan& axis = plan.axes[static_cast<std::size_t>(a)];
    for (int k = 0; k < kSplineSegments; ++k) {
      p(a * kSplineKnots + k) = axis.trajectory.pieces()[static_cast<std::size_t>(k)].zmp_poly[0];
    }
    p(a * kSplineKnots + kSplineSegments) = axis.planned.zmp_end;
  }
  return p;
}

inline std::unique_ptr<SplineZmpProblem> problem_of(const IntervalPlan& plan, const SplineZmpOptions& options) {
  auto problem = std::make_unique<SplineZmpProblem>();
  pose_spline_problem(plan, robot_planner_settings().sole, options, *problem);
  return problem;
}

// The region the formulation holds the ZMP in around time t, before shrinking: the hull of both
// soles up to the last double-support sample, the support sole from the first single-support
// sample on (between those two samples the hull, the larger, bounds the spline).
inline SupportRegion formulation_region(const IntervalPlan& plan, const SplineZmpProblem& problem, double t) {
  const SoleGeometry& sole = robot_planner_settings().sole;
  const double single_from = problem.first_single_sample * problem.basis.h / kSamplesPerSegment;
  if (plan.command.foot != StepFoot::Stay && t >= single_from - 1e-12) {
    return sole_region(plan.start.feet, other_foot(plan.command.foot), sole);
  }
  return double_support_region(plan.start.feet, sole);
}

// The least of (distance inside the formulation's region - margin) over [0, T], every 0.1 ms:
// >= 0 where the trajectory keeps the margin, < 0 by how much it loses it between samples.
inline double least_margin_slack(const IntervalPlan& plan, const SplineZmpProblem& problem, double margin) {
  const int steps = static_cast<int>(std::ceil(plan.T / 1e-4));
  double least = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= steps; ++i) {
    const double t = plan.T * i / steps;
    least = std::min(least, formulation_region(plan, problem, t).signed_distance(plan.sample(t).zmp) - margin);
  }
  return least;
}

}  // namespace pedilab::test
