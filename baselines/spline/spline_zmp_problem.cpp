// The spline-ZMP problem: basis, COM propagation, residuals, support constraints (see header).
#include "baselines/spline/spline_zmp_problem.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

#include "baselines/common/support_boxes.hpp"
#include "core/lipm/axis_trajectory.hpp"

namespace pedilab {

void compute_natural_spline_basis(double h, NaturalSplineBasis& out) {
  constexpr int M = kSplineSegments;
  out.h = h;
  // Interior curvatures: m_{k-1} + 4 m_k + m_{k+1} = 6 / h^2 (p_{k-1} - 2 p_k + p_{k+1}), m_0 = m_M = 0.
  Eigen::Matrix<double, M - 1, M - 1> tridiagonal = Eigen::Matrix<double, M - 1, M - 1>::Zero();
  Eigen::Matrix<double, M - 1, kSplineKnots> second_difference =
      Eigen::Matrix<double, M - 1, kSplineKnots>::Zero();
  for (int i = 0; i < M - 1; ++i) {
    tridiagonal(i, i) = 4.0;
    if (i > 0) tridiagonal(i, i - 1) = 1.0;
    if (i + 1 < M - 1) tridiagonal(i, i + 1) = 1.0;
    second_difference(i, i) = 1.0;
    second_difference(i, i + 1) = -2.0;
    second_difference(i, i + 2) = 1.0;
  }
  out.curvature.setZero();
  out.curvature.middleRows<M - 1>(1) = (6.0 / (h * h)) * tridiagonal.llt().solve(second_difference);
  const auto unit = [](int k) { return KnotValues::Unit(k).transpose(); };
  for (int k = 0; k < M; ++k) {
    auto& c = out.segment[static_cast<std::size_t>(k)];
    const auto m0 = out.curvature.row(k);
    const auto m1 = out.curvature.row(k + 1);
    c.row(0) = unit(k);
    c.row(1) = (unit(k + 1) - unit(k)) / h - h * (2.0 * m0 + m1) / 6.0;
    c.row(2) = 0.5 * m0;
    c.row(3) = (m1 - m0) / (6.0 * h);
  }
  for (int j = 0; j < kSupportSamples; ++j) {
    if (j % kSamplesPerSegment == 0) {
      out.sample.row(j) = unit(j / kSamplesPerSegment);  // a knot (also the final one)
    } else {
      const auto& c = out.segment[static_cast<std::size_t>(j / kSamplesPerSegment)];
      const double tau = h * (j % kSamplesPerSegment) / kSamplesPerSegment;
      out.sample.row(j) = c.row(0) + tau * (c.row(1) + tau * (c.row(2) + tau * c.row(3)));
    }
  }
}

namespace {

// State transition of one segment of length h: [x; v](h) = phi [x; v](0) + psi c, c the cubic ZMP
// coefficients; taken from the same piece evaluation the trajectory uses.
struct SegmentTransition {
  Eigen::Matrix2d phi;
  Eigen::Matrix<double, 2, 4> psi;
};

SegmentTransition segment_transition(double w, double h) {
  SegmentTransition t;
  const std::array<double, 4> zero{};
  for (int i = 0; i < 2; ++i) {
    const LipmPiece piece =
        AxisTrajectory::piece_from_state(w, 0.0, i == 0 ? 1.0 : 0.0, i == 1 ? 1.0 : 0.0, zero);
    const AxisSample s = evaluate_piece(piece, w, h);
    t.phi.col(i) << s.position, s.velocity;
  }
  for (int j = 0; j < 4; ++j) {
    std::array<double, 4> poly{};
    poly[static_cast<std::size_t>(j)] = 1.0;
    const AxisSample s = evaluate_piece(AxisTrajectory::piece_from_state(w, 0.0, 0.0, 0.0, poly), w, h);
    t.psi.col(j) << s.position, s.velocity;
  }
  return t;
}

void pose_axis(const IntervalProblem& problem, const NaturalSplineBasis& basis,
               const SegmentTransition& transition, double smoothness, AxisResiduals& out) {
  const double w = problem.omega;
  Eigen::Vector2d free(problem.initial.position, problem.initial.velocity);
  Eigen::Matrix<double, 2, kSplineKnots> gain = Eigen::Matrix<double, 2, kSplineKnots>::Zero();
  for (const auto& segment : basis.segment) {
    free = transition.phi * free;
    gain = transition.phi * gain + transition.psi * segment;
  }
  out.free_end = free;
  out.end_gain = gain;
  const RelaxationWeights& q = problem.weights;
  const BoundaryValues& d = problem.desired;
  const double r1 = 1.0 / std::sqrt(q.q1), r2 = 1.0 / std::sqrt(q.q2);
  const double r3 = 1.0 / std::sqrt(q.q3), r4 = 1.0 / (w * std::sqrt(q.q4));
  out.jacobian.setZero();
  out.jacobian(0, 0) = r1;
  out.jacobian(1, kSplineKnots - 1) = r2;
  out.jacobian.row(2) = r3 * gain.row(0);
  out.jacobian.row(3) = r4 * gain.row(1);
  out.offset.setZero();
  out.offset.head<kGoalResiduals>() << -r1 * d.zmp_start, -r2 * d.zmp_end, r3 * (free(0) - d.com_end),
      r4 * (free(1) - d.velocity_end);
  // (1/T) int (zmp''/w^2)^2 dt, exact for the piecewise-linear zmp'': over a segment with end
  // curvatures a, b it is h/3 (a^2 + ab + b^2) = h/4 (a + b)^2 + h/12 (a - b)^2.
  const double T = basis.h * kSplineSegments;
  const double scale = smoothness / (T * w * w * w * w);
  const double sum_weight = std::sqrt(scale * basis.h / 4.0);
  const double difference_weight = std::sqrt(scale * basis.h / 12.0);
  for (int k = 0; k < kSplineSegments; ++k) {
    const auto a = basis.curvature.row(k);
    const auto b = basis.curvature.row(k + 1);
    out.jacobian.row(kGoalResiduals + 2 * k) = sum_weight * (a + b);
    out.jacobian.row(kGoalResiduals + 2 * k + 1) = difference_weight * (a - b);
  }
}

// Appends region's edges as rows n . zmp(t_j) <= n . vertex, n the unit outward normal.
void add_support_rows(const SupportRegion& region, int sample, SplineZmpProblem& out) {
  const int count = region.vertex_count();
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector2d& a = region.vertex(i);
    const Eigen::Vector2d edge = region.vertex((i + 1) % count) - a;
    const double length = edge.norm();
    if (!(length > 1e-12)) continue;
    const Eigen::Vector2d normal(edge.y() / length, -edge.x() / length);  // counter-clockwise hull
    auto row = out.support_matrix.row(out.support_rows);
    row.head<kSplineKnots>() = normal.x() * out.basis.sample.row(sample);
    row.tail<kSplineKnots>() = normal.y() * out.basis.sample.row(sample);
    out.support_bound(out.support_rows) = normal.dot(a);
    out.support_axes[static_cast<std::size_t>(out.support_rows)] =
        static_cast<std::uint8_t>((normal.x() != 0.0 ? 1 : 0) | (normal.y() != 0.0 ? 2 : 0));
    ++out.support_rows;
  }
}

// Weight transfer: before the single-support share the ZMP moves monotonically toward the support
// foot along the axis that separates the soles (like the paper's ZMP (10)). finish_interval lifts
// the foot at the ZMP's first entry into the support sole; a ZMP that entered and came back out
// would be outside the sole with the foot in the air.
struct TransferAxis {
  int axis = -1;      // none: the soles overlap along both axes
  double sign = 0.0;  // +1: the support sole lies toward +axis from the kicking sole
};

TransferAxis transfer_axis(const IntervalPlan& plan, const SoleGeometry& sole) {
  const Feet& feet = plan.start.feet;
  const Eigen::Vector3d& kick = feet.of(plan.command.foot);
  const Eigen::Vector3d& support = feet.of(other_foot(plan.command.foot));
  TransferAxis best;
  double widest_gap = 0.0;
  for (int a = 0; a < 2; ++a) {
    const Range k = sole_range(kick(a), sole, a);
    const Range s = sole_range(support(a), sole, a);
    const double gap = std::max(s.lower - k.upper, k.lower - s.upper);
    if (gap > widest_gap) {
      widest_gap = gap;
      best = {a, support(a) > kick(a) ? 1.0 : -1.0};
    }
  }
  return best;
}

// sign (zmp(t_j) - zmp(t_{j+1})) <= 0
void add_monotone_row(const TransferAxis& transfer, int sample, SplineZmpProblem& out) {
  auto row = out.support_matrix.row(out.support_rows);
  row.setZero();
  row.segment<kSplineKnots>(transfer.axis * kSplineKnots) =
      transfer.sign * (out.basis.sample.row(sample) - out.basis.sample.row(sample + 1));
  out.support_bound(out.support_rows) = 0.0;
  out.support_axes[static_cast<std::size_t>(out.support_rows)] = static_cast<std::uint8_t>(1 << transfer.axis);
  ++out.support_rows;
}

}  // namespace

