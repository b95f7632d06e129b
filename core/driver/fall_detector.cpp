// Fall criteria on one measurement.
#include "core/driver/fall_detector.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace pedilab {

const char* to_string(FallCause cause) {
  switch (cause) {
    case FallCause::Tilt: return "tilt";
    case FallCause::ComHeight: return "com_height";
    case FallCause::OffSoleContact: return "off_sole_contact";
  }
  return "?";
}

FallDetector::FallDetector(const RobotModel& model, const FallSettings& settings) : model_(model), settings_(settings) {
  if (!(settings_.max_tilt > 0.0 && settings_.max_tilt < std::numbers::pi)) {
    throw std::invalid_argument(fmt::format("fall setting max_tilt: must be in (0, 180) deg, got {} deg",
                                            settings_.max_tilt * 180.0 / std::numbers::pi));
  }
  if (!(settings_.min_com_height_share > 0.0 && settings_.min_com_height_share < 1.0)) {
    throw std::invalid_argument(fmt::format("fall setting min_com_height_share: must be in (0, 1), got {}",
                                            settings_.min_com_height_share));
  }
}

std::optional<Fall> FallDetector::check(const RobotMeasurement& m, double time) const {
  // The trunk's z axis is the third column of its rotation; its angle to the world's z axis.
  const double up = m.base_orientation.normalized().toRotationMatrix()(2, 2);
  const double tilt = std::acos(std::clamp(up, -1.0, 1.0));
  const auto deg = [](double rad) { return rad * 180.0 / std::numbers::pi; };
  if (tilt > settings_.max_tilt) {
    return Fall{FallCause::Tilt, time, fmt::format("trunk tilted {:.1f} deg > {:.1f} deg", deg(tilt), deg(settings_.max_tilt))};
  }
  const double height = m.com.position.z() - ground_height_;
  if (height < settings_.min_com_height_share * start_height_) {
    return Fall{FallCause::ComHeight, time,
                fmt::format("COM {:.1f} mm above the floor < {:.0f} % of its starting height {:.1f} mm", 1e3 * height,
                            100.0 * settings_.min_com_height_share, 1e3 * start_height_)};
  }
  if (settings_.off_sole_contact && m.off_sole_contact_body >= 0) {
    const char* name = mj_id2name(model_.mj(), mjOBJ_BODY, m.off_sole_contact_body);
    return Fall{FallCause::OffSoleContact, time, fmt::format("body '{}' touched the floor", name ? name : "?")};
  }
  return std::nullopt;
}

}  // namespace pedilab
