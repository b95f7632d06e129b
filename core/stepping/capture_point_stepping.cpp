#include "core/stepping/capture_point_stepping.hpp"

#include <algorithm>
#include <cmath>

namespace pedilab {

OptionsSchema<CapturePointOptions> capture_point_options_schema() {
  OptionsSchema<CapturePointOptions> schema;
  schema.real("gain", &CapturePointOptions::gain,
              {.lower = 0.0, .upper = 5.0, .doc = "k: the step moved k times the capture point's offset at the boundary"})
      .real("min_gap", &CapturePointOptions::min_gap,
            {.lower = 0.0, .upper = 0.2, .unit = "m",
             .doc = "no crossing: the soles' inner edges at least this far apart laterally"})
      .real("reach_share", &CapturePointOptions::reach_share,
            {.lower = 0.0, .upper = 1.0, .lower_open = true,
             .doc = "share of the straight-legged step reach 2 sqrt(l^2 - h^2) a step may go from the stance foot"});
  return schema;
}

Eigen::Vector2d capture_point(const ComState& com, double omega) {
  return com.position.head<2>() + com.velocity.head<2>() / omega;
}

double step_reach(double leg_reach, double com_height) {
  return com_height >= leg_reach ? 0.0 : 2.0 * std::sqrt(leg_reach * leg_reach - com_height * com_height);
}

CapturePointStepping::CapturePointStepping(const SteppingSettings& settings, const CapturePointOptions& options)
    : SteppingLayer(settings), options_(options) {}

void CapturePointStepping::move(const SteppingInput& in, StepCommand& out, SteppingSignals& signals) const {
  const SteppingSettings& s = settings();
  const double height = std::max(in.nominal.position.z() - s.ground_height, 1e-3);
  const double omega = std::sqrt(s.gravity / height);
  signals.capture_point_offset = capture_point(in.measured, omega) - capture_point(in.nominal, omega);
  const Eigen::Vector2d wanted = in.commanded.target.head<2>() + options_.gain * signals.capture_point_offset;

  // Relative to the stance foot; `outward` is +1 for a left step (it lands left of the stance foot).
  const Eigen::Vector2d stance = in.feet.of(other_foot(in.commanded.foot)).head<2>();
  const double outward = in.commanded.foot == StepFoot::Left ? 1.0 : -1.0;
  const double reach = options_.reach_share * step_reach(s.leg_reach, height);
  const double min_width = s.sole.width + options_.min_gap;
  if (reach <= min_width) {  // the legs cannot step at this height: the commanded step stands
    signals.clipped = true;
    return;
  }
  const Eigen::Vector2d d = wanted - stance;
  const double lateral = std::clamp(outward * d.y(), min_width, reach);
  const double forward_reach = std::sqrt(std::max(reach * reach - lateral * lateral, 0.0));
  const double forward = std::clamp(d.x(), -forward_reach, forward_reach);
  out.target.x() = stance.x() + forward;
  out.target.y() = stance.y() + outward * lateral;
  signals.clipped = forward != d.x() || lateral != outward * d.y();
}

}  // namespace pedilab
