#pragma once
// A stage of an experiment point: lipm (the plan and its LIPM-level checks), whole-body (IK and
// the inverse-dynamics check), drive (the simulated robot). Each stage declares its result
// columns once, as rows (experiments/run/column_table.hpp); stages are built by name from the
// stage registry. Columns whose name ends in `_us`, and the tick stage's `tick.*`, are timings
// (the only values allowed to differ between identical runs).

#include <memory>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "core/planning/foreign_workspace.hpp"
#include "core/planning/planner.hpp"
#include "core/planning/registry.hpp"
#include "reports/report/column_spec.hpp"
#include "experiments/plan/plan_runner.hpp"
#include "experiments/run/trials/ensemble_spec.hpp"
#include "experiments/scenario/scenario.hpp"

namespace pedilab {

class RobotModel;

// One cell of results.csv: empty (not available), a number, or a word.
using Cell = std::variant<std::monostate, double, std::string>;

std::string format_cell(const Cell& cell);  // shortest exact form for numbers; commas removed
bool is_timing_column(const std::string& name);

// What the stages of one point share: its inputs and what earlier stages produced.
struct PointState {
  std::string planner_name;
  const Planner* planner = nullptr;
  PlannerWorkspace* planner_workspace = nullptr;
  // The balance stabiliser the driving stages run the point with (the context's, shared); nullptr
  // when no stage drives.
  const Stabiliser* stabiliser = nullptr;
  // The stepping layer the online driving stages run it with (the context's, shared); nullptr when
  // no stage drives or the planner chooses its footsteps. Playback stages ignore it.
  const SteppingLayer* stepping = nullptr;
  // The online driving stages' replan rate within intervals (DriveSettings::replan_every).
  std::optional<double> replan_every = std::nullopt;
  Scenario scenario;  // with the point's variation applied
  double dt = 0.005;
  // Filled by the lipm stage:
  PlanRun run;
  bool planned = false;
  std::string failure;  // why the point could not be planned (empty when it was)
};

struct StageSettings {
  double dt = 0.005;
  PlannerSettings planner;
  std::shared_ptr<const RobotModel> robot;  // shared read-only by every thread; nullptr without the robot layer
  std::optional<EnsembleSpec> ensemble;     // the drive stages' trials (ExperimentSpec::ensemble)
};

class Stage;

// A stage's scratch space (its simulated robot, its checker). It belongs to the stage that made
// it: Stage::own refuses one another stage made (ForeignWorkspace), as Planner::plan does.
class StageWorkspace {
 public:
  virtual ~StageWorkspace() = default;

 private:
  friend class Stage;
  const Stage* owner_ = nullptr;
};

class Stage {
 public:
  virtual ~Stage() = default;
  // Its columns, in the order of the cells run() writes.
  const std::vector<std::string>& columns() const { return names_; }
  const std::vector<ColumnSpec>& column_specs() const { return specs_; }
  // A workspace for this stage (one per thread), stamped with its owner.
  std::unique_ptr<StageWorkspace> make_workspace() const {
    std::unique_ptr<StageWorkspace> workspace = new_workspace();
    workspace->owner_ = this;
    return workspace;
  }
  // Writes one cell per column into `cells` (which arrives empty). Throws only for bugs: a
  // point's failure is a result, written into the cells.
  virtual void run(PointState& point, StageWorkspace& workspace, std::span<Cell> cells) const = 0;

 protected:
  // Once, in the constructor.
  void declare_columns(std::vector<ColumnSpec> specs) {
    specs_ = std::move(specs);
    names_.clear();
    for (const ColumnSpec& c : specs_) names_.push_back(c.name);
  }
  virtual std::unique_ptr<StageWorkspace> new_workspace() const { return std::make_unique<StageWorkspace>(); }
  // The workspace as the W this stage's new_workspace made: the downcast checked for its owner.
  template <class W>
  W& own(StageWorkspace& workspace) const {
    if (workspace.owner_ != this) {
      throw ForeignWorkspace("Stage::run: the workspace was made by another stage; use this stage's make_workspace()");
    }
    return static_cast<W&>(workspace);
  }

 private:
  std::vector<ColumnSpec> specs_;
  std::vector<std::string> names_;
};

using StageRegistry = Registry<Stage, StageSettings>;

}  // namespace pedilab
