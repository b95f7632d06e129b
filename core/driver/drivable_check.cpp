#include "core/driver/drivable_check.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace pedilab {

std::string servo_gains_problem(const mjModel* m, const RobotJoint& joint, const JointServo& servo,
                                const MotorGains* gains, const std::string& mjcf) {
  const char* actuator = mj_id2name(m, mjOBJ_ACTUATOR, servo.actuator);
  if (servo.kind == ServoKind::TorqueMotor && !gains) {
    return fmt::format("driver setting motor_gains: none for joint '{}', driven by the torque motor '{}' of {}",
                       joint.name, actuator ? actuator : "?", mjcf);
  }
  if (servo.kind != ServoKind::TorqueMotor && gains) {
    return fmt::format("driver setting motor_gains: joint '{}' is driven by the position servo '{}' of {}, which "
                       "runs on the model's gains",
                       joint.name, actuator ? actuator : "?", mjcf);
  }
  return "";
}

int level_floor_plane(const mjModel* m, const std::string& mjcf, std::string& problem) {
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != 0 || m->geom_type[g] != mjGEOM_PLANE) continue;
    const mjtNum* q = m->geom_quat + 4 * g;
    if (std::abs(q[1]) > 1e-12 || std::abs(q[2]) > 1e-12) {
      problem = fmt::format("{}: the floor plane '{}' is not level", mjcf, mj_id2name(m, mjOBJ_GEOM, g));
      return -1;
    }
    return g;
  }
  problem = fmt::format("{}: no floor: the robot driver needs a plane geom on the world body", mjcf);
  return -1;
}

void check_drivable(const RobotModel& model, RobotProblems& problems) {
  const mjModel* m = model.mj();
  const std::string mjcf = model.settings().model.filename().string();
  std::string floor_problem;
  if (level_floor_plane(m, mjcf, floor_problem) < 0) problems.add(floor_problem);
  MujocoRobotSettings settings;
  try {
    settings = mujoco_robot_settings_for(model);
  } catch (const std::exception& e) {  // ConfigError, or a driver setting out of its range
    problems.add(e.what());
    return;  // the joints' gains come from these settings
  }
  for (const RobotJoint& joint : model.joints()) {
    try {
      const JointServo servo = read_joint_servo(m, joint, mjcf);
      if (std::string p = servo_gains_problem(m, joint, servo, settings.gains_of(joint.name), mjcf); !p.empty()) {
        problems.add(std::move(p));
      }
    } catch (const ConfigError& e) {
      problems.add(e.what());
    }
  }
}

}  // namespace pedilab
