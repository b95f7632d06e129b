#pragma once
// A right step of 5 cm in the air from 0.1 s to 0.5 s, 2 cm high: the swing the retarget test and
// benchmark move.
#include "core/planning/interval_plan.hpp"

namespace pedilab::test {

inline SwingMotion right_swing() {
  SwingMotion s;
  s.active = true;
  s.foot = StepFoot::Right;
  s.start = {0.10, -0.047, 0.0};
  s.target = {0.15, -0.047, 0.0};
  s.lift_off = 0.1;
  s.duration = 0.5;
  s.height = 0.02;
  return s;
}

}  // namespace pedilab::test
