#pragma once
// none: the commanded footsteps, never moved (what every drive did before the stepping layer).

#include "core/stepping/stepping_layer.hpp"

namespace pedilab {

class NoStepping final : public SteppingLayer {
 public:
  using SteppingLayer::SteppingLayer;
  bool identity() const override { return true; }

 protected:
  void move(const SteppingInput&, StepCommand&, SteppingSignals&) const override {}
};

}  // namespace pedilab
