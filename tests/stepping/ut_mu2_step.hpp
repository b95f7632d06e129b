#pragma once
// The boundary the stepping layers' tests and benchmarks adjust: UT-mu2's stepping settings (its
// sole and the leg reach of its model, without loading it) and a right step of 5 cm from the left
// foot at (0.05, 0.047), T 0.5 s, the plan at rest over the feet at the walks' 0.29 m, the measured
// capture point `offset` from the plan's (by the COM's velocity alone).

#include <cmath>

#include "core/stepping/stepping_layer.hpp"

namespace pedilab::test {

inline constexpr double kUtMu2SoleWidth = 0.069172;
inline constexpr double kUtMu2LegReach = 0.311;
inline constexpr double kUtMu2ComHeight = 0.29;

inline SteppingSettings ut_mu2_stepping_settings() {
  SteppingSettings s;
  s.sole = {0.096172, kUtMu2SoleWidth};
  s.leg_reach = kUtMu2LegReach;
  return s;
}

inline SteppingInput ut_mu2_right_step(const Eigen::Vector2d& offset) {
  SteppingInput in;
  in.commanded.foot = StepFoot::Right;
  in.commanded.target = {0.10, -0.047, 0.0};
  in.commanded.T = 0.5;
  in.nominal.position = {0.05, 0.0, kUtMu2ComHeight};
  in.measured = in.nominal;
  in.measured.velocity.head<2>() = offset * std::sqrt(9.80665 / kUtMu2ComHeight);
  in.feet.left = {0.05, 0.047, 0.0};
  in.feet.right = {0.0, -0.047, 0.0};
  return in;
}

}  // namespace pedilab::test
