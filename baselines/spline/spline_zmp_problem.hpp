#pragma once
// The spline-ZMP formulation shared by nlp-ipopt, nlp-nlopt and nls-ceres. Per interval:
//   variables  p: the ZMP of each axis at kSplineKnots equally spaced knots over [0, T], the ZMP a
//              natural cubic spline through them (C2, zero curvature at both ends);
//   COM        the exact LIPM response to that ZMP from the interval's initial state, chained
//              cubic pieces (AxisTrajectory::piece_from_state), affine in p: [x(T), v(T)] =
//              Phi^M x0 + Gamma p, so the initial state is met exactly by construction;
//   cost       the paper's relaxed goal terms with the same q weights, 1/2 sum (xi - xi_d)^2 / q,
//              xi = [zmp(0), zmp(T), x(T), v(T)/w], plus the smoothness term
//              (smoothness / 2) (1 / T) int (zmp''/w^2)^2 dt, all as residuals r = J p + r0 per axis
//              (a linear least-squares objective, exact derivatives);
//   support    at 33 samples (the knots and 3 points per segment), the 2-D ZMP inside the convex
//              hull of both soles (linear inequalities coupling x and y); for L/R steps inside the
//              support sole from single_support_share T on, and before that moving monotonically
//              toward the support foot along the axis that separates the soles (as the paper's ZMP
//              (10) does). finish_interval lifts the foot at the ZMP's first entry into the support
//              sole: the monotone transfer keeps the ZMP from entering and coming back out, so the
//              foot lifts at or before the share and the ZMP stays in the sole after (at the
//              samples; between them it may cross an edge by a fraction of a millimetre).
//              The transfer is not forced to wait for the share: the COM arrives at each step
//              moving toward the new support foot, and a ZMP held out of that sole until then made
//              the lateral sway grow from step to step.
// For least-squares solvers with parameter bounds only, `lower`/`upper` bound the knots: the
// support sole after lift-off, before it the box inside the hull (common/support_boxes.hpp; for S
// the one containing the COM target).

#include <array>
#include <cstdint>

#include <Eigen/Core>

#include "core/geometry/support_region.hpp"
#include "baselines/spline/spline_zmp_options.hpp"
#include "core/planning/interval_plan.hpp"

namespace pedilab {

inline constexpr int kSplineSegments = 8;
inline constexpr int kSplineKnots = kSplineSegments + 1;
inline constexpr int kSplineVariables = 2 * kSplineKnots;  // x knots, then y knots
inline constexpr int kGoalResiduals = 4;
inline constexpr int kAxisResiduals = kGoalResiduals + 2 * kSplineSegments;
inline constexpr int kSamplesPerSegment = 4;
inline constexpr int kSupportSamples = kSamplesPerSegment * kSplineSegments + 1;  // from t = 0 to T
inline constexpr int kMaxSupportRows = kSupportSamples * (SupportRegion::kMaxVertices + 1);

using KnotValues = Eigen::Matrix<double, kSplineKnots, 1>;
using SplineVariables = Eigen::Matrix<double, kSplineVariables, 1>;
using AxisHessian = Eigen::Matrix<double, kSplineKnots, kSplineKnots>;


// Knot values -> the cubic coefficients (c0..c3 in local time) of every segment, and -> the ZMP
// at every support sample. Depends on the knot spacing h only.
struct NaturalSplineBasis {
  double h = 0.0;
  std::array<Eigen::Matrix<double, 4, kSplineKnots>, kSplineSegments> segment;
  Eigen::Matrix<double, kSplineKnots, kSplineKnots> curvature;  // zmp'' at the knots
  Eigen::Matrix<double, kSupportSamples, kSplineKnots> sample;  // zmp at t_j = j h / 4
};

void compute_natural_spline_basis(double h, NaturalSplineBasis& out);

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
  std::array<AxisResiduals, 2> axes;
  std::array<AxisHessian, 2> hessian;  // J^T J per axis (constant)
  // support rows . p <= support_bound (first support_rows rows), unit normals: violations in metres
  int support_rows = 0;
  Eigen::Matrix<double, kMaxSupportRows, kSplineVariables, Eigen::RowMajor> support_matrix;
  Eigen::Matrix<double, kMaxSupportRows, 1> support_bound;
  std::array<std::uint8_t, kMaxSupportRows> support_axes{};  // per row: bit 0 x knots, bit 1 y knots
  SplineVariables lower, upper;  // knot bounds for bound-only solvers
  SplineVariables initial_guess;  // the footstep reference: kick to support by the lift share

  double cost(const SplineVariables& p) const;
  void gradient(const SplineVariables& p, SplineVariables& g) const;
  // max(support_matrix p - support_bound, 0) [m]
  double support_violation(const SplineVariables& p) const;
  // max violation of lower/upper [m]
  double bound_violation(const SplineVariables& p) const;
};

// Poses the problem of the interval begin_interval prepared in `plan` (problem, feet, command).
void pose_spline_problem(const IntervalPlan& plan, const SoleGeometry& sole,
                         const SplineZmpOptions& options, SplineZmpProblem& out);

// Fills plan.axes[a].trajectory (one exact LIPM piece per segment) and .planned from knots p.
void write_spline_trajectories(const SplineZmpProblem& problem, const SplineVariables& p,
                               IntervalPlan& plan);

}  // namespace pedilab
