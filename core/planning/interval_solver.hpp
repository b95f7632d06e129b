#pragma once
// The interval-solver contract: "given omega, T, beta, the initial axis state and the desired
// boundary values with weights, return xZ0, xZT, xGT, vT, C1, C2 and diagnostics". The paper's
// closed form (planners/bcr) and every cross-check backend (baselines/) implement it, all posing
// the same relaxed problem of core/lipm/relaxed_problem.hpp.
//
// A configured solver is immutable and thread-safe; scratch space is the workspace it creates,
// which belongs to it (solve() refuses another solver's, as Planner::plan does).

#include <memory>
#include <stdexcept>

#include "core/lipm/axis_types.hpp"
#include "core/lipm/interval_solution.hpp"
#include "core/planning/settings.hpp"

namespace pedilab {

class IntervalSolver;

class IntervalSolverWorkspace {
 public:
  virtual ~IntervalSolverWorkspace() = default;

 private:
  friend class IntervalSolver;
  const IntervalSolver* owner_ = nullptr;
};

class IntervalSolver {
 public:
  virtual ~IntervalSolver() = default;

  std::unique_ptr<IntervalSolverWorkspace> make_workspace() const {
    std::unique_ptr<IntervalSolverWorkspace> workspace = new_workspace();
    workspace->owner_ = this;
    return workspace;
  }

  // `problem` must pass check_interval_problem(). Never throws for a valid problem in this
  // solver's own workspace: failures are reported in out.diagnostics.status. Throws
  // std::logic_error for a workspace another solver made.
  void solve(const IntervalProblem& problem, IntervalSolverWorkspace& workspace, IntervalSolution& out) const {
    if (workspace.owner_ != this) {
      throw std::logic_error("IntervalSolver::solve: the workspace was made by another solver; use its make_workspace()");
    }
    solve_in(problem, workspace, out);
  }

 protected:
  virtual std::unique_ptr<IntervalSolverWorkspace> new_workspace() const = 0;
  virtual void solve_in(const IntervalProblem& problem, IntervalSolverWorkspace& workspace,
                        IntervalSolution& out) const = 0;
};

// A solver whose workspace is of type W: does the downcast once, in one place (as PlannerWith).
template <class W>
class IntervalSolverWith : public IntervalSolver {
 protected:
  // Solvers whose workspace needs constructor arguments override this.
  virtual std::unique_ptr<W> create_workspace() const {
    if constexpr (std::is_default_constructible_v<W>) {
      return std::make_unique<W>();
    } else {
      throw std::logic_error("IntervalSolverWith: this solver must override create_workspace()");
    }
  }
  virtual void solve_problem(const IntervalProblem& problem, W& workspace, IntervalSolution& out) const = 0;

 private:
  std::unique_ptr<IntervalSolverWorkspace> new_workspace() const final { return create_workspace(); }
  // solve() has checked that this solver made the workspace, so it is a W.
  void solve_in(const IntervalProblem& problem, IntervalSolverWorkspace& workspace, IntervalSolution& out) const final {
    solve_problem(problem, static_cast<W&>(workspace), out);
  }
};

}  // namespace pedilab
