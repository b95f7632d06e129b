#pragma once
// none: no feedback. The drive then tracks the plan's joint references as it always has (joint PD
// only: the paper's experiment, Sec. V), to the bit.

#include "core/stabiliser/stabiliser.hpp"

namespace pedilab {

class OpenLoopStabiliser final : public StabiliserWith<StabiliserWorkspace> {
 public:
  using StabiliserWith::StabiliserWith;
  bool open_loop() const override { return true; }

 protected:
  void reset_state(const BalanceReference&, const BalanceMeasurement&, StabiliserWorkspace&) const override {}
  void stabilise(const BalanceReference&, const BalanceMeasurement&, StabiliserWorkspace&, BalanceCommand&) const override {}
};

}  // namespace pedilab
