#pragma once
// bcr-adaptive: the paper's stepwise planner (Sec. III) with its relaxation weights chosen per
// interval. The command's weights (the scenario's, which a study may vary) are the centre of a
// one-dimensional family per axis (weight_family.hpp); every candidate of each axis is solved by
// bcr's closed form (21)-(22), every pair of x and y candidates within the goal slack is scored
// by its COM goal cost and its exactly predicted support margin (candidate_score.hpp,
// support_margin.hpp), and the pair with the least score is planned, with its weights in
// out.axes[a].problem.weights, its steps along the family in out.diagnostics.detail
// ("steps x-1 y+2") and the pairs scored in out.diagnostics.iterations. The command's own pair is
// scored first and kept on ties, so the choice is never worse in the score than the command's
// weights, and with one candidate (span 0 or none on either side) the plan is bcr's bit for bit.
// Cost: 2 (2n + 1) closed-form solves and at most (2n + 1)^2 margin predictions per interval,
// fixed-size storage, no allocation once the workspace is warm.

#include <array>
#include <optional>

#include "core/lipm/axis_trajectory.hpp"
#include "core/lipm/relaxed_problem.hpp"
#include "core/planning/planner.hpp"
#include "planners/adaptive/adaptive_options.hpp"
#include "planners/adaptive/candidate_score.hpp"
#include "planners/adaptive/support_margin.hpp"
#include "planners/adaptive/weight_family.hpp"

namespace pedilab {

// One candidate weight vector of one axis, solved.
struct AxisCandidate {
  RelaxationWeights weights;
  IntervalSolution solution;
  double squared_goal_miss = 0.0;     // in the command's goal weights [m^2]
  std::optional<double> sole_entry;   // first entry of this axis's ZMP into the support sole
};

struct AdaptiveWorkspace : PlannerWorkspace {
  BoundaryRows rows;  // shared by every candidate of both axes (they depend on omega, T, beta only)
  bool has_rows = false;
  AxisTrajectory probe;  // one candidate's ZMP at a time, for the lift-off rule's entry test
  std::array<std::array<AxisCandidate, WeightFamily::kMaxSize>, 2> candidates;
};

class AdaptiveWeightsPlanner final : public PlannerWith<AdaptiveWorkspace> {
 public:
  AdaptiveWeightsPlanner(const PlannerSettings& settings, const AdaptiveOptions& options);

  const AdaptiveOptions& options() const { return options_; }

 protected:
  void plan_axes(const PlanRequest& request, AdaptiveWorkspace& workspace, IntervalPlan& out) const override;

 private:
  struct PairChoice {
    std::size_t x = 0;  // candidate indices
    std::size_t y = 0;
    CandidateScore score;
    int scored = 0;     // pairs whose margin was predicted
  };

  // Every candidate of one axis: its bcr solution, goal miss and entry into the support sole.
  void solve_candidates(const IntervalPlan& plan, const IntervalSupport& support, int axis,
                        AdaptiveWorkspace& workspace) const;
  // The admissible pair with the least score (rate: beta omega of the ZMP (10)).
  PairChoice choose_pair(const IntervalSupport& support, double rate, const AdaptiveWorkspace& workspace) const;

  AdaptiveOptions options_;
  WeightFamily family_;
};

// "steps x-1 y+2": a chosen pair's steps along the family (static storage, as
// PlanDiagnostics::detail requires). Steps within +-kMaxCandidatesEachSide.
const char* candidate_steps_label(int step_x, int step_y);

}  // namespace pedilab
