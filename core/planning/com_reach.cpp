// The COM's distance from the support region against the leg's reach: a closed-form certificate,
// else samples (see com_reach.hpp).
#include "core/planning/com_reach.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/lipm/boundary_map.hpp"  // inverse_beta_squared_minus_1

namespace pedilab {

namespace {

constexpr int kSampleSteps = 64;  // samples at T k / 64, k = 0 .. 64

// Lower and upper end of a set of values.
struct Bounds {
  double lower = std::numeric_limits<double>::infinity();
  double upper = -std::numeric_limits<double>::infinity();
  void add(double v) {
    lower = std::min(lower, v);
    upper = std::max(upper, v);
  }
  void add(const Bounds& b) {
    lower = std::min(lower, b.lower);
    upper = std::max(upper, b.upper);
  }
};

// The transcendental values a piece of this shape (omega, length, beta) needs; the two axes of an
// interval usually share them.
struct PieceShape {
  double omega = 0.0;
  double length = -1.0;
  double beta = 0.0;
  double growth = 0.0;   // e^{w length}
  double decay = 0.0;    // e^{-beta w length} (computed only if needed)
  bool has_decay = false;

  void set(double w, double l, double b) {
    if (w == omega && l == length && b == beta) return;
    omega = w;
    length = l;
    beta = b;
    growth = std::exp(w * l);
    has_decay = false;
  }
  double zmp_decay() {
    if (!has_decay) decay = std::exp(-beta * omega * length);
    has_decay = true;
    return decay;
  }
};

// The range of q0 + q1 tau + q2 tau^2 + q3 tau^3 on [0, length]: its ends and the roots of its
// derivative inside.
Bounds cubic_bounds(double q0, double q1, double q2, double q3, double length) {
  const auto q = [&](double tau) { return q0 + tau * (q1 + tau * (q2 + tau * q3)); };
  Bounds b;
  b.add(q0);
  if (q1 == 0.0 && q2 == 0.0 && q3 == 0.0) return b;
  b.add(q(length));
  const auto add_if_inside = [&](double tau) {
    if (tau > 0.0 && tau < length) b.add(q(tau));
  };
  if (q3 == 0.0) {  // q' = q1 + 2 q2 tau + 3 q3 tau^2
    if (q2 != 0.0) add_if_inside(-q1 / (2.0 * q2));
  } else {
    const double discriminant = q2 * q2 - 3.0 * q3 * q1;
    if (discriminant >= 0.0) {
      const double root = std::sqrt(discriminant);
      add_if_inside((-q2 + root) / (3.0 * q3));
      add_if_inside((-q2 - root) / (3.0 * q3));
    }
  }
  return b;
}

// The polynomial part p(tau) + p''(tau) / w^2 of a piece's COM on [0, length].
Bounds polynomial_bounds(const std::array<double, 4>& c, double w, double length) {
  const double w2 = w * w;
  return cubic_bounds(c[0] + 2.0 * c[2] / w2, c[1] + 6.0 * c[3] / w2, c[2], c[3], length);
}

// An upper bound of psi(s) = (e^{-s} - e^{-beta s}) / (beta^2 - 1) >= 0 over s >= 0, without a
// transcendental call: at its one peak e^{-s} = beta e^{-beta s}, so psi = e^{-s} / (beta (beta + 1))
// <= 1 / (beta (beta + 1)); and psi <= max(e^{-s}, e^{-beta s}) / |beta^2 - 1| <= 1 / |beta^2 - 1|.
double psi_bound(double beta) {
  return std::min(1.0 / (beta * (beta + 1.0)), 1.0 / std::abs((beta + 1.0) * (beta - 1.0)));
}

// A range holding the COM of one piece over [0, length], its terms bounded apart (in the Beta1
// basis x = C1 e^{w tau} + C2' e^{-w tau} + a psi(tau) + p + p''/w^2, C2' = C2 - a / (beta^2 - 1)
// for a General-form piece).
Bounds piece_bounds(const LipmPiece& piece, double w, double length, PieceShape& shape) {
  Bounds sum = polynomial_bounds(piece.zmp_poly, w, length);
  const double a = piece.exp_amplitude;
  double C2 = piece.C2;
  if (a != 0.0 && piece.form == SolutionForm::General) C2 -= a * inverse_beta_squared_minus_1(piece.exp_rate);
  if (piece.C1 == 0.0 && C2 == 0.0 && a == 0.0) return sum;
  shape.set(w, length, a != 0.0 ? piece.exp_rate : shape.beta);
  const auto add_term = [&sum](double at_start, double at_end) {
    sum.lower += std::min(at_start, at_end);
    sum.upper += std::max(at_start, at_end);
  };
  add_term(piece.C1, piece.C1 * shape.growth);
  add_term(C2, C2 / shape.growth);
  if (a != 0.0) add_term(0.0, a * psi_bound(piece.exp_rate));
  return sum;
}

// A range holding the COM of one piece over [0, length] from its start state and its ZMP's range
// [zl, zh] alone: the divergent component xi = x + x'/w and the convergent one zeta = x - x'/w
// obey xi' = w (xi - zmp), zeta' = -w (zeta - zmp), so with E = e^{w tau}
//   xi(tau)   in [E (xi0 - zh) + zh, E (xi0 - zl) + zl],
//   zeta(tau) in [zeta0 / E + (1 - 1/E) zl, zeta0 / E + (1 - 1/E) zh],
// each linear in E (or 1/E), so extreme at tau = 0 or length; x = (xi + zeta) / 2. Tight for short
// pieces whatever their coefficients (the spline and DCM planners' large C1, C2 that cancel the
// particular part p''/w^2 make the term-wise bound loose there).
Bounds piece_bounds_from_start(const LipmPiece& piece, double w, double length, PieceShape& shape) {
  Bounds zmp = cubic_bounds(piece.zmp_poly[0], piece.zmp_poly[1], piece.zmp_poly[2], piece.zmp_poly[3], length);
  shape.set(w, length, piece.exp_amplitude != 0.0 ? piece.exp_rate : shape.beta);
  if (piece.exp_amplitude != 0.0) {
    const double at_end = piece.exp_amplitude * shape.zmp_decay();
    zmp.lower += std::min(piece.exp_amplitude, at_end);
    zmp.upper += std::max(piece.exp_amplitude, at_end);
  }
  const AxisSample start = evaluate_piece(piece, w, 0.0);
  const double xi = start.position + start.velocity / w;
  const double zeta = start.position - start.velocity / w;
  const double E = shape.growth;
  const Bounds xi_range{std::min(xi, E * (xi - zmp.upper) + zmp.upper), std::max(xi, E * (xi - zmp.lower) + zmp.lower)};
  const Bounds zeta_range{std::min(zeta, zeta / E + (1.0 - 1.0 / E) * zmp.lower),
                          std::max(zeta, zeta / E + (1.0 - 1.0 / E) * zmp.upper)};
  return {0.5 * (xi_range.lower + zeta_range.lower), 0.5 * (xi_range.upper + zeta_range.upper)};
}

// Per piece the term-wise range, intersected with the one from its start state if asked.
Bounds axis_bounds(const AxisTrajectory& trajectory, PieceShape& shape, bool from_start) {
  Bounds b;
  const auto& pieces = trajectory.pieces();
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const double length = (i + 1 < pieces.size() ? pieces[i + 1].t0 : trajectory.duration()) - pieces[i].t0;
    Bounds piece = piece_bounds(pieces[i], trajectory.omega(), length, shape);
    if (from_start) {
      const Bounds other = piece_bounds_from_start(pieces[i], trajectory.omega(), length, shape);
      piece = {std::max(piece.lower, other.lower), std::min(piece.upper, other.upper)};
    }
    b.add(piece);
  }
  return b;
}

// The squared distance of the box's farthest corner from a foot's sole (the farthest point of the
// box); from a turned sole's world-aligned inner box (sole_range), which is never nearer.
double farthest_from_sole_squared(const Bounds& x, const Bounds& y, const Feet& feet, StepFoot foot,
                                  const SoleGeometry& sole) {
  const Range sx = sole_range_of(feet, foot, sole, 0), sy = sole_range_of(feet, foot, sole, 1);
  const double dx = std::max(0.0, std::max(sx.lower - x.lower, x.upper - sx.upper));
  const double dy = std::max(0.0, std::max(sy.lower - y.lower, y.upper - sy.upper));
  return dx * dx + dy * dy;
}

}  // namespace

