#pragma once
// One field of every joint servo of a simulated robot as a vector (model().joints() order), for
// comparing gains and torque limits joint by joint.

#include <Eigen/Core>

#include "core/driver/mujoco_robot.hpp"

namespace pedilab::test {

inline Eigen::VectorXd servo_field(const MujocoRobot& robot, double JointServo::*field) {
  const auto& servos = robot.servos();
  Eigen::VectorXd v(static_cast<Eigen::Index>(servos.size()));
  for (std::size_t j = 0; j < servos.size(); ++j) v(static_cast<Eigen::Index>(j)) = servos[j].*field;
  return v;
}

}  // namespace pedilab::test
