#pragma once
// The score bcr-adaptive minimises over its candidate weights, per interval:
//   score = goal cost + tradeoff * max(0, required_margin - margin)
// goal cost: sqrt of both axes' relaxed goal terms in the command's goal weights,
//   sqrt(sum_a (xGT - dxGT)^2 / q3 + ((vT - dvT) / omega)^2 / q4)  [m],
// margin: the predicted least margin of the ZMP to the support region (support_margin.hpp) [m].
// Both terms are in metres, so the trade-off is dimensionless: metres of weighted goal miss worth
// one metre of margin shortfall. A candidate is admissible only if its goal cost exceeds the
// command's own weights' by at most goal_slack (AdaptiveOptions): the score looks one interval
// ahead, and the goal state it gives up is where the next interval starts.

#include "core/planning/interval_plan.hpp"
#include "core/planning/settings.hpp"
#include "planners/adaptive/adaptive_options.hpp"

namespace pedilab {

struct CandidateScore {
  double goal_cost = 0.0;  // [m]
  double margin = 0.0;     // [m]
  double value = 0.0;      // the score [m]
};

CandidateScore score_candidate(double goal_cost, double margin, const AdaptiveOptions& options);

// The score of a finished plan (after finish_interval: its ZMP ends, goal state and lift-off as
// planned), with the goal cost in the command's weights. It is what the planner's choice is
// checked against: any planner's exponential-ZMP plan can be scored the same way.
CandidateScore score_plan(const IntervalPlan& plan, const PlannerSettings& settings, const AdaptiveOptions& options);

}  // namespace pedilab