void pose_spline_problem(const IntervalPlan& plan, const SoleGeometry& sole,
                         const SplineZmpOptions& options, SplineZmpProblem& out) {
  out.omega = plan.omega;
  out.T = plan.T;
  compute_natural_spline_basis(plan.T / kSplineSegments, out.basis);
  const SegmentTransition transition = segment_transition(plan.omega, out.basis.h);
  for (std::size_t a = 0; a < 2; ++a) {
    pose_axis(plan.axes[a].problem, out.basis, transition, options.smoothness, out.axes[a]);
    out.hessian[a] = out.axes[a].jacobian.transpose() * out.axes[a].jacobian;
  }

  const bool stepping = plan.command.foot != StepFoot::Stay;
  const Feet& feet = plan.start.feet;
  const Eigen::Vector2d left = feet.left.head<2>();
  const Eigen::Vector2d right = feet.right.head<2>();
  const SupportRegion hull = SupportRegion::hull_of_soles(left, right, sole);
  const TransferAxis transfer = stepping ? transfer_axis(plan, sole) : TransferAxis{};
  // Knot boxes for bound-only solvers: the hull's inscribed box (containing the COM target for S),
  // the support sole after lift-off.
  const SupportBox double_box =
      stepping ? double_support_box(left, right, sole)
               : double_support_box_containing(left, right, sole, plan.command.target.head<2>());
  SupportBox single_box = double_box;
  SupportRegion support_sole = hull;
  if (stepping) {
    const Eigen::Vector2d support = feet.of(other_foot(plan.command.foot)).head<2>();
    support_sole = SupportRegion::sole(support, sole);
    single_box = sole_box(support, sole);
  }
  // Sample j sits at t = j h / 4; single support from sample index share * 4M on.
  const double first_single = options.single_support_share * (kSupportSamples - 1) - 1e-9;
  out.support_rows = 0;
  for (int j = 0; j < kSupportSamples; ++j) {
    const bool single = stepping && j >= first_single;
    add_support_rows(single ? support_sole : hull, j, out);
    if (!single && transfer.axis >= 0 && j + 1 < kSupportSamples) {
      add_monotone_row(transfer, j, out);  // from this sample to the next, up to the first single
    }
    if (j % kSamplesPerSegment == 0) {
      const int k = j / kSamplesPerSegment;
      const SupportBox& box = single ? single_box : double_box;
      out.lower(k) = box.x.lower;
      out.upper(k) = box.x.upper;
      out.lower(kSplineKnots + k) = box.y.lower;
      out.upper(kSplineKnots + k) = box.y.upper;
    }
  }
  // Start from the footstep reference: the ZMP moves from dxZ0 to dxZT until the lift share.
  const double ramp_end = stepping ? options.single_support_share * plan.T : plan.T;
  for (std::size_t a = 0; a < 2; ++a) {
    const BoundaryValues& d = plan.axes[a].problem.desired;
    for (int k = 0; k < kSplineKnots; ++k) {
      const double u = std::min(1.0, k * out.basis.h / ramp_end);
      out.initial_guess(static_cast<int>(a) * kSplineKnots + k) = d.zmp_start + u * (d.zmp_end - d.zmp_start);
    }
  }
}

