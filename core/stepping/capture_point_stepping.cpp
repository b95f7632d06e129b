#include "core/stepping/capture_point_stepping.hpp"

#include <algorithm>
#include <cmath>

#include "core/stepping/step_limits.hpp"

namespace pedilab {

OptionsSchema<CapturePointOptions> capture_point_options_schema() {
  OptionsSchema<CapturePointOptions> schema;
  schema.real("gain", &CapturePointOptions::gain,
              {.lower = 0.0, .upper = 5.0, .doc = "k: the step moved k times the capture point's offset at the boundary"});
  schema.flag("in_swing", &CapturePointOptions::in_swing,
              "also move the step in flight, at every control tick until it lands, from the offset against the "
              "interval's plan at that time");
  return add_step_limit_options(schema);
}

Eigen::Vector2d capture_point(const ComState& com, double omega) {
  return com.position.head<2>() + com.velocity.head<2>() / omega;
}

CapturePointStepping::CapturePointStepping(const SteppingSettings& settings, const CapturePointOptions& options)
    : SteppingLayer(settings), options_(options) {}

void CapturePointStepping::move(const SteppingInput& in, StepCommand& out, SteppingSignals& signals) const {
  const SteppingSettings& s = settings();
  const double height = std::max(in.nominal.position.z() - s.ground_height, 1e-3);
  const double omega = std::sqrt(s.gravity / height);
  signals.capture_point_offset = capture_point(in.measured, omega) - capture_point(in.nominal, omega);
  const Eigen::Vector2d wanted = in.commanded.target.head<2>() + options_.gain * signals.capture_point_offset;

  const StepLimits limits = step_limits(s, in, height, options_.min_gap, options_.reach_share);
  if (!limits.can_step()) {  // the legs cannot step at this height: the commanded step stands
    signals.clipped = true;
    return;
  }
  Eigen::Vector2d target = wanted;
  signals.clipped = clip_step(limits, target);
  out.target.head<2>() = target;
}

}  // namespace pedilab
