#pragma once
// Settings of one drive (a planned motion run on a RobotDriver): settling before the motion,
// holding after it, pushes and the fall criteria.

#include <vector>

#include <Eigen/Core>

#include "core/driver/fall_detector.hpp"

namespace pedilab {

// An external force on the trunk (at its COM), horizontal, world frame. A push of impulse J [N s]
// in direction theta over `duration` is {start, duration, J / duration * (cos theta, sin theta)}:
// the drive applies each control period the push's mean over that period, so the impulse given
// is force x duration exactly, however the push aligns with the periods.
struct Push {
  double start = 0.0;                             // [s] from the motion's start
  double duration = 0.0;                          // [s]
  Eigen::Vector2d force = Eigen::Vector2d::Zero();  // [N]
};

struct DriveSettings {
  // The robot stands in the IK posture of the first sample, holding it, this long before the
  // motion starts (t = 0): the contacts load and the servos take the weight.
  double settle_time = 0.5;  // [s]
  // After the last interval it holds the last posture this long: a robot that has not come to
  // rest falls here.
  double hold_time = 0.5;    // [s]
  std::vector<Push> pushes;
  FallSettings fall;
};

// Throws std::invalid_argument naming the setting (e.g. "pushes[1].duration: must be > 0").
void check_drive_settings(const DriveSettings& settings);

}  // namespace pedilab
