#pragma once
// Evaluates experiment points on one thread: the point's scenario with its variation, then each
// stage in order. Owns this thread's planner and stage workspaces; the planners and stages
// themselves are shared (immutable).

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/planning/planner.hpp"
#include "core/config/robot_settings.hpp"
#include "core/planning/registry.hpp"
#include "experiments/run/experiment_spec.hpp"
#include "experiments/run/points.hpp"
#include "experiments/run/stage.hpp"

namespace pedilab {

class RobotModel;

// What every thread shares.
struct EvaluationContext {
  const ExperimentSpec* spec = nullptr;
  const Registries* registries = nullptr;
  PlannerSettings planner_settings;
  // Configured planners by ExperimentPoint::planner_instance(), made before the run for every
  // point known then; a point with other options (a study's optimiser) gets its own.
  std::map<std::string, std::unique_ptr<const Planner>> planners;
  std::vector<std::unique_ptr<const Stage>> stages;  // in the spec's order, lipm first
  // The stabiliser variants configured for the experiment's robot, by name (shared by every thread:
  // a configured stabiliser is immutable); empty when nothing drives the robot.
  struct MadeStabiliser {
    std::unique_ptr<const Stabiliser> stabiliser;
    OptionValues options;  // every option, resolved (robot.yaml's for it, then the variant's)
    std::string changes;   // from the registered defaults (results.csv's stabiliser_options)
  };
  std::map<std::string, MadeStabiliser> stabilisers;
  // The stepping variants made with planner_settings (its leg reach: the robot's), by name; empty
  // when nothing drives the robot.
  struct MadeStepping {
    std::unique_ptr<const SteppingLayer> layer;
    OptionValues options;  // every option, resolved
    std::string changes;   // from the registered defaults (results.csv's stepping_options)
  };
  std::map<std::string, MadeStepping> stepping;

  // Makes the planner of `point` if there is none for its instance yet.
  void add_planner(const ExperimentPoint& point);
  // Resolves every stabiliser variant of the spec against the robot (robot.yaml's options for it,
  // then the variant's) and makes it for the simulated robot; throws ConfigError naming the key.
  void add_stabilisers(const RobotSettings& robot, const std::shared_ptr<const RobotModel>& model);
  // A variant's stabiliser; nullptr for "" (not driven).
  const Stabiliser* stabiliser(const std::string& name) const;
  // Resolves and makes every stepping variant of the spec; throws ConfigError naming the key.
  void add_stepping();
  // A variant's stepping layer; nullptr for "" (not driven) and for a planner that chooses its
  // footsteps (stepping_applies()).
  const SteppingLayer* stepping_layer(const std::string& name, const PlannerTraits& planner) const;
  // Every stepping variant with its options and settings, one text (the journal's fingerprint).
  std::string describe_stepping() const;
  // Every stabiliser variant with its options and the settings it was made with, one text (the
  // journal's fingerprint of the stabiliser settings).
  std::string describe_stabilisers() const;
  // The planner of a variant (or registered planner) with its own options, for the figures.
  const Planner& variant_planner(const std::string& name) const;

  // results.csv's columns: the point's identity and parameters, then every stage's columns.
  std::vector<std::string> header() const;
  // The header's columns with their units and meanings (columns.json).
  std::vector<ColumnSpec> column_specs() const;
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

// The identity columns that precede the stages' columns: the point's planner, layers, scenario
// and factors.
const std::vector<ColumnSpec>& point_column_specs();
const std::vector<std::string>& point_columns();  // their names

}  // namespace pedilab
