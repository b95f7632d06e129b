#pragma once
// What the robot driver needs of a robot, checked once at load with every problem reported at once
// (core/config/robot_problems.hpp): the driver settings (robot.yaml's `driver:`), each joint's
// actuator (joint_servo.hpp) and its gains, and a level floor plane on the world body. The driver
// (MujocoRobot) applies the same rules through the functions here, so it can trust a checked robot.

#include <string>

#include <mujoco/mujoco.h>

#include "core/driver/joint_servo.hpp"
#include "core/driver/mujoco_robot_settings.hpp"
#include "core/robot/robot_model.hpp"
#include "core/config/robot_problems.hpp"

namespace pedilab {

// Adds a line per problem to `problems`.
void check_drivable(const RobotModel& model, RobotProblems& problems);

// Why `servo`'s joint cannot be driven with the gains given for it ("" if it can): a torque motor
// needs robot.yaml's motor_gains, a position servo runs on the model's own.
std::string servo_gains_problem(const mjModel* m, const RobotJoint& joint, const JointServo& servo,
                                const MotorGains* gains, const std::string& mjcf);

// The floor: the first plane geom on the world body, which must be level; -1 with `problem` set
// when there is none or it is tilted.
int level_floor_plane(const mjModel* m, const std::string& mjcf, std::string& problem);

}  // namespace pedilab
