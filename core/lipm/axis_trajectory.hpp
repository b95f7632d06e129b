#pragma once
// A COM/ZMP trajectory of one horizontal axis over one interval, evaluable at any t in [0, T].
// It is a sequence of pieces, each the exact LIPM response x'' = w^2 (x - xZ) to a ZMP of the form
//   xZ(tau) = c0 + c1 tau + c2 tau^2 + c3 tau^3 + a e^{-beta w tau},   tau = t - t0,
// so one representation carries every planner: the paper's exponential ZMP (10) is one piece with
// a constant polynomial, spline-ZMP planners are a few cubic pieces, preview control's cart-table
// output is one cubic piece per control step (its COM is cubic, C1 = C2 = 0).
//   x(tau) = C1 e^{w tau} + C2 e^{-w tau} + p(tau) + p''(tau)/w^2 + x_exp(tau)
// with x_exp = a/(1 - beta^2) e^{-beta w tau} (General form) or a psi(tau) (Beta1 form, psi of
// core/lipm/boundary_map.hpp: a w/2 tau e^{-w tau} at beta = 1), matching the solver's C1, C2.

#include <array>
#include <optional>
#include <vector>

#include "core/geometry/support_region.hpp"
#include "core/lipm/axis_types.hpp"
#include "core/lipm/boundary_map.hpp"
#include "core/lipm/interval_solution.hpp"

namespace pedilab {

struct LipmPiece {
  double t0 = 0.0;                       // start of the piece within the interval [s]
  std::array<double, 4> zmp_poly{};      // c0..c3 in local time tau
  double exp_amplitude = 0.0;            // a
  double exp_rate = 1.0;                 // beta of the exponential term
  SolutionForm form = SolutionForm::General;
  double C1 = 0.0;                       // homogeneous coefficients of that form
  double C2 = 0.0;
};

struct AxisSample {
  double position = 0.0;
  double velocity = 0.0;
  double acceleration = 0.0;  // w^2 (x - xZ)
  double zmp = 0.0;
  double zmp_rate = 0.0;      // xZ'
  double jerk = 0.0;          // x''' = w^2 (x' - xZ')
};

class AxisTrajectory {
 public:
  // Clears the pieces but keeps their storage (no allocation when refilled with as many pieces).
  void reset(double omega, double duration);
  void add_piece(const LipmPiece& piece);  // pieces in increasing t0, the first at t0 = 0
  // Room for n pieces, so that filling or splicing up to n never allocates.
  void reserve(std::size_t n) { pieces_.reserve(n); }
  // A replan inside the interval: from time t on, `rest` (planned from t, its local time 0 at t,
  // with this trajectory's omega) replaces what follows; the pieces before t stay (the motion as
  // it was commanded). std::logic_error if the omegas differ or t is outside (0, duration).
  void splice(double t, const AxisTrajectory& rest);

  // The paper's single exponential-ZMP piece from a solved interval (eq. (10)-(12), (57)).
  void set_exponential(const IntervalProblem& problem, const IntervalSolution& solution);

  // A piece that starts from a given COM state: C1, C2 are chosen so that x(t0) = position and
  // x'(t0) = velocity (how spline-ZMP and cart-table planners chain their pieces).
  static LipmPiece piece_from_state(double omega, double t0, double position, double velocity,
                                    const std::array<double, 4>& zmp_poly);

  AxisSample evaluate(double t) const;
  double zmp(double t) const;

  double omega() const { return omega_; }
  double duration() const { return duration_; }
  const std::vector<LipmPiece>& pieces() const { return pieces_; }

  // Whether every piece's coefficients are finite (then so is the trajectory at every t).
  bool coefficients_finite() const;

  // First time in [0, duration] at which the ZMP lies in `range`, if it ever does.
  std::optional<double> first_entry(const Range& range) const;

 private:
  const LipmPiece& piece_at(double t) const;
  double omega_ = 0.0;
  double duration_ = 0.0;
  std::vector<LipmPiece> pieces_;
};

// COM position/velocity/acceleration of a single piece at local time tau (exposed for tests).
AxisSample evaluate_piece(const LipmPiece& piece, double omega, double tau);
// The ZMP alone of a piece at local time tau: c0 + c1 tau + c2 tau^2 + c3 tau^3 + a e^{-beta w tau}.
double piece_zmp(const LipmPiece& piece, double omega, double tau);

}  // namespace pedilab
