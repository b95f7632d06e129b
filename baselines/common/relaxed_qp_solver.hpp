#pragma once
// The paper's relaxed QP (16)-(20) posed to a generic solver library: an interval solver that
// cross-checks bcr. Every backend starts from the desired values xi_d and ends the same way
// (finish_relaxed_solve: a point violating D xi = s beyond 1e-9 m is Infeasible whatever the
// library says). Backend: see solver_backend.hpp, with Problem = RelaxedProblem and
// Variables = Eigen::Vector4d (xi = [xZ0, xZT, xGT, vT / omega]).

#include <memory>

#include "baselines/common/solve_outcome.hpp"
#include "baselines/common/solver_backend.hpp"
#include "core/lipm/relaxed_problem.hpp"
#include "core/planning/interval_solver.hpp"

namespace pedilab {

template <class Backend>
using RelaxedQpWorkspace = BackendWorkspace<IntervalSolverWorkspace, RelaxedProblem, Backend>;

template <class Backend>
class RelaxedQpSolver final : public IntervalSolverWith<RelaxedQpWorkspace<Backend>> {
 public:
  explicit RelaxedQpSolver(const SolverSettings& settings) : settings_(settings) {}

 protected:
  std::unique_ptr<RelaxedQpWorkspace<Backend>> create_workspace() const override {
    return std::make_unique<RelaxedQpWorkspace<Backend>>(settings_);
  }
  void solve_problem(const IntervalProblem& problem, RelaxedQpWorkspace<Backend>& ws,
                     IntervalSolution& out) const override {
    pose_relaxed_problem(problem, ws.problem);
    Eigen::Vector4d xi = ws.problem.xi_desired;
    const BackendReport report = ws.backend.solve(xi);
    finish_relaxed_solve(ws.problem, xi, report, out);
  }

 private:
  SolverSettings settings_;
};

}  // namespace pedilab
