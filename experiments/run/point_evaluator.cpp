#include "experiments/run/point_evaluator.hpp"

#include <fmt/format.h>

namespace pedilab {

const std::vector<std::string>& point_columns() {
  static const std::vector<std::string> columns{
      "point", "planner", "scenario", "variation", "T", "beta", "lift", "com_height", "alpha_x",
      "alpha_y", "qx1", "qx2", "qx3", "qx4", "qy1", "qy2", "qy3", "qy4"};
  return columns;
}

std::vector<std::string> EvaluationContext::header() const {
  std::vector<std::string> h = point_columns();
  for (const auto& stage : stages) h.insert(h.end(), stage->columns().begin(), stage->columns().end());
  return h;
}

PointEvaluator::PointEvaluator(const EvaluationContext& context) : context_(context) {
  for (const auto& [name, planner] : context.planners) planner_workspaces_[name] = planner->make_workspace();
  for (const auto& stage : context.stages) stage_workspaces_.push_back(stage->make_workspace());
}

std::vector<std::string> PointEvaluator::evaluate(const ExperimentPoint& point) {
  const ExperimentSpec& spec = *context_.spec;
  PointState state;
  state.planner_name = point.planner;
  state.planner = context_.planners.at(point.planner).get();
  state.planner_workspace = planner_workspaces_.at(point.planner).get();
  state.scenario = spec.scenarios[static_cast<std::size_t>(point.scenario)].with_defaults(point.variation);
  state.dt = spec.dt;

  const IntervalSettings& d = state.scenario.defaults;
  std::vector<Cell> cells{static_cast<double>(point.index), point.planner, state.scenario.name,
                          point.label, d.T, d.beta, d.lift, d.com_height, d.alpha.x(), d.alpha.y()};
  for (const RelaxationWeights& q : d.weights) {
    for (double v : {q.q1, q.q2, q.q3, q.q4}) cells.emplace_back(v);
  }
  for (std::size_t s = 0; s < context_.stages.size(); ++s) {
    const Stage& stage = *context_.stages[s];
    std::vector<Cell> stage_cells(stage.columns().size());
    if (s == 0 || state.planned) stage.run(state, *stage_workspaces_[s], stage_cells);
    cells.insert(cells.end(), stage_cells.begin(), stage_cells.end());
  }
  std::vector<std::string> out;
  out.reserve(cells.size());
  for (const Cell& c : cells) out.push_back(format_cell(c));
  return out;
}

}  // namespace pedilab
