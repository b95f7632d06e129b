#pragma once
// The spline-ZMP formulation shared by nlp-ipopt, nlp-nlopt, nls-ceres and nlp-qp: one convex QP
// per interval, posed once here, so the four differ only in the solver. Per interval:
//   variables  p: the ZMP of each axis at kSplineKnots equally spaced knots over [0, T], the ZMP a
//              natural cubic spline through them (C2, zero curvature at both ends). zmp(0) is knot
//              0, a variable like the others: the COM state fixes the COM, not the ZMP, so no
//              support margin can make an interval infeasible through its initial state;
//   COM        the exact LIPM response to that ZMP from the interval's initial state, chained
//              cubic pieces (AxisTrajectory::piece_from_state), affine in p: [x(T), v(T)] =
//              Phi^M x0 + Gamma p, so the initial state is met exactly by construction;
//   cost       1/2 |J p + r0|^2 per axis (a linear least-squares objective, exact derivatives):
//              - the paper's relaxed goal terms with the same q weights, 1/2 sum (xi - xi_d)^2 / q,
//                xi = [zmp(0), zmp(T), x(T), v(T)/w];
//              - smoothness: (smoothness / 2) (1 / T) int (zmp''/w^2)^2 dt;
//              - centring: (centring / 2) (1 / T) int (zmp - r)^2 dt, r the footstep reference
//                (footstep_reference below), integrated exactly by Gauss-Legendre quadrature;
//   support    at 33 samples (the knots and 3 points per segment), the 2-D ZMP inside the convex
//              hull of both soles shrunk by support_margin (linear inequalities coupling x and y,
//              unit normals: a row's violation is in metres); for L/R steps inside the support sole
//              shrunk by the margin from single_support_share T on, and before that moving
//              monotonically toward the support foot along the axis that separates the soles (as
//              the paper's ZMP (10) does). finish_interval lifts the foot at the ZMP's first entry
//              into the support sole: the monotone transfer keeps the ZMP from entering and coming
//              back out, so the foot lifts at or before the share and the ZMP stays in the sole
//              after (at the samples; between them it may cross the shrunk edge by a fraction of a
//              millimetre). The transfer is not forced to wait for the share: the COM arrives at
//              each step moving toward the new support foot, and a ZMP held out of that sole until
//              then made the lateral sway grow from step to step.
// The problem is always feasible while the margin is less than half the sole's shorter side
// (check_spline_zmp_options): a ZMP resting at the support sole's centre satisfies every row.

#include <array>
#include <cstdint>

#include <Eigen/Core>

#include "core/geometry/support_region.hpp"
#include "baselines/common/solver_backend.hpp"
#include "baselines/spline/spline_zmp_options.hpp"
#include "core/planning/interval_plan.hpp"

namespace pedilab {

inline constexpr int kSplineSegments = 8;
inline constexpr int kSplineKnots = kSplineSegments + 1;
inline constexpr int kSplineVariables = 2 * kSplineKnots;  // x knots, then y knots
inline constexpr int kGoalResiduals = 4;
inline constexpr int kSmoothnessResiduals = 2 * kSplineSegments;
// 4 Gauss-Legendre points (exact for the degree-6 integrand) on each piece where the reference is
// linear: every segment, one of them split where the transfer ends.
inline constexpr int kQuadraturePoints = 4;
inline constexpr int kCentringResiduals = kQuadraturePoints * (kSplineSegments + 1);
inline constexpr int kAxisResiduals = kGoalResiduals + kSmoothnessResiduals + kCentringResiduals;
inline constexpr int kSamplesPerSegment = 4;
inline constexpr int kSupportSamples = kSamplesPerSegment * kSplineSegments + 1;  // from t = 0 to T
inline constexpr int kMaxSupportRows = kSupportSamples * (SupportRegion::kMaxVertices + 1);

using KnotValues = Eigen::Matrix<double, kSplineKnots, 1>;
using SplineVariables = Eigen::Matrix<double, kSplineVariables, 1>;
using AxisHessian = Eigen::Matrix<double, kSplineKnots, kSplineKnots>;
using SplineHessian = Eigen::Matrix<double, kSplineVariables, kSplineVariables>;

// Knot values -> the cubic coefficients (c0..c3 in local time) of every segment, and -> the ZMP
// at every support sample. Depends on the knot spacing h only.
struct NaturalSplineBasis {
  double h = 0.0;
  std::array<Eigen::Matrix<double, 4, kSplineKnots>, kSplineSegments> segment;
  Eigen::Matrix<double, kSplineKnots, kSplineKnots> curvature;  // zmp'' at the knots
  Eigen::Matrix<double, kSupportSamples, kSplineKnots> sample;  // zmp at t_j = j h / 4

