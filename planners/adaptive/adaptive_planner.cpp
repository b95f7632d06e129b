#include "planners/adaptive/adaptive_planner.hpp"

#include <cmath>
#include <stdexcept>

#include "planners/adaptive/candidate_score.hpp"
#include "planners/adaptive/support_margin.hpp"
#include "planners/bcr/bcr_solver.hpp"

namespace pedilab {

namespace {

constexpr int kSteps = WeightFamily::kMaxSize;
static_assert(kMaxCandidatesEachSide <= 9, "the steps labels have one digit per axis");

struct StepsLabel {
  std::array<char, 16> text{};
};

// "steps x-1 y+2" for every pair of steps, built at compile time.
constexpr std::array<StepsLabel, kSteps * kSteps> make_steps_labels() {
  std::array<StepsLabel, kSteps * kSteps> labels{};
  for (int i = 0; i < kSteps; ++i) {
    for (int j = 0; j < kSteps; ++j) {
      auto& t = labels[static_cast<std::size_t>(i * kSteps + j)].text;
      const char prefix[] = "steps x";
      std::size_t n = 0;
      for (char c : prefix) {
        if (c != '\0') t[n++] = c;
      }
      const int sx = i - kMaxCandidatesEachSide;
      const int sy = j - kMaxCandidatesEachSide;
      t[n++] = sx < 0 ? '-' : '+';
      t[n++] = static_cast<char>('0' + (sx < 0 ? -sx : sx));
      t[n++] = ' ';
      t[n++] = 'y';
      t[n++] = sy < 0 ? '-' : '+';
      t[n++] = static_cast<char>('0' + (sy < 0 ? -sy : sy));
      t[n] = '\0';
    }
  }
  return labels;
}

constexpr auto kStepsLabels = make_steps_labels();

bool solved(const AxisCandidate& c) { return c.solution.diagnostics.status == SolveStatus::Solved; }

}  // namespace

const char* candidate_steps_label(int step_x, int step_y) {
  if (std::abs(step_x) > kMaxCandidatesEachSide || std::abs(step_y) > kMaxCandidatesEachSide) {
    throw std::out_of_range("candidate_steps_label: step outside the family");
  }
  const int i = step_x + kMaxCandidatesEachSide;
  const int j = step_y + kMaxCandidatesEachSide;
  return kStepsLabels[static_cast<std::size_t>(i * kSteps + j)].text.data();
}

AdaptiveWeightsPlanner::AdaptiveWeightsPlanner(const PlannerSettings& settings, const AdaptiveOptions& options)
    : PlannerWith(settings), options_(options), family_(options.span_decades, options.candidates_each_side) {}

void AdaptiveWeightsPlanner::solve_candidates(const IntervalPlan& plan, const IntervalSupport& support, int axis,
                                              AdaptiveWorkspace& workspace) const {
  const auto a = static_cast<std::size_t>(axis);
  const IntervalProblem& commanded = plan.axes[a].problem;
  IntervalProblem problem = commanded;
  for (int i = 0; i < family_.size(); ++i) {
    AxisCandidate& c = workspace.candidates[a][static_cast<std::size_t>(i)];
    c.weights = family_.candidate(commanded.weights, i);
    problem.weights = c.weights;
    solve_bcr(problem, workspace.rows, c.solution);
    c.squared_goal_miss = squared_goal_miss(problem, commanded.weights, c.solution.boundary);
    c.sole_entry.reset();
    if (support.stepping && solved(c)) {
      // The entry exactly as finish_interval will find it for this candidate's trajectory.
      workspace.probe.set_exponential(problem, c.solution);
      c.sole_entry = workspace.probe.first_entry(support.sole_ranges[a]);
    }
  }
}

AdaptiveWeightsPlanner::PairChoice AdaptiveWeightsPlanner::choose_pair(const IntervalSupport& support, double rate,
                                                                       const AdaptiveWorkspace& workspace) const {
  const auto& xs = workspace.candidates[0];
  const auto& ys = workspace.candidates[1];
  const auto goal_cost = [&](std::size_t i, std::size_t j) {
    return std::sqrt(xs[i].squared_goal_miss + ys[j].squared_goal_miss);
  };
  const auto score_pair = [&](std::size_t i, std::size_t j, double goal) {
    const BoundaryValues& bx = xs[i].solution.boundary;
    const BoundaryValues& by = ys[j].solution.boundary;
    const PlanarExponentialZmp zmp{{bx.zmp_start, by.zmp_start}, {bx.zmp_end, by.zmp_end}, rate};
    const LiftOff lift_off = lift_off_from_entries(support, {xs[i].sole_entry, ys[j].sole_entry});
    return score_candidate(goal, predicted_support_margin(zmp, support, lift_off), options_);
  };

  // The command's own pair first; another replaces it only if strictly better. A centre that is
  // not finite scores NaN, nothing replaces it, and the contract's guard refuses the plan.
  const auto centre = static_cast<std::size_t>(family_.centre_index());
  PairChoice best{centre, centre, score_pair(centre, centre, goal_cost(centre, centre)), 1};
  const double goal_limit = best.score.goal_cost + options_.goal_slack;
  // From the most accurate candidates down; the margin term is >= 0, so a pair whose goal cost
  // alone reaches the best score cannot win and its margin is not predicted.
  for (int i = family_.size() - 1; i >= 0; --i) {
    const auto ix = static_cast<std::size_t>(i);
    if (!solved(xs[ix])) continue;
    for (int j = family_.size() - 1; j >= 0; --j) {
      const auto iy = static_cast<std::size_t>(j);
      if ((ix == centre && iy == centre) || !solved(ys[iy])) continue;
      const double goal = goal_cost(ix, iy);
      if (!(goal < best.score.value) || goal > goal_limit) continue;
      const CandidateScore s = score_pair(ix, iy, goal);
      ++best.scored;
      if (s.value < best.score.value) best = {ix, iy, s, best.scored};
    }
  }
  return best;
}

void AdaptiveWeightsPlanner::plan_axes(const PlanRequest&, AdaptiveWorkspace& workspace, IntervalPlan& out) const {
  const IntervalProblem& first = out.axes[0].problem;  // omega, T, beta: the same on both axes
  if (!workspace.has_rows || !workspace.rows.same_interval(first.omega, first.T, first.beta)) {
    compute_boundary_rows(first.omega, first.T, first.beta, workspace.rows);
    workspace.has_rows = true;
  }
  const IntervalSupport support = interval_support(out, settings());
  for (int a = 0; a < 2; ++a) solve_candidates(out, support, a, workspace);
  const PairChoice choice = choose_pair(support, out.command.beta * out.omega, workspace);

  PlanDiagnostics& diagnostics = out.diagnostics;
  const std::array<std::size_t, 2> chosen{choice.x, choice.y};
  for (std::size_t a = 0; a < 2; ++a) {
    AxisPlan& axis = out.axes[a];
    const AxisCandidate& c = workspace.candidates[a][chosen[a]];
    axis.problem.weights = c.weights;
    axis.trajectory.set_exponential(axis.problem, c.solution);
    axis.planned = c.solution.boundary;
    diagnostics.merge(c.solution.diagnostics);
  }
  diagnostics.iterations = choice.scored;  // candidates scored, not the closed form's zero
  diagnostics.detail =
      candidate_steps_label(family_.step(static_cast<int>(choice.x)), family_.step(static_cast<int>(choice.y)));
}

}  // namespace pedilab
