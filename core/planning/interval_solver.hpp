#pragma once
// The interval-solver contract: "given omega, T, beta, the initial axis state and the desired
// boundary values with weights, return xZ0, xZT, xGT, vT, C1, C2 and diagnostics". The paper's
// closed form (planners/bcr) and every cross-check backend (baselines/) implement it, all posing
// the same relaxed problem of core/lipm/relaxed_problem.hpp.
//
// A configured solver is immutable and thread-safe; scratch space is the workspace it creates.

#include <memory>

#include "core/lipm/axis_types.hpp"
#include "core/lipm/interval_solution.hpp"
#include "core/planning/settings.hpp"

namespace pedilab {

class IntervalSolverWorkspace {
 public:
  virtual ~IntervalSolverWorkspace() = default;
};

class IntervalSolver {
 public:
  virtual ~IntervalSolver() = default;
  virtual std::unique_ptr<IntervalSolverWorkspace> make_workspace() const = 0;
  // `problem` must pass check_interval_problem(). Never throws for a valid problem: failures are
  // reported in out.diagnostics.status.
  virtual void solve(const IntervalProblem& problem, IntervalSolverWorkspace& workspace,
                     IntervalSolution& out) const = 0;
};

// A solver that needs no scratch space.
class StatelessIntervalSolver : public IntervalSolver {
 public:
  std::unique_ptr<IntervalSolverWorkspace> make_workspace() const override {
    return std::make_unique<IntervalSolverWorkspace>();
  }
};

}  // namespace pedilab
