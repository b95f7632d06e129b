#include "core/lipm/axis_trajectory.hpp"

#include "core/lipm/polynomial_entry.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pedilab {

AxisSample evaluate_piece(const LipmPiece& piece, double omega, double tau) {
  const double w = omega;
  const double w2 = w * w;
  const auto& c = piece.zmp_poly;
  const double p = c[0] + tau * (c[1] + tau * (c[2] + tau * c[3]));
  const double dp = c[1] + tau * (2.0 * c[2] + tau * 3.0 * c[3]);
  const double ddp = 2.0 * c[2] + 6.0 * c[3] * tau;
  const double dddp = 6.0 * c[3];
  const double ep = std::exp(w * tau);
  const double em = 1.0 / ep;
  double x = piece.C1 * ep + piece.C2 * em + p + ddp / w2;
  double v = w * (piece.C1 * ep - piece.C2 * em) + dp + dddp / w2;
  double zmp = p;
  double zmp_rate = dp;
  const double a = piece.exp_amplitude;
  if (a != 0.0) {
    if (piece.form == SolutionForm::General) {
      const double beta = piece.exp_rate;
      const double decay = std::exp(-beta * w * tau);
      const double k = -a * inverse_beta_squared_minus_1(beta);
      x += k * decay;
      v += -beta * w * k * decay;
      zmp += a * decay;
      zmp_rate += -beta * w * a * decay;
    } else {
      // psi = e^{-w tau} h / (beta + 1), psi' = w e^{-w tau} (e^{-(beta-1) w tau} - h) / (beta + 1):
      // exact for every beta, a w/2 tau e^{-w tau} at beta = 1 (the resonant case).
      const double beta = piece.exp_rate;
      const double s = w * tau;
      const double h = relative_decay(beta, s);
      const double shift = std::exp(-(beta - 1.0) * s);  // e^{-beta w tau} = em * shift
      x += a * em * h / (beta + 1.0);
      v += a * w * em * (shift - h) / (beta + 1.0);
      zmp += a * em * shift;
      zmp_rate += -beta * w * a * em * shift;
    }
  }
  return {x, v, w2 * (x - zmp), zmp, zmp_rate, w2 * (v - zmp_rate)};
}

double piece_zmp(const LipmPiece& piece, double omega, double tau) {
  const auto& c = piece.zmp_poly;
  const double p = c[0] + tau * (c[1] + tau * (c[2] + tau * c[3]));
  const double a = piece.exp_amplitude;
  return a == 0.0 ? p : p + a * std::exp(-piece.exp_rate * omega * tau);
}

void AxisTrajectory::reset(double omega, double duration) {
  omega_ = omega;
  duration_ = duration;
  pieces_.clear();
}

void AxisTrajectory::add_piece(const LipmPiece& piece) {
  if (pieces_.empty() ? piece.t0 != 0.0 : piece.t0 <= pieces_.back().t0) {
    throw std::logic_error("AxisTrajectory: pieces must start at 0 and increase in t0");
  }
  pieces_.push_back(piece);
}

void AxisTrajectory::splice(double t, const AxisTrajectory& rest) {
  if (rest.omega_ != omega_) throw std::logic_error("AxisTrajectory::splice: the rest has another omega");
  if (!(t > 0.0 && t < duration_) || rest.pieces_.empty()) {
    throw std::logic_error("AxisTrajectory::splice: the replan must start inside the interval");
  }
  // Pieces starting at or after t are replaced; the one in force at t is cut there.
  while (!pieces_.empty() && pieces_.back().t0 >= t) pieces_.pop_back();
  for (const LipmPiece& piece : rest.pieces_) {
    LipmPiece shifted = piece;
    shifted.t0 += t;
    if (shifted.t0 >= duration_) break;
    pieces_.push_back(shifted);
  }
}

void AxisTrajectory::set_exponential(const IntervalProblem& problem, const IntervalSolution& s) {
  reset(problem.omega, problem.T);
  LipmPiece piece;
  piece.zmp_poly = {s.boundary.zmp_end, 0.0, 0.0, 0.0};
  piece.exp_amplitude = -(s.boundary.zmp_end - s.boundary.zmp_start);
  piece.exp_rate = problem.beta;
  piece.form = s.form;
  piece.C1 = s.C1;
  piece.C2 = s.C2;
  pieces_.push_back(piece);
}

