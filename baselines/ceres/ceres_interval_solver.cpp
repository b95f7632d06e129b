// ceres: the relaxed problem of core/lipm/relaxed_problem.hpp on its feasible affine subspace.
// What Ceres allocates: the problem, its one residual block and the options once per workspace;
// every Solve() builds its reduced program, evaluator and dense QR workspace on the heap (inside
// Ceres, not avoidable through its API).
#include "baselines/ceres/ceres_interval_solver.hpp"

#include <cmath>

#include <ceres/problem.h>
#include <ceres/sized_cost_function.h>

#include "baselines/ceres/ceres_status.hpp"
#include "baselines/common/solve_outcome.hpp"
#include "core/lipm/relaxed_problem.hpp"

namespace pedilab {

namespace {

// xi(z) = xi_p + Z z on the constraint D xi = s.
struct FeasibleSubspace {
  Eigen::Vector4d particular;
  Eigen::Matrix<double, 4, 2> basis;

  void pose(const RelaxedProblem& problem) {
    particular << problem.s, 0.0, 0.0;
    basis << -problem.D.rightCols<2>(), Eigen::Matrix2d::Identity();
  }
  Eigen::Vector4d at(const double* z) const {
    return particular + basis * Eigen::Map<const Eigen::Vector2d>(z);
  }
};

class WeightedDeviation final : public ceres::SizedCostFunction<4, 2> {
 public:
  WeightedDeviation(const RelaxedProblem& problem, const FeasibleSubspace& subspace)
      : problem_(problem), subspace_(subspace) {}

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const Eigen::Array4d inv_sqrt_q = problem_.q.array().rsqrt();
    Eigen::Vector4d::Map(residuals) =
        ((subspace_.at(parameters[0]) - problem_.xi_desired).array() * inv_sqrt_q).matrix();
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      Eigen::Matrix<double, 4, 2, Eigen::RowMajor>::Map(jacobians[0]) =
          inv_sqrt_q.matrix().asDiagonal() * subspace_.basis;
    }
    return true;
  }

 private:
  const RelaxedProblem& problem_;
  const FeasibleSubspace& subspace_;
};

ceres::Problem::Options borrowed_cost_functions() {
  ceres::Problem::Options options;
  options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  return options;
}

struct CeresIntervalWorkspace final : IntervalSolverWorkspace {
  explicit CeresIntervalWorkspace(const SolverSettings& settings)
      : options(ceres_options(settings)), cost(problem, subspace), solver_problem(borrowed_cost_functions()) {
    solver_problem.AddResidualBlock(&cost, nullptr, z);
  }
  CeresIntervalWorkspace(const CeresIntervalWorkspace&) = delete;  // Ceres holds pointers into it
  CeresIntervalWorkspace& operator=(const CeresIntervalWorkspace&) = delete;

  RelaxedProblem problem;
  FeasibleSubspace subspace;
  ceres::Solver::Options options;
  WeightedDeviation cost;  // declared before the ceres::Problem that borrows it
  double z[2] = {0.0, 0.0};
  ceres::Problem solver_problem;
};

}  // namespace

std::unique_ptr<IntervalSolverWorkspace> CeresIntervalSolver::make_workspace() const {
  return std::make_unique<CeresIntervalWorkspace>(settings_);
}

void CeresIntervalSolver::solve(const IntervalProblem& problem, IntervalSolverWorkspace& workspace,
                                IntervalSolution& out) const {
  auto& ws = static_cast<CeresIntervalWorkspace&>(workspace);
  pose_relaxed_problem(problem, ws.problem);
  ws.subspace.pose(ws.problem);
  ws.z[0] = ws.problem.xi_desired(2);
  ws.z[1] = ws.problem.xi_desired(3);
  ceres::Solver::Summary summary;
  ceres::Solve(ws.options, &ws.solver_problem, &summary);
  const Eigen::Vector4d xi = ws.subspace.at(ws.z);
  solution_from_xi(ws.problem, xi, out);
  const bool finite = xi.allFinite() && std::isfinite(out.C1) && std::isfinite(out.C2);
  out.diagnostics.status = classify_outcome(to_solve_status(summary.termination_type), finite,
                                            out.diagnostics.constraint_violation,
                                            kRelaxedConstraintTolerance);
  out.diagnostics.iterations = summary.num_successful_steps + summary.num_unsuccessful_steps;
  out.diagnostics.detail = ceres::TerminationTypeToString(summary.termination_type);
}

}  // namespace pedilab
