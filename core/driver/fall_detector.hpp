#pragma once
// Fall detection on a driver's measurements: the trunk tilted beyond a stated angle, the COM below
// a stated share of its height at the start, or the floor touching the robot anywhere but the
// soles. A fall is a result of a run (time, cause), never an error.

#include <numbers>
#include <optional>
#include <string>

#include "core/driver/robot_driver.hpp"

namespace pedilab {

struct FallSettings {
  double max_tilt = 45.0 * std::numbers::pi / 180.0;  // trunk z axis from the vertical [rad]
  double min_com_height_share = 0.5;                  // of the COM height at the start
  bool off_sole_contact = true;                       // a floor contact off the soles is a fall
};

enum class FallCause { Tilt, ComHeight, OffSoleContact };
const char* to_string(FallCause cause);  // "tilt", "com_height", "off_sole_contact"

struct Fall {
  FallCause cause = FallCause::Tilt;
  double time = 0.0;   // as the caller's clock
  std::string detail;  // e.g. "trunk tilted 46.2 deg > 45 deg"
};

class FallDetector {
 public:
  // Throws std::invalid_argument naming a bad setting.
  FallDetector(const RobotModel& model, const FallSettings& settings);

  // The COM height above the floor that the height criterion refers to.
  void start(double com_z, double ground_height) {
    ground_height_ = ground_height;
    start_height_ = com_z - ground_height;
  }
  // `time` is the caller's clock for the report. Allocates only when the robot fell.
  std::optional<Fall> check(const RobotMeasurement& m, double time) const;

  const FallSettings& settings() const { return settings_; }

 private:
  const RobotModel& model_;
  FallSettings settings_;
  double ground_height_ = 0.0;
  double start_height_ = 0.0;
};

}  // namespace pedilab
