#pragma once
// Evaluates experiment points on one thread: the point's scenario with its variation, then each
// stage in order. Owns this thread's planner and stage workspaces; the planners and stages
// themselves are shared (immutable).

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/planning/planner.hpp"
#include "core/planning/registry.hpp"
#include "experiments/run/experiment_spec.hpp"
#include "experiments/run/points.hpp"
#include "experiments/run/stage.hpp"

namespace pedilab {

// What every thread shares.
struct EvaluationContext {
  const ExperimentSpec* spec = nullptr;
  const Registries* registries = nullptr;
  PlannerSettings planner_settings;
  // Configured planners by ExperimentPoint::planner_instance(), made before the run for every
  // point known then; a point with other options (a study's optimiser) gets its own.
  std::map<std::string, std::unique_ptr<const Planner>> planners;
  std::vector<std::unique_ptr<const Stage>> stages;  // in the spec's order, lipm first

  // Makes the planner of `point` if there is none for its instance yet.
  void add_planner(const ExperimentPoint& point);
  // The planner of a variant (or registered planner) with its own options, for the figures.
  const Planner& variant_planner(const std::string& name) const;

  // results.csv's columns: the point's identity and parameters, then every stage's columns.
  std::vector<std::string> header() const;
};

class PointEvaluator {
 public:
  explicit PointEvaluator(const EvaluationContext& context);
  // One formatted cell per header column.
  std::vector<std::string> evaluate(const ExperimentPoint& point);

 private:
  // The point's planner: the context's, or one made for this thread.
  const Planner& planner_of(const ExperimentPoint& point);

  const EvaluationContext& context_;
  std::map<std::string, std::unique_ptr<const Planner>> own_planners_;
  std::map<std::string, std::unique_ptr<PlannerWorkspace>> planner_workspaces_;
  std::vector<std::unique_ptr<StageWorkspace>> stage_workspaces_;
};

// The identity columns that precede the stages' columns.
const std::vector<std::string>& point_columns();

}  // namespace pedilab
