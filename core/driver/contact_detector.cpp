// ContactDetector: thresholds with hysteresis and an optional dwell, per foot.
#include "core/driver/contact_detector.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace pedilab {

void check_contact_detector_settings(const ContactDetectorSettings& s) {
  if (!(s.off_share > 0.0) || !(s.on_share >= s.off_share) || !std::isfinite(s.on_share)) {
    throw std::invalid_argument(fmt::format("contact detector: needs 0 < off_share <= on_share, got off {} and on {}",
                                            s.off_share, s.on_share));
  }
  for (const auto& [dwell, name] : {std::pair{s.touchdown_dwell, "touchdown_dwell"}, {s.lift_off_dwell, "lift_off_dwell"}}) {
    if (!(dwell >= 0.0) || !std::isfinite(dwell)) {
      throw std::invalid_argument(fmt::format("contact detector {}: must be >= 0 [s], got {}", name, dwell));
    }
  }
}

ContactDetector::ContactDetector(double weight, const ContactDetectorSettings& settings) : settings_(settings) {
  check_contact_detector_settings(settings_);
  if (!(weight > 0.0) || !std::isfinite(weight)) {
    throw std::invalid_argument(fmt::format("contact detector: the robot's weight must be positive, got {} N", weight));
  }
  on_ = settings_.on_share * weight;
  off_ = settings_.off_share * weight;
}

void ContactDetector::start(const RobotMeasurement& m) {
  for (StepFoot foot : {StepFoot::Left, StepFoot::Right}) {
    FootState& s = feet_[foot == StepFoot::Left ? 0 : 1];
    s = {};
    s.contact = m.foot(foot).wrench.force.z() > on_;
  }
}

void ContactDetector::update(const RobotMeasurement& m) {
  update(feet_[0], m.left.wrench.force.z(), m.time);
  update(feet_[1], m.right.wrench.force.z(), m.time);
}

void ContactDetector::update(FootState& s, double fz, double time) const {
  s.changed = false;
  // The other state's side of its threshold: the crossing that would change the state.
  const bool crossing = s.contact ? fz < off_ : fz > on_;
  if (!crossing) {
    s.pending = false;
    return;
  }
  if (!s.pending) {
    s.pending = true;
    s.crossed = time;
  }
  // A control period's force is its mean: the crossing happened within the period ending at `time`.
  const double dwell = s.contact ? settings_.lift_off_dwell : settings_.touchdown_dwell;
  if (time - s.crossed + 1e-12 < dwell) return;
  s.pending = false;
  s.contact = !s.contact;
  s.changed = true;
  (s.contact ? s.touchdown : s.lift_off) = s.crossed;
}

}  // namespace pedilab
