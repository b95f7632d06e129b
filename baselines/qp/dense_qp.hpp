#pragma once
// A dense, strictly convex quadratic program
//   min 1/2 x^T H x + g^T x   s.t.   A_eq x = b_eq,   A_in x <= b_in       (H positive definite)
// solved by the dual active-set method of Goldfarb & Idnani (1983), "A numerically stable dual
// method for solving strictly convex quadratic programs", Math. Programming 27, in the
// formulation of quadprog / eiquadprog: with H = L L^T and J = L^-T Q, where L^-1 N = Q [R; 0]
// factorises the normals N of the active constraints, every iterate is the minimiser over its
// active set with nonnegative multipliers (dual feasible); the most violated row is added by a
// step along z = J2 J2^T n (primal) and r = R^-1 J1^T n (dual), dropping active rows whose
// multiplier would turn negative (partial steps), until no row is violated. J and R are updated
// by Givens rotations, O(n^2) per change.
//
// Written once on Eigen for every QP of the project (the mpc horizon QP; it takes any sizes within
// its capacity). Use:
//   DenseQpSolver qp({.variables = n, .inequalities = m});   // storage for the largest problem
//   qp.set_hessian(H);                                        // Cholesky; again only if H changes
//   qp.solve(g, A_in, b_in, warm_start);                      // any number of times
//   qp.solution(), qp.inequality_multipliers(), qp.active_inequalities(), qp.status()
//
// - Allocation: all storage is sized at construction for the capacity; set_hessian and solve
//   allocate nothing (Eigen's runtime malloc guard and the allocation counter check it). Matrices
//   are read through Eigen::Ref: pass matrices or blocks of them (an expression would be copied).
// - Multipliers: the KKT conditions read H x + g + A_eq^T lambda + A_in^T mu = 0, mu >= 0,
//   mu_i (A_in x - b_in)_i = 0.
// - Warm start: `warm_start` lists inequality rows guessed active (e.g. the last solve's active
//   set, re-indexed to this problem). They join the factorisation with the equalities (linearly
//   dependent ones are skipped), the minimiser on that set is computed in closed form, and guessed
//   rows with negative multipliers are dropped one at a time (the most negative first) until all
//   are nonnegative: that is a valid starting point of the dual method (an S-pair), so any guess,
//   even a wrong one, gives the same optimum; a good one skips the iterations that would have
//   found those rows, each of which scans every row.
// - Equalities: each joins the factorisation before any inequality; one linearly dependent on the
//   earlier ones is redundant if the minimiser satisfies it (skipped, multiplier 0), else the
//   problem is infeasible.
// - Status: Solved (no row violated by more than feasibility_tolerance), Infeasible (the dual is
//   unbounded: a violated row that no step can satisfy; or inconsistent equalities),
//   IterationLimit, NumericalFailure (H not positive definite, a non-finite input or result).
//   The solution of a solve that is not Solved is the last iterate: never use it as a solution.

#include <span>

#include <Eigen/Core>

#include "core/lipm/interval_solution.hpp"

namespace pedilab {

struct DenseQpSize {
  int variables = 0;
  int equalities = 0;
  int inequalities = 0;
};

struct DenseQpSettings {
  // Active-set changes (rows added or dropped) per solve before IterationLimit.
  int max_iterations = 200;
  // A row holds if a_i^T x - b_i <= this (and |a^T x - b| <= this for equalities), in the units
  // of b: scale the rows so that it means the same for all of them.
  double feasibility_tolerance = 1e-9;
};

class DenseQpSolver {
 public:
  // Throws std::invalid_argument for negative sizes, settings out of range.
  explicit DenseQpSolver(DenseQpSize capacity, DenseQpSettings settings = {});

  // Factorises H (square, within the capacity; only its lower triangle is read). False if H is not
  // finite or not numerically positive definite; every solve then reports NumericalFailure until
  // a good H is set.
  bool set_hessian(const Eigen::Ref<const Eigen::MatrixXd>& H);

