#pragma once
// What a stabiliser reads and writes every control tick: the plan's reference, the robot's
// measurement (as its sensors and estimator give it, never the simulation's truth) and the
// corrected references the whole-body IK and the joint servos get. Plain values, fixed sizes:
// nothing here allocates.

#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/planning/state.hpp"

namespace pedilab {

inline constexpr std::size_t foot_index(StepFoot foot) { return foot == StepFoot::Left ? 0 : 1; }

// The plan at the end of the control tick about to be commanded.
struct BalanceReference {
  double t = 0.0;                                              // [s] from the motion's start
  Eigen::Vector3d com = Eigen::Vector3d::Zero();               // world [m]
  Eigen::Vector3d com_velocity = Eigen::Vector3d::Zero();      // [m/s]
  Eigen::Vector3d com_acceleration = Eigen::Vector3d::Zero();  // [m/s^2]
  Eigen::Vector2d zmp = Eigen::Vector2d::Zero();               // planned ZMP [m]
  Feet feet;                                                   // sole centres, world [m]
  bool single_support = false;
  // The stance foot in single support; in double support the foot the stance belongs to.
  StepFoot support = StepFoot::Left;
  // The swinging foot's planned vertical speed [m/s] (negative while it descends), 0 on the ground.
  double swing_vertical_velocity = 0.0;
};

// One foot's six-axis force/torque sensor and the contact state the drive derives from it.
struct SensedFoot {
  Eigen::Vector3d sole_centre = Eigen::Vector3d::Zero();      // estimated, world [m]
  Eigen::Vector3d sensor_position = Eigen::Vector3d::Zero();  // world [m]
  Eigen::Vector3d force = Eigen::Vector3d::Zero();            // floor on foot, world axes [N]
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();           // about sensor_position [N m]
  bool contact = false;                                       // loaded (threshold with hysteresis)
};

struct BalanceMeasurement {
  double t = 0.0;
  ComState com;                                   // estimated, world
  double omega = 0.0;                             // sqrt(g / height) the estimate's DCM uses [1/s]
  std::array<SensedFoot, 2> feet;                 // [left, right]
  Eigen::Vector2d zmp = Eigen::Vector2d::Zero();  // from the foot sensors
  bool zmp_defined = false;
  Eigen::Quaterniond trunk_orientation = Eigen::Quaterniond::Identity();  // estimated
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();                          // trunk frame [rad/s]

  const SensedFoot& foot(StepFoot f) const { return feet[foot_index(f)]; }
  Eigen::Vector2d dcm() const { return com.position.head<2>() + com.velocity.head<2>() / omega; }
};

// What the stabiliser asks of the whole body this tick, with its internal signals.
struct BalanceCommand {
  Eigen::Vector3d com = Eigen::Vector3d::Zero();  // COM target [m]
  Feet feet;                                      // sole centre targets [m]
  std::array<Eigen::Quaterniond, 2> foot_orientation{Eigen::Quaterniond::Identity(), Eigen::Quaterniond::Identity()};
  bool single_support = false;  // as the contact state says (it may differ from the plan's clock)
  StepFoot support = StepFoot::Left;

  // Signals (sim.csv, plots): zero for a stabiliser that does not form them.
  Eigen::Vector2d desired_zmp = Eigen::Vector2d::Zero();  // after the clamp [m]
  Eigen::Vector2d dcm_error = Eigen::Vector2d::Zero();    // measured - reference [m]
  Eigen::Vector3d com_offset = Eigen::Vector3d::Zero();   // com - reference com [m]
  std::array<Eigen::Vector2d, 2> foot_tilt{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};  // roll, pitch [rad]
  double foot_height_difference = 0.0;                    // left - right offset [m]
  bool zmp_saturated = false;                             // the desired ZMP was clamped
};

}  // namespace pedilab
