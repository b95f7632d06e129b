// Every registered planner and interval solver refuses a workspace another instance made (its
// layout could be another configuration's; PlannerWith and IntervalSolverWith cast it unchecked
// otherwise), and plans in its own; so does an experiment stage (Stage::own).
#include <gtest/gtest.h>

#include "experiments/registry/default_registries.hpp"
#include "experiments/run/stage.hpp"
#include "tests/support/paper_interval.hpp"
#include "tests/support/robot_settings.hpp"
#include "tests/support/scenarios.hpp"

namespace pedilab {
namespace {

TEST(WorkspaceOwnership, EveryPlannerRefusesAnotherPlannersWorkspace) {
  const Scenario scenario = test::shipped_scenario("walk-forward");
  const PlanRequest request{scenario.initial, scenario.steps};
  for (const std::string& name : default_registries().planners.names()) {
    SCOPED_TRACE(name);
    const auto planner = default_registries().planners.create(name, test::robot_planner_settings());
    const auto twin = default_registries().planners.create(name, test::robot_planner_settings());
    const auto foreign = twin->make_workspace();
    IntervalPlan out;
    EXPECT_THROW(planner->plan(request, *foreign, out), ForeignWorkspace);
    const auto own = planner->make_workspace();
    EXPECT_NO_THROW(planner->plan(request, *own, out));
    EXPECT_EQ(out.diagnostics.status, SolveStatus::Solved) << out.diagnostics.detail;
  }
}

TEST(WorkspaceOwnership, EveryIntervalSolverRefusesAnotherSolversWorkspace) {
  const IntervalProblem problem = test::paper_example();
  for (const std::string& name : default_registries().solvers.names()) {
    SCOPED_TRACE(name);
    const auto solver = default_registries().solvers.create(name, SolverSettings{});
    const auto twin = default_registries().solvers.create(name, SolverSettings{});
    const auto foreign = twin->make_workspace();
    IntervalSolution out;
    EXPECT_THROW(solver->solve(problem, *foreign, out), ForeignWorkspace);
    const auto own = solver->make_workspace();
    solver->solve(problem, *own, out);
    EXPECT_EQ(out.diagnostics.status, SolveStatus::Solved) << out.diagnostics.detail;
  }
}

// A stage with a workspace of its own type, as the drive, tick and whole-body stages have.
class CountingStage final : public Stage {
 public:
  struct Counter final : StageWorkspace {
    int runs = 0;
  };
  CountingStage() { declare_columns({{"runs", "count", "times run"}}); }
  void run(PointState&, StageWorkspace& workspace, std::span<Cell> cells) const override {
    cells[0] = static_cast<double>(++own<Counter>(workspace).runs);
  }

 protected:
  std::unique_ptr<StageWorkspace> new_workspace() const override { return std::make_unique<Counter>(); }
};

TEST(WorkspaceOwnership, AStageRefusesAnotherStagesWorkspace) {
  const CountingStage stage, twin;
  PointState point;
  std::vector<Cell> cells(1);
  const auto foreign = twin.make_workspace();
  EXPECT_THROW(stage.run(point, *foreign, cells), ForeignWorkspace);
  const auto own = stage.make_workspace();
  stage.run(point, *own, cells);
  stage.run(point, *own, cells);
  EXPECT_EQ(std::get<double>(cells[0]), 2.0);
}

}  // namespace
}  // namespace pedilab