  // d zmp(t) / d knots, for t in [0, T].
  Eigen::Matrix<double, 1, kSplineKnots> at(double t) const;
};

void compute_natural_spline_basis(double h, NaturalSplineBasis& out);

// The reference ZMP of one axis the centring term pulls toward, preview control's footstep
// reference within one interval: L/R from the desired start (the kicking sole centre, eq. (25)) to
// the desired end (the support sole centre, eq. (26)) linearly until `transfer_end`, then held;
// S: start and end are both the COM target.
struct FootstepReference {
  double start = 0.0;
  double end = 0.0;
  double transfer_end = 0.0;  // [s], > 0
  double operator()(double t) const;
};

struct AxisResiduals {
  Eigen::Matrix<double, kAxisResiduals, kSplineKnots> jacobian;
  Eigen::Matrix<double, kAxisResiduals, 1> offset;
  Eigen::Vector2d free_end;                             // [x(T), v(T)] for p = 0
  Eigen::Matrix<double, 2, kSplineKnots> end_gain;      // d[x(T), v(T)] / dp
};

struct SplineZmpProblem {
  double omega = 0.0;
  double T = 0.0;
  NaturalSplineBasis basis;
  std::array<FootstepReference, 2> reference;
  std::array<AxisResiduals, 2> axes;
  // The QP form of the cost, 1/2 p^T H p + g^T p + const: H = blockdiag(J^T J), g = J^T r0.
  SplineHessian hessian;
  SplineVariables linear_term;
  // support rows . p <= support_bound (first support_rows rows), unit normals: violations in metres.
  // Column-major, so that its leading rows are a block any solver can read without a copy.
  int support_rows = 0;
  Eigen::Matrix<double, kMaxSupportRows, kSplineVariables> support_matrix;
  Eigen::Matrix<double, kMaxSupportRows, 1> support_bound;
  std::array<std::uint8_t, kMaxSupportRows> support_axes{};  // per row: bit 0 x knots, bit 1 y knots
  // Sample j lies in single support (the support sole) from this index on; kSupportSamples: never.
  int first_single_sample = kSupportSamples;
  SplineVariables initial_guess;  // the footstep reference at the knots

  double cost(const SplineVariables& p) const;
  void gradient(const SplineVariables& p, SplineVariables& g) const;
  // max(support_matrix p - support_bound, 0) [m]
  double support_violation(const SplineVariables& p) const;
};

// Poses the problem of the interval begin_interval prepared in `plan` (problem, feet, command).
// The options must have passed check_spline_zmp_options for `sole`.
void pose_spline_problem(const IntervalPlan& plan, const SoleGeometry& sole,
                         const SplineZmpOptions& options, SplineZmpProblem& out);

// Fills plan.axes[a].trajectory (one exact LIPM piece per segment) and .planned from knots p.
void write_spline_trajectories(const SplineZmpProblem& problem, const SplineVariables& p,
                               IntervalPlan& plan);

// The shared end of a spline-ZMP solve: the plan's trajectories from p and its diagnostics, Solved
// only if the backend reported it and the support rows hold to kSupportConstraintTolerance at
// finite knots (classify_outcome).
void finish_spline_plan(const SplineZmpProblem& problem, const SplineVariables& p, const BackendReport& report,
                        IntervalPlan& plan);

}  // namespace pedilab