  // Solves with the factorised H: g of its size, A_eq / A_in with as many columns. Throws
  // std::invalid_argument for sizes beyond the capacity or inconsistent with H; a warm-start row
  // out of range is ignored.
  SolveStatus solve(const Eigen::Ref<const Eigen::VectorXd>& g, const Eigen::Ref<const Eigen::MatrixXd>& A_eq,
                    const Eigen::Ref<const Eigen::VectorXd>& b_eq, const Eigen::Ref<const Eigen::MatrixXd>& A_in,
                    const Eigen::Ref<const Eigen::VectorXd>& b_in, std::span<const int> warm_start = {});
  // Without equalities.
  SolveStatus solve(const Eigen::Ref<const Eigen::VectorXd>& g, const Eigen::Ref<const Eigen::MatrixXd>& A_in,
                    const Eigen::Ref<const Eigen::VectorXd>& b_in, std::span<const int> warm_start = {});

  // The last solve.
  SolveStatus status() const { return status_; }
  int iterations() const { return iterations_; }          // active-set changes after the start
  int warm_start_kept() const { return warm_kept_; }      // guessed rows in the starting set
  auto solution() const { return x_.head(n_); }
  auto equality_multipliers() const { return lambda_.head(m_eq_); }
  auto inequality_multipliers() const { return mu_.head(m_in_); }
  std::span<const int> active_inequalities() const {
    return {active_rows_.data(), static_cast<std::size_t>(active_count_)};
  }
  double objective() const { return objective_; }         // 1/2 x^T H x + g^T x
  double violation() const { return violation_; }         // largest row violation at solution()

  const DenseQpSize& capacity() const { return capacity_; }
  const DenseQpSettings& settings() const { return settings_; }

 private:
  struct Rows;  // the problem being solved (references to the caller's data)

  void start(const Rows& rows, std::span<const int> warm_start);
  bool run(const Rows& rows);
  void finish(const Rows& rows);

  void load_normal(const Rows& rows, int constraint);  // normal_, normal_bound_ (>= convention)
  void project_normal();                               // d_ = J^T normal_, z_ = J2 d2, r_ = R^-1 d1
  bool append_to_factorisation();                      // the constraint of d_ joins J, R
  void remove_from_factorisation(int slot);            // the active constraint in `slot` leaves
  void minimise_on_active_set(const Rows& rows);       // x_, u_ in closed form

  DenseQpSize capacity_;
  DenseQpSettings settings_;

  // Factorisation of H.
  int n_h_ = 0;
  bool hessian_ok_ = false;
  Eigen::MatrixXd L_;   // H = L L^T (lower)
  Eigen::MatrixXd J0_;  // L^-T

  // Iteration state. Active constraints occupy slots 0..q_-1: the equalities kept first, then
  // inequality rows; normals in the >= convention (n = a for equalities, -a_i for rows).
  int n_ = 0, m_eq_ = 0, m_in_ = 0;
  int q_ = 0, q_eq_ = 0;
  Eigen::MatrixXd J_, R_;
  Eigen::VectorXd x_, u_, d_, z_, r_, normal_, w_, slack_;
  double normal_bound_ = 0.0;  // its right-hand side
  bool inputs_finite_ = true;  // g, b_eq and A_eq
  Eigen::VectorXi slot_row_;  // row of A_eq (slot < q_eq_) or A_in (slot >= q_eq_)
  Eigen::Matrix<char, Eigen::Dynamic, 1> row_active_;
  Eigen::Matrix<char, Eigen::Dynamic, 1> equality_skipped_;

  // Results.
  SolveStatus status_ = SolveStatus::NumericalFailure;
  int iterations_ = 0, warm_kept_ = 0;
  Eigen::VectorXd lambda_, mu_;
  Eigen::VectorXi active_rows_;
  int active_count_ = 0;
  double objective_ = 0.0, violation_ = 0.0;
};

}  // namespace pedilab
