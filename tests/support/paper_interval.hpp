#pragma once
// The paper's example interval (experiments/examples/paper-interval.json, README command (1) of the
// first issue): the lateral axis of the forward walk's first interval, kicking by the left foot
// from standing, with the paper's lateral weights.

#include <cmath>

#include "core/lipm/axis_types.hpp"

namespace pedilab::test {

inline IntervalProblem paper_example() {
  IntervalProblem p;
  p.omega = std::sqrt(9.80665 / 0.29);
  p.T = 0.7;
  p.beta = 0.5;
  p.initial = {0.0, 0.0};
  p.desired = {0.047, -0.047, 0.0, 0.0};
  p.weights = {20.0, 0.12, 1.0, 20.0};
  return p;
}

}  // namespace pedilab::test
