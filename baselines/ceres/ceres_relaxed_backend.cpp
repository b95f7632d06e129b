// ceres: the relaxed QP (16)-(20) as a least-squares problem for Ceres. The constraint D xi = s is
// eliminated exactly: D = [I, N] as posed, so xi = xi_p + Z z with xi_p = [s; 0], Z = [-N; I]
// (D Z = 0) and z = [xGT, vT/w] free. Four residuals (xi_i(z) - xi_d,i) / sqrt(q_i) with their
// analytic Jacobian, Levenberg-Marquardt from z = [dxGT, dvT/w]. A cross-check of bcr to 1e-6.
// What Ceres allocates: the problem, its one residual block and the options once per workspace;
// every Solve() builds its reduced program, evaluator and dense QR workspace on the heap (inside
// Ceres, not avoidable through its API).

#include <ceres/problem.h>
#include <ceres/sized_cost_function.h>

#include "baselines/ceres/ceres_status.hpp"
#include "baselines/common/backend_registration.hpp"
#include "baselines/register.hpp"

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

class CeresRelaxedBackend {
 public:
  CeresRelaxedBackend(const SolverSettings& settings, const RelaxedProblem& problem)
      : problem_(problem), options_(ceres_options(settings)), cost_(problem, subspace_),
        solver_problem_(borrowing_problem_options()) {
    solver_problem_.AddResidualBlock(&cost_, nullptr, z_);
  }
  CeresRelaxedBackend(const CeresRelaxedBackend&) = delete;  // Ceres holds pointers into it
  CeresRelaxedBackend& operator=(const CeresRelaxedBackend&) = delete;

  // Starts from z = xi's free part (xGT, vT / omega).
  BackendReport solve(Eigen::Vector4d& xi) {
    subspace_.pose(problem_);
    z_[0] = xi(2);
    z_[1] = xi(3);
    ceres::Solver::Summary summary;
    ceres::Solve(options_, &solver_problem_, &summary);
    xi = subspace_.at(z_);
    return {to_solve_status(summary.termination_type), summary.num_successful_steps + summary.num_unsuccessful_steps,
            ceres::TerminationTypeToString(summary.termination_type)};
  }

 private:
  const RelaxedProblem& problem_;
  FeasibleSubspace subspace_;
  ceres::Solver::Options options_;
  WeightedDeviation cost_;  // declared before the ceres::Problem that borrows it
  double z_[2] = {0.0, 0.0};
  ceres::Problem solver_problem_;
};

}  // namespace

void register_ceres_solvers(Registries& registries) {
  add_cross_check<CeresRelaxedBackend>(
      registries, {.name = "ceres",
                   .description = "relaxed QP (16)-(20) as least squares on D xi = s, solved by Ceres",
                   .iterations = "Ceres trust-region steps"});
}

}  // namespace pedilab