double SplineZmpProblem::cost(const SplineVariables& p) const {
  double c = 0.0;
  for (int a = 0; a < 2; ++a) {
    const auto& r = axes[static_cast<std::size_t>(a)];
    c += 0.5 * (r.jacobian * p.segment<kSplineKnots>(a * kSplineKnots) + r.offset).squaredNorm();
  }
  return c;
}

void SplineZmpProblem::gradient(const SplineVariables& p, SplineVariables& g) const {
  for (int a = 0; a < 2; ++a) {
    const auto& r = axes[static_cast<std::size_t>(a)];
    g.segment<kSplineKnots>(a * kSplineKnots) =
        r.jacobian.transpose() * (r.jacobian * p.segment<kSplineKnots>(a * kSplineKnots) + r.offset);
  }
}

double SplineZmpProblem::support_violation(const SplineVariables& p) const {
  double v = 0.0;
  for (int i = 0; i < support_rows; ++i) v = std::max(v, support_matrix.row(i).dot(p) - support_bound(i));
  return v;
}

double SplineZmpProblem::bound_violation(const SplineVariables& p) const {
  return std::max({0.0, (lower - p).maxCoeff(), (p - upper).maxCoeff()});
}

void write_spline_trajectories(const SplineZmpProblem& problem, const SplineVariables& p,
                               IntervalPlan& plan) {
  const double w = problem.omega;
  const double h = problem.basis.h;
  for (int a = 0; a < 2; ++a) {
    AxisPlan& axis = plan.axes[static_cast<std::size_t>(a)];
    const KnotValues knots = p.segment<kSplineKnots>(a * kSplineKnots);
    axis.trajectory.reset(w, problem.T);
    double x = axis.problem.initial.position;
    double v = axis.problem.initial.velocity;
    for (int k = 0; k < kSplineSegments; ++k) {
      const Eigen::Vector4d c = problem.basis.segment[static_cast<std::size_t>(k)] * knots;
      const LipmPiece piece = AxisTrajectory::piece_from_state(w, k * h, x, v, {c(0), c(1), c(2), c(3)});
      axis.trajectory.add_piece(piece);
      const AxisSample end = evaluate_piece(piece, w, h);
      x = end.position;
      v = end.velocity;
    }
    axis.planned = trajectory_boundary(axis.trajectory);
  }
}

}  // namespace pedilab
