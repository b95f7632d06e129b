// Reading a joint's actuator into a JointServo, and a position servo's gains back into the model.
#include "core/driver/joint_servo.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/config/yaml_reader.hpp"

namespace pedilab {

namespace {

constexpr const char* kAccepted =
    "accepted: <motor> (gain 1, no bias: the driver's PD) or a position servo (<position>, or <general> with "
    "gaintype fixed, biastype affine, biasprm [0, -kp, -kv]), without activation dynamics, on the joint itself, "
    "gear > 0";

bool is_torque_motor(const mjModel* m, int a) {
  return m->actuator_gaintype[a] == mjGAIN_FIXED && m->actuator_gainprm[mjNGAIN * a] == 1.0 &&
         m->actuator_biastype[a] == mjBIAS_NONE;
}

bool is_position_servo(const mjModel* m, int a) {
  const double kp = m->actuator_gainprm[mjNGAIN * a];
  const mjtNum* bias = m->actuator_biasprm + mjNBIAS * a;
  return m->actuator_gaintype[a] == mjGAIN_FIXED && m->actuator_biastype[a] == mjBIAS_AFFINE && kp > 0.0 &&
         bias[0] == 0.0 && std::abs(bias[1] + kp) <= 1e-12 * kp && bias[2] <= 0.0;
}

// What a refused actuator is, in MJCF terms.
std::string kind_of(const mjModel* m, int a) {
  const mjtNum* bias = m->actuator_biasprm + mjNBIAS * a;
  if (m->actuator_gaintype[a] == mjGAIN_MUSCLE || m->actuator_biastype[a] == mjBIAS_MUSCLE) return "a muscle";
  if (m->actuator_dyntype[a] != mjDYN_NONE) {
    return "an actuator with activation dynamics (e.g. <cylinder>, or a <position> with a timeconst)";
  }
  if (m->actuator_gaintype[a] == mjGAIN_FIXED && m->actuator_biastype[a] == mjBIAS_AFFINE && bias[0] == 0.0 &&
      bias[1] == 0.0 && bias[2] < 0.0) {
    return "a velocity servo (<velocity>)";
  }
  return fmt::format("an actuator with gaintype {} (gainprm[0] {:.6g}) and biastype {} (biasprm [{:.6g}, {:.6g}, {:.6g}])",
                     m->actuator_gaintype[a], m->actuator_gainprm[mjNGAIN * a], m->actuator_biastype[a], bias[0], bias[1],
                     bias[2]);
}

std::string name_of(const mjModel* m, mjtObj type, int id) {
  const char* name = mj_id2name(m, type, id);
  return name && *name ? name : fmt::format("#{}", id);
}

// An actuator driving `joint` through a tendon, if any (-1): named when the joint has none of its own.
int tendon_actuator_of(const mjModel* m, int joint) {
  for (int a = 0; a < m->nu; ++a) {
    if (m->actuator_trntype[a] != mjTRN_TENDON) continue;
    const int t = m->actuator_trnid[2 * a];
    for (int w = m->tendon_adr[t]; w < m->tendon_adr[t] + m->tendon_num[t]; ++w) {
      if (m->wrap_type[w] == mjWRAP_JOINT && m->wrap_objid[w] == joint) return a;
    }
  }
  return -1;
}

}  // namespace

const char* to_string(ServoKind kind) { return kind == ServoKind::TorqueMotor ? "torque_motor" : "position_servo"; }

JointServo read_joint_servo(const mjModel* m, const RobotJoint& joint, const std::string& mjcf) {
  JointServo s;
  for (int a = 0; a < m->nu; ++a) {
    if (m->actuator_trntype[a] != mjTRN_JOINT || m->actuator_trnid[2 * a] != joint.id) continue;
    if (s.actuator >= 0) throw ConfigError(fmt::format("{}: joint '{}' has more than one actuator", mjcf, joint.name));
    s.actuator = a;
  }
  const int a = s.actuator;
  if (a < 0) {
    const int tendon = tendon_actuator_of(m, joint.id);
    if (tendon >= 0) {
      throw ConfigError(fmt::format("{}: actuator '{}' of joint '{}' acts through tendon '{}': not accepted ({})", mjcf,
                                    name_of(m, mjOBJ_ACTUATOR, tendon), joint.name,
                                    name_of(m, mjOBJ_TENDON, m->actuator_trnid[2 * tendon]), kAccepted));
    }
    throw ConfigError(fmt::format("{}: joint '{}' has no actuator ({})", mjcf, joint.name, kAccepted));
  }
  const std::string actuator = name_of(m, mjOBJ_ACTUATOR, a);
  const auto refuse = [&](const std::string& what) {
    return ConfigError(fmt::format("{}: actuator '{}' of joint '{}' is {}: not accepted ({})", mjcf, actuator, joint.name,
                                   what, kAccepted));
  };
  s.gear = m->actuator_gear[6 * a];
  if (!(s.gear > 0.0)) throw refuse(fmt::format("geared {:.6g}", s.gear));
  if (m->actuator_dyntype[a] != mjDYN_NONE) throw refuse(kind_of(m, a));
  if (is_torque_motor(m, a)) {
    // The driver's PD saturates at the joint's limit: gear x ctrlrange (and forcerange), or
    // robot.yaml's rated_torque for a motor without either (RobotModel).
    s.kind = ServoKind::TorqueMotor;
  } else if (is_position_servo(m, a)) {
    // MuJoCo applies a servo's force: only its forcerange saturates it.
    s.kind = ServoKind::PositionServo;
    if (!m->actuator_forcelimited[a]) {
      throw ConfigError(fmt::format("{}: position servo '{}' of joint '{}' has no forcerange: the joint torque must "
                                    "saturate (forcelimited=\"true\" forcerange=\"..\")",
                                    mjcf, actuator, joint.name));
    }
    s.kp = s.gear * s.gear * m->actuator_gainprm[mjNGAIN * a];
    s.kd = -s.gear * s.gear * m->actuator_biasprm[mjNBIAS * a + 2];
  } else {
    throw refuse(kind_of(m, a));
  }
  s.tau_lower = joint.torque_limit.lower;
  s.tau_upper = joint.torque_limit.upper;
  if (!(s.tau_lower < s.tau_upper)) {
    throw ConfigError(fmt::format("{}: actuator '{}' of joint '{}': empty torque range [{:.6g}, {:.6g}] N m", mjcf, actuator,
                                  joint.name, s.tau_lower, s.tau_upper));
  }
  return s;
}

void write_actuator_gains(mjModel* m, const JointServo& servo) {
  if (servo.kind != ServoKind::PositionServo) return;
  const int a = servo.actuator;
  const double g2 = servo.gear * servo.gear;
  m->actuator_gainprm[mjNGAIN * a] = servo.kp / g2;
  m->actuator_biasprm[mjNBIAS * a + 1] = -servo.kp / g2;
  m->actuator_biasprm[mjNBIAS * a + 2] = -servo.kd / g2;
}

}  // namespace pedilab
