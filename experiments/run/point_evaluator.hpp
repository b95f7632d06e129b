#pragma once
// Evaluates experiment points on one thread: the point's scenario with its variation, then each
// stage in order. Owns this thread's planner and stage workspaces; the planners and stages
// themselves are shared (immutable).

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/planning/planner.hpp"
#include "experiments/run/experiment_spec.hpp"
#include "experiments/run/points.hpp"
#include "experiments/run/stage.hpp"

namespace pedilab {

// What every thread shares.
struct EvaluationContext {
  const ExperimentSpec* spec = nullptr;
  std::map<std::string, std::unique_ptr<const Planner>> planners;
  std::vector<std::unique_ptr<const Stage>> stages;  // in the spec's order, lipm first

  // results.csv's columns: the point's identity and parameters, then every stage's columns.
  std::vector<std::string> header() const;
};

class PointEvaluator {
 public:
  explicit PointEvaluator(const EvaluationContext& context);
  // One formatted cell per header column.
  std::vector<std::string> evaluate(const ExperimentPoint& point);

 private:
  const EvaluationContext& context_;
  std::map<std::string, std::unique_ptr<PlannerWorkspace>> planner_workspaces_;
  std::vector<std::unique_ptr<StageWorkspace>> stage_workspaces_;
};

// The identity columns that precede the stages' columns.
const std::vector<std::string>& point_columns();

}  // namespace pedilab
