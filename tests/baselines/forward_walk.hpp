#pragma once
// The forward walk of the tests: four steps (L, R, L, R, 5 cm each) from standing, then three
// S intervals at the last COM target with alpha 0 (a stop), the paper's T, beta, lift and weights.

#include <vector>

#include "core/planning/state.hpp"
#include "core/planning/step_command.hpp"

namespace pedilab::test {

inline PlannerState standing_start() {
  PlannerState s;
  s.feet.right = {0.0, -0.047, 0.0};
  s.feet.left = {0.0, 0.047, 0.0};
  s.com.position = {0.0, 0.0, 0.29};
  return s;
}

inline StepCommand walk_command(StepFoot foot, double x, double y) {
  StepCommand c;
  c.foot = foot;
  c.target = {x, y, 0.0};
  c.T = 0.7;
  c.beta = 0.5;
  c.lift = 0.02;
  c.com_height = 0.29;
  c.weights = {RelaxationWeights{16.0, 0.1, 2.0, 18.0}, RelaxationWeights{20.0, 0.12, 1.0, 20.0}};
  if (foot == StepFoot::Stay) c.alpha = {0.0, 0.0};
  return c;
}

inline std::vector<StepCommand> forward_walk() {
  return {walk_command(StepFoot::Left, 0.05, 0.047),  walk_command(StepFoot::Right, 0.10, -0.047),
          walk_command(StepFoot::Left, 0.15, 0.047),  walk_command(StepFoot::Right, 0.20, -0.047),
          walk_command(StepFoot::Stay, 0.20, 0.0),    walk_command(StepFoot::Stay, 0.20, 0.0),
          walk_command(StepFoot::Stay, 0.20, 0.0)};
}

}  // namespace pedilab::test