LipmPiece AxisTrajectory::piece_from_state(double omega, double t0, double position,
                                           double velocity, const std::array<double, 4>& zmp_poly) {
  LipmPiece piece;
  piece.t0 = t0;
  piece.zmp_poly = zmp_poly;
  // Particular part at tau = 0: p(0) + p''(0)/w^2 and its derivative p'(0) + p'''(0)/w^2.
  const double w2 = omega * omega;
  const double xp = zmp_poly[0] + 2.0 * zmp_poly[2] / w2;
  const double vp = zmp_poly[1] + 6.0 * zmp_poly[3] / w2;
  const double sum = position - xp;                // C1 + C2
  const double difference = (velocity - vp) / omega;  // C1 - C2
  piece.C1 = 0.5 * (sum + difference);
  piece.C2 = 0.5 * (sum - difference);
  return piece;
}

const LipmPiece& AxisTrajectory::piece_at(double t) const {
  if (pieces_.empty()) throw std::logic_error("AxisTrajectory: evaluated before it was planned");
  auto it = std::upper_bound(pieces_.begin(), pieces_.end(), t,
                             [](double value, const LipmPiece& p) { return value < p.t0; });
  return it == pieces_.begin() ? pieces_.front() : *std::prev(it);
}

AxisSample AxisTrajectory::evaluate(double t) const {
  const LipmPiece& piece = piece_at(t);
  return evaluate_piece(piece, omega_, t - piece.t0);
}

double AxisTrajectory::zmp(double t) const { return evaluate(t).zmp; }

bool AxisTrajectory::coefficients_finite() const {
  for (const LipmPiece& p : pieces_) {
    const double sum = p.t0 + p.zmp_poly[0] + p.zmp_poly[1] + p.zmp_poly[2] + p.zmp_poly[3] + p.exp_amplitude +
                       p.exp_rate + p.C1 + p.C2;
    if (!std::isfinite(sum)) return false;
  }
  return !pieces_.empty();
}

std::optional<double> AxisTrajectory::first_entry(const Range& range) const {
  for (std::size_t i = 0; i < pieces_.size(); ++i) {
    const LipmPiece& piece = pieces_[i];
    const double end = i + 1 < pieces_.size() ? pieces_[i + 1].t0 : duration_;
    const double length = end - piece.t0;
    auto zmp_at = [&](double tau) { return evaluate_piece(piece, omega_, tau).zmp; };
    const double z0 = piece.zmp_poly[0] + piece.exp_amplitude;  // the ZMP at tau = 0, without exp()
    if (range.contains(z0)) return piece.t0;
    const bool pure_exponential = piece.zmp_poly[1] == 0.0 && piece.zmp_poly[2] == 0.0 &&
                                  piece.zmp_poly[3] == 0.0 && piece.exp_amplitude != 0.0;
    if (pure_exponential) {
      // Monotone: c0 + a e^{-r w tau} crosses the nearer bound once, if at all.
      const double bound = z0 < range.lower ? range.lower : range.upper;
      const double ratio = (bound - piece.zmp_poly[0]) / piece.exp_amplitude;
      if (ratio > 0.0 && ratio <= 1.0) {
        const double tau = -std::log(ratio) / (piece.exp_rate * omega_);
        if (tau <= length) return piece.t0 + tau;
      }
      continue;
    }
    if (piece.exp_amplitude == 0.0) {  // a cubic ZMP: exact, without exp() (core/lipm/polynomial_entry)
      if (auto tau = polynomial_first_entry(piece.zmp_poly, length, range)) return piece.t0 + *tau;
      continue;
    }
    // A cubic plus an exponential: scan, then bisect the first sign change of the inside test.
    constexpr int kScan = 64;
    double previous = 0.0;
    for (int k = 1; k <= kScan; ++k) {
      const double tau = length * k / kScan;
      if (range.contains(zmp_at(tau))) {
        double lo = previous;
        double hi = tau;
        for (int it = 0; it < 60; ++it) {
          const double mid = 0.5 * (lo + hi);
          (range.contains(zmp_at(mid)) ? hi : lo) = mid;
        }
        return piece.t0 + hi;
      }
      previous = tau;
    }
  }
  return std::nullopt;
}

}  // namespace pedilab