double com_reach_bound(const PlannerSettings& settings, const IntervalPlan& plan) {
  if (settings.leg_reach > 0.0) return settings.leg_reach;
  return std::max(plan.vertical.start, plan.vertical.end) - settings.ground_height;
}

std::optional<ComExcursion> com_beyond_reach(const IntervalPlan& plan, const SoleGeometry& sole, double reach) {
  const bool stepping = plan.swing.active;
  const Feet& feet = plan.start.feet;
  // The smallest region of the interval: every region of it contains that sole.
  const auto farthest_squared = [&](const Bounds& x, const Bounds& y) {
    return stepping ? farthest_from_sole_squared(x, y, feet, other_foot(plan.swing.foot), sole)
                    : std::min(farthest_from_sole_squared(x, y, feet, StepFoot::Left, sole),
                               farthest_from_sole_squared(x, y, feet, StepFoot::Right, sole));
  };
  PieceShape shape;
  for (const bool from_start : {false, true}) {
    const Bounds x = axis_bounds(plan.axes[0].trajectory, shape, from_start);
    const Bounds y = axis_bounds(plan.axes[1].trajectory, shape, from_start);
    if (farthest_squared(x, y) <= reach * reach) return std::nullopt;
  }

  const SupportRegion both = double_support_region(feet, sole);
  const SupportRegion single = stepping ? sole_region(feet, other_foot(plan.swing.foot), sole) : both;
  std::optional<ComExcursion> beyond;
  for (int k = 0; k <= kSampleSteps; ++k) {
    const double t = k == kSampleSteps ? plan.T : plan.T * k / kSampleSteps;
    const Eigen::Vector2d com(plan.axes[0].trajectory.evaluate(t).position, plan.axes[1].trajectory.evaluate(t).position);
    const SupportRegion& region = stepping && t > plan.lift_off_time ? single : both;
    const double distance = -region.signed_distance(com);
    if (distance > reach && (!beyond || distance > beyond->distance)) beyond = ComExcursion{distance, t, reach};
  }
  return beyond;
}

}  // namespace pedilab
