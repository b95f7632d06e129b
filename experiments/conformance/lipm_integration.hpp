#pragma once
// Independent numerical integration of eq. (3), x'' = w^2 (x - xZ(t)), by classical RK4: the
// check that a planned trajectory really is a solution of the model with its own ZMP (the
// conformance checks, and the tests).

#include <functional>

#include "core/lipm/axis_trajectory.hpp"

namespace pedilab {

struct Integrated {
  double position;
  double velocity;
};

template <class Zmp>
Integrated integrate_lipm(double omega, double duration, double x0, double v0, const Zmp& zmp,
                          int steps = 20000) {
  const double h = duration / steps;
  const double w2 = omega * omega;
  double x = x0;
  double v = v0;
  for (int i = 0; i < steps; ++i) {
    const double t = i * h;
    const double z0 = zmp(t);
    const double zh = zmp(t + 0.5 * h);
    const double z1 = zmp(t + h);
    const double k1x = v, k1v = w2 * (x - z0);
    const double k2x = v + 0.5 * h * k1v, k2v = w2 * (x + 0.5 * h * k1x - zh);
    const double k3x = v + 0.5 * h * k2v, k3v = w2 * (x + 0.5 * h * k2x - zh);
    const double k4x = v + h * k3v, k4v = w2 * (x + h * k3x - z1);
    x += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
    v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
  }
  return {x, v};
}

// Integrates a piecewise trajectory piece by piece, so that RK4 never steps across a ZMP jump
// between pieces.
inline Integrated integrate_lipm(const AxisTrajectory& trajectory, double x0, double v0,
                                 int steps_per_piece = 20000) {
  Integrated state{x0, v0};
  const auto& pieces = trajectory.pieces();
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const double end = i + 1 < pieces.size() ? pieces[i + 1].t0 : trajectory.duration();
    const LipmPiece& piece = pieces[i];
    state = integrate_lipm(trajectory.omega(), end - piece.t0, state.position, state.velocity,
                           [&](double tau) { return evaluate_piece(piece, trajectory.omega(), tau).zmp; },
                           steps_per_piece);
  }
  return state;
}

}  // namespace pedilab
