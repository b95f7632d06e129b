#pragma once
// The relaxed QP (16)-(20) of one axis with linear inequalities on its ZMP ends:
//   min 1/2 (xi - xi_d)^T Q^-1 (xi - xi_d)   s.t.   D xi = s,
//       lower_i <= a_i0 xZ0 + a_i1 xZT <= upper_i   (i < count: boxes on each end, and the ZMP of
//                                                    (10) at a given time, a convex combination)
// by a primal active-set method (Nocedal & Wright, Numerical Optimization, Alg. 16.3). Each
// working-set subproblem is an equality QP (D plus the working rows as equalities) through the KKT
// LDLT of qp/equality_qp.hpp. The problem is strictly convex and the rows involve the two ZMP ends
// only, so at most two rows are active at once and the method ends in a few iterations.
// Fixed-size, allocation-free.

#include <array>

#include <Eigen/Core>

#include "core/geometry/support_region.hpp"
#include "core/lipm/interval_solution.hpp"
#include "core/lipm/relaxed_problem.hpp"

namespace pedilab {

// lower <= coefficients . [xZ0, xZT] <= upper
struct ZmpEndRow {
  Eigen::Vector2d coefficients;
  Range range;
};

struct ZmpEndConstraints {
  static constexpr int kMaxRows = 4;
  std::array<ZmpEndRow, kMaxRows> rows{};
  int count = 0;
  void add(const Eigen::Vector2d& coefficients, const Range& range) {
    rows[static_cast<std::size_t>(count++)] = {coefficients, range};
  }
};

// Which side of a row is active: its lower (-1) or upper (+1) limit, or neither (0).
enum class BoundSide : int { Lower = -1, Free = 0, Upper = 1 };

struct BoxQpResult {
  Eigen::Vector4d xi = Eigen::Vector4d::Zero();
  std::array<BoundSide, ZmpEndConstraints::kMaxRows> active{};
  // KKT: grad f = D^T nu + sum_i mu_i s_i [a_i, 0, 0] with s_i = +1 at a lower limit, -1 at an
  // upper one, mu_i >= 0 (0 for a free row).
  Eigen::Vector2d nu = Eigen::Vector2d::Zero();
  std::array<double, ZmpEndConstraints::kMaxRows> mu{};
  int iterations = 0;
  SolveStatus status = SolveStatus::Solved;
  double violation = 0.0;  // max of |D xi - s| and of the row violations [m]
};

// Every row's range must be non-empty and the constraints jointly feasible (they are for the
// planner's rows: each end's box holds the other's convex combinations it needs).
void solve_box_qp(const RelaxedProblem& problem, const ZmpEndConstraints& constraints,
                  int max_iterations, BoxQpResult& out);

}  // namespace pedilab
