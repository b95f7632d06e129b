#include "planners/adaptive/candidate_score.hpp"

#include <algorithm>
#include <cmath>

#include "planners/adaptive/support_margin.hpp"
#include "planners/adaptive/weight_family.hpp"

namespace pedilab {

CandidateScore score_candidate(double goal_cost, double margin, const AdaptiveOptions& options) {
  const double shortfall = std::max(0.0, options.required_margin - margin);
  return {goal_cost, margin, goal_cost + options.tradeoff * shortfall};
}

CandidateScore score_plan(const IntervalPlan& plan, const PlannerSettings& settings, const AdaptiveOptions& options) {
  double squared_miss = 0.0;
  PlanarExponentialZmp zmp;
  zmp.rate = plan.command.beta * plan.omega;
  for (int a = 0; a < 2; ++a) {
    const AxisPlan& axis = plan.axes[static_cast<std::size_t>(a)];
    squared_miss += squared_goal_miss(axis.problem, plan.command.weights[static_cast<std::size_t>(a)], axis.planned);
    zmp.start(a) = axis.planned.zmp_start;
    zmp.target(a) = axis.planned.zmp_end;
  }
  const IntervalSupport support = interval_support(plan, settings);
  std::array<std::optional<double>, 2> entries;
  if (support.stepping) {
    for (std::size_t a = 0; a < 2; ++a) entries[a] = plan.axes[a].trajectory.first_entry(support.sole_ranges[a]);
  }
  return score_candidate(std::sqrt(squared_miss),
                         predicted_support_margin(zmp, support, lift_off_from_entries(support, entries)), options);
}

}  // namespace pedilab
