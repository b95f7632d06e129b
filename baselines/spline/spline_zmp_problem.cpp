// The spline-ZMP problem: basis, COM propagation, residuals, support constraints (see header).
#include "baselines/spline/spline_zmp_problem.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

#include "baselines/common/solve_outcome.hpp"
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

Eigen::Matrix<double, 1, kSplineKnots> NaturalSplineBasis::at(double t) const {
  const int k = std::clamp(static_cast<int>(t / h), 0, kSplineSegments - 1);
  const double tau = t - k * h;
  const auto& c = segment[static_cast<std::size_t>(k)];
  return c.row(0) + tau * (c.row(1) + tau * (c.row(2) + tau * c.row(3)));
}

double FootstepReference::operator()(double t) const {
  return start + std::min(1.0, t / transfer_end) * (end - start);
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

// Gauss-Legendre nodes on [-1, 1] and weights, 4 points.
constexpr std::array<double, kQuadraturePoints> kGaussNodes{-0.8611363115940526, -0.3399810435848563,
                                                            0.3399810435848563, 0.8611363115940526};
constexpr std::array<double, kQuadraturePoints> kGaussWeights{0.3478548451374538, 0.6521451548625461,
                                                              0.6521451548625461, 0.3478548451374538};

// (centring / T) int (zmp - r)^2 dt as sum_i residual_i^2: quadrature over each piece on which the
// reference is linear (the segments, the one containing the transfer's end split there). Rows
// left over (no split) stay zero.
void add_centring_residuals(const NaturalSplineBasis& basis, const FootstepReference& reference, double centring,
                            AxisResiduals& out) {
  const double T = basis.h * kSplineSegments;
  int row = kGoalResiduals + kSmoothnessResiduals;
  const auto add_piece = [&](double begin, double end) {
    const double half = 0.5 * (end - begin);
    for (int i = 0; i < kQuadraturePoints; ++i) {
      const double t = begin + half * (1.0 + kGaussNodes[static_cast<std::size_t>(i)]);
      const double weight = std::sqrt(centring * half * kGaussWeights[static_cast<std::size_t>(i)] / T);
      out.jacobian.row(row) = weight * basis.at(t);
      out.offset(row) = -weight * reference(t);
      ++row;
    }
  };
  for (int k = 0; k < kSplineSegments; ++k) {
    const double begin = k * basis.h, end = (k + 1) * basis.h;
    const double kink = reference.transfer_end;  // where the reference stops moving
    if (kink > begin + 1e-12 && kink < end - 1e-12) {
      add_piece(begin, kink);
      add_piece(kink, end);
    } else {
      add_piece(begin, end);
    }
  }
}

void pose_axis(const IntervalProblem& problem, const NaturalSplineBasis& basis, const SegmentTransition& transition,
               const FootstepReference& reference, const SplineZmpOptions& options, AxisResiduals& out) {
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
  const double scale = options.smoothness / (T * w * w * w * w);
  const double sum_weight = std::sqrt(scale * basis.h / 4.0);
  const double difference_weight = std::sqrt(scale * basis.h / 12.0);
  for (int k = 0; k < kSplineSegments; ++k) {
    const auto a = basis.curvature.row(k);
    const auto b = basis.curvature.row(k + 1);
    out.jacobian.row(kGoalResiduals + 2 * k) = sum_weight * (a + b);
    out.jacobian.row(kGoalResiduals + 2 * k + 1) = difference_weight * (a - b);
  }
  add_centring_residuals(basis, reference, options.centring, out);
}

// Appends region's edges as rows n . zmp(t_j) <= n . vertex - margin, n the unit outward normal:
// the region shrunk by the margin (for a convex polygon, the points at least `margin` inside).
void add_support_rows(const SupportRegion& region, double margin, int sample, SplineZmpProblem& out) {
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
    out.support_bound(out.support_rows) = normal.dot(a) - margin;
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
    const Range k = sole_range_of(feet, plan.command.foot, sole, a);
    const Range s = sole_range_of(feet, other_foot(plan.command.foot), sole, a);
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
  const bool stepping = plan.command.foot != StepFoot::Stay;
  const double transfer_end = stepping ? options.single_support_share * plan.T : plan.T;
  out.hessian.setZero();
  for (std::size_t a = 0; a < 2; ++a) {
    const BoundaryValues& desired = plan.axes[a].problem.desired;
    out.reference[a] = {desired.zmp_start, desired.zmp_end, transfer_end};
    AxisResiduals& residuals = out.axes[a];
    pose_axis(plan.axes[a].problem, out.basis, transition, out.reference[a], options, residuals);
    const int first = static_cast<int>(a) * kSplineKnots;
    out.hessian.block<kSplineKnots, kSplineKnots>(first, first) = residuals.jacobian.transpose() * residuals.jacobian;
    out.linear_term.segment<kSplineKnots>(first) = residuals.jacobian.transpose() * residuals.offset;
    for (int k = 0; k < kSplineKnots; ++k) out.initial_guess(first + k) = out.reference[a](k * out.basis.h);
  }

  const Feet& feet = plan.start.feet;
  const SupportRegion hull = double_support_region(feet, sole);
  const TransferAxis transfer = stepping ? transfer_axis(plan, sole) : TransferAxis{};
  const SupportRegion support_sole =
      stepping ? sole_region(feet, other_foot(plan.command.foot), sole) : hull;
  // Sample j sits at t = j h / 4; single support from sample index share * 4M on.
  out.first_single_sample =
      stepping ? static_cast<int>(std::ceil(options.single_support_share * (kSupportSamples - 1) - 1e-9))
               : kSupportSamples;
  out.support_rows = 0;
  for (int j = 0; j < kSupportSamples; ++j) {
    const bool single = j >= out.first_single_sample;
    add_support_rows(single ? support_sole : hull, options.support_margin, j, out);
    if (!single && transfer.axis >= 0 && j + 1 < kSupportSamples) {
      add_monotone_row(transfer, j, out);  // from this sample to the next, up to the first single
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

void finish_spline_plan(const SplineZmpProblem& problem, const SplineVariables& p, const BackendReport& report,
                        IntervalPlan& plan) {
  write_spline_trajectories(problem, p, plan);
  const double violation = problem.support_violation(p);
  plan.diagnostics.status = classify_outcome(report.status, p.allFinite(), violation, kSupportConstraintTolerance);
  plan.diagnostics.iterations = report.iterations;
  plan.diagnostics.constraint_violation = violation;
  plan.diagnostics.detail = report.detail;
}

}  // namespace pedilab
