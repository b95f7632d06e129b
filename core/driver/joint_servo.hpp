#pragma once
// How the simulated robot drives one joint: the MJCF actuator on it and whose servo loop closes it.
// Two kinds are accepted, the ones published walking models use on their joints:
// - a torque motor (<motor>: gain 1, no bias): the driver's PD, tau = kp (q_ref - q) + kd (qd_ref -
//   qd) with robot.yaml's gains or derived ones (driver_defaults.hpp), saturated at the joint's
//   limit (RobotJoint::torque_limit: gear x ctrlrange and forcerange, else robot.yaml's rated_torque);
// - a position servo (<position>, or <general> with gaintype fixed, biastype affine and biasprm
//   [0, -kp, -kv]): the robot's own loop; the driver adds no PD and sends the velocity reference as
//   the standard feed-forward through the servo's setpoint, ctrl = gear (q_ref + (kv/kp) qd_ref)
//   (MuJoCo clamps it to ctrlrange): tau = gear^2 (kp (q_ref - q) + kv (qd_ref - qd)), the same PD as
//   the motor path's, saturated at gear x forcerange.
// Anything else (velocity servos, activation dynamics such as cylinders, muscles, tendon or site
// transmissions) is refused naming the file, the actuator and the joint.

#include <string>

#include <mujoco/mujoco.h>

#include "core/robot/robot_model.hpp"

namespace pedilab {

enum class ServoKind : unsigned char { TorqueMotor, PositionServo };
const char* to_string(ServoKind kind);  // "torque_motor", "position_servo"

struct JointServo {
  ServoKind kind = ServoKind::TorqueMotor;
  int actuator = -1;  // MuJoCo actuator id
  double gear = 1.0;  // > 0
  // Joint-space gains [N m/rad], [N m s/rad]: the driver's PD on a motor; gear^2 times the
  // actuator's kp and kv on a position servo (the velocity reference reaches it as kd/kp qd_ref in
  // the setpoint).
  double kp = 0.0;
  double kd = 0.0;
  double tau_lower = 0.0;  // the joint torque's saturation [N m]
  double tau_upper = 0.0;
};

// The servo of `joint` as the MJCF's actuators give it, saturated at the joint's torque limit (a
// motor's gains are left zero: they are robot.yaml's or derived). Throws ConfigError "<mjcf>:
// actuator '<name>' of joint '<joint>' ..." when the joint has no actuator, more than one, or one of
// a kind the driver cannot run.
JointServo read_joint_servo(const mjModel* m, const RobotJoint& joint, const std::string& mjcf);

// Writes a position servo's joint-space gains into its actuator (gainprm, biasprm); a motor's
// actuator is left as it is.
void write_actuator_gains(mjModel* m, const JointServo& servo);

}  // namespace pedilab
