#include "core/stepping/stepping_layer.hpp"

#include <cmath>

#include <fmt/format.h>

namespace pedilab {

namespace {

bool finite(const ComState& s) { return s.position.allFinite() && s.velocity.allFinite(); }

// The first non-finite field of the input, or nullptr.
const char* non_finite_input(const SteppingInput& in) {
  if (!std::isfinite(in.t)) return "time";
  if (!in.commanded.target.allFinite() || !std::isfinite(in.commanded.T)) return "commanded step";
  if (!finite(in.measured)) return "measured COM";
  if (!finite(in.nominal)) return "nominal COM";
  if (!in.feet.left.allFinite() || !in.feet.right.allFinite()) return "feet";
  return nullptr;
}

// Every field but the target's x and y (and, if `timing`, T) is the command's.
bool only_target_moved(const StepCommand& given, const StepCommand& out, bool timing) {
  return out.foot == given.foot && out.target.z() == given.target.z() && (timing || out.T == given.T) &&
         out.yaw == given.yaw && out.beta == given.beta && out.lift == given.lift && out.alpha == given.alpha &&
         out.com_height == given.com_height;
}

}  // namespace

void check_stepping_settings(const SteppingSettings& s) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(s.gravity)) throw std::invalid_argument(fmt::format("stepping settings: gravity must be > 0, is {}", s.gravity));
  if (!std::isfinite(s.ground_height)) throw std::invalid_argument("stepping settings: ground_height is not finite");
  if (!positive(s.sole.length) || !positive(s.sole.width)) {
    throw std::invalid_argument("stepping settings: the sole rectangle is not set");
  }
  if (!positive(s.leg_reach)) {
    throw std::invalid_argument(
        fmt::format("stepping settings: leg_reach must be > 0 (a robot model gives it), is {}", s.leg_reach));
  }
}

bool SteppingLayer::adjust(const SteppingInput& input, StepCommand& out, SteppingSignals& signals) const {
  if (const char* field = non_finite_input(input)) {
    throw SteppingError(fmt::format("t = {} s: stepping input {} is not finite", input.t, field));
  }
  out = input.commanded;
  signals = {};
  if (out.foot == StepFoot::Stay) return false;  // a stay command has no foot placement to move
  move(input, out, signals);
  if (!out.target.allFinite() || !signals.capture_point_offset.allFinite()) {
    throw SteppingError(fmt::format("t = {} s: the stepping layer's target is not finite", input.t));
  }
  if (!only_target_moved(input.commanded, out, moves_timing())) {
    throw SteppingError(fmt::format("t = {} s: the stepping layer changed more than the step's target", input.t));
  }
  if (!(out.T > 0.0) || !(out.T <= longest_duration(input.commanded))) {
    throw SteppingError(fmt::format("t = {} s: the stepping layer's duration {} s is outside (0, {}] s", input.t, out.T,
                                    longest_duration(input.commanded)));
  }
  return out.target != input.commanded.target || out.T != input.commanded.T;
}

}  // namespace pedilab
