// mujoco_robot_settings_for: each driver setting from robot.yaml, the model or pedilab's defaults
// (driver_defaults.hpp), with where it came from.
#include "core/driver/driver_defaults.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <new>
#include <optional>

#include <fmt/format.h>

#include "core/driver/joint_servo.hpp"
#include "core/driver/mujoco_robot_settings.hpp"
#include "core/robot/urdf_model.hpp"

namespace pedilab {

namespace {

// What MuJoCo makes of one sole geom touching the floor.
struct SoleContact {
  int condim = 3;
  double friction = 0.0;   // sliding
  double torsional = 0.0;  // spin, counted with condim >= 4
  std::array<double, 2> solref{};

  bool operator==(const SoleContact&) const = default;
};

// MuJoCo's combination of two geoms' contact parameters (mj_contactParam, MuJoCo 2.2).
SoleContact combined(const mjModel* m, int g1, int g2) {
  SoleContact c;
  const mjtNum* ref1 = m->geom_solref + mjNREF * g1;
  const mjtNum* ref2 = m->geom_solref + mjNREF * g2;
  const mjtNum* f1 = m->geom_friction + 3 * g1;
  const mjtNum* f2 = m->geom_friction + 3 * g2;
  if (m->geom_priority[g1] != m->geom_priority[g2]) {
    const int g = m->geom_priority[g1] > m->geom_priority[g2] ? g1 : g2;
    c.condim = m->geom_condim[g];
    c.friction = m->geom_friction[3 * g];
    c.torsional = m->geom_friction[3 * g + 1];
    c.solref = {m->geom_solref[mjNREF * g], m->geom_solref[mjNREF * g + 1]};
    return c;
  }
  c.condim = std::max(m->geom_condim[g1], m->geom_condim[g2]);
  c.friction = std::max(f1[0], f2[0]);
  c.torsional = std::max(f1[1], f2[1]);
  const double mix1 = m->geom_solmix[g1], mix2 = m->geom_solmix[g2];
  double mix = 0.5;
  if (mix1 >= mjMINVAL && mix2 >= mjMINVAL) {
    mix = mix1 / (mix1 + mix2);
  } else if (mix1 < mjMINVAL && mix2 >= mjMINVAL) {
    mix = 0.0;
  } else if (mix1 >= mjMINVAL) {
    mix = 1.0;
  }
  for (int i = 0; i < 2; ++i) {
    c.solref[static_cast<std::size_t>(i)] =
        ref1[0] > 0.0 && ref2[0] > 0.0 ? mix * ref1[i] + (1.0 - mix) * ref2[i] : std::min(ref1[i], ref2[i]);
  }
  return c;
}

SoleContact from_pair(const mjModel* m, int p) {
  SoleContact c;
  c.condim = m->pair_dim[p];
  c.friction = m->pair_friction[5 * p];
  c.torsional = m->pair_friction[5 * p + 2];
  c.solref = {m->pair_solref[mjNREF * p], m->pair_solref[mjNREF * p + 1]};
  return c;
}

// The floor the driver stands the robot on: the first plane on the world body (-1 if none: the
// simulated robot refuses that model).
int floor_geom(const mjModel* m) {
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] == 0 && m->geom_type[g] == mjGEOM_PLANE) return g;
  }
  return -1;
}

// The contact of every geom of both feet with the floor: an explicit <pair> of a foot body with
// the world replaces MuJoCo's combination for that body (mj_collision skips the body pair).
std::vector<std::pair<std::string, SoleContact>> sole_contacts(const RobotModel& model, int floor) {
  const mjModel* m = model.mj();
  std::vector<std::pair<std::string, SoleContact>> out;
  const auto name = [&](int g) {
    const char* n = mj_id2name(m, mjOBJ_GEOM, g);
    return n && *n ? std::string(n) : fmt::format("#{}", g);
  };
  for (StepFoot foot : {StepFoot::Left, StepFoot::Right}) {
    const int body = model.foot_body(foot);
    bool paired = false;
    for (int p = 0; p < m->npair; ++p) {
      const int b1 = m->geom_bodyid[m->pair_geom1[p]], b2 = m->geom_bodyid[m->pair_geom2[p]];
      if (!((b1 == body && b2 == 0) || (b1 == 0 && b2 == body))) continue;
      paired = true;
      out.emplace_back(fmt::format("<pair> {}-{}", name(m->pair_geom1[p]), name(m->pair_geom2[p])), from_pair(m, p));
    }
    if (paired) continue;
    for (int g = m->body_geomadr[body]; g < m->body_geomadr[body] + m->body_geomnum[body]; ++g) {
      out.emplace_back(name(g), combined(m, g, floor));
    }
  }
  return out;
}

// The mass-matrix diagonal at the nominal posture, per joint (model().joints() order).
std::vector<double> nominal_inertias(const RobotModel& model) {
  const mjModel* m = model.mj();
  const std::unique_ptr<mjData, decltype(&mj_deleteData)> d(mj_makeData(m), mj_deleteData);
  if (!d) throw std::bad_alloc();
  Eigen::Map<Eigen::VectorXd>(d->qpos, m->nq) = model.nominal_configuration();
  mj_fwdPosition(m, d.get());
  std::vector<double> inertia;
  for (const RobotJoint& joint : model.joints()) inertia.push_back(d->qM[m->dof_Madr[joint.dof]]);
  return inertia;
}

class SettingsResolver {
 public:
  explicit SettingsResolver(const RobotModel& model)
      : model_(model), yaml_(model.settings().driver), mjcf_(model.settings().model.filename().string()),
        urdf_(is_urdf(model.settings().model)) {}

  MujocoRobotSettings run() {
    gains();
    contact();
    step();
    derived_gains();
    return std::move(out_);
  }

 private:
  std::string where(const std::string& key) const { return model_.settings().where(key); }

  // Robot.yaml's gains on torque motors, else derived ones; the model's own on position servos.
  void gains() {
    const mjModel* m = model_.mj();
    const auto joints = model_.joints();
    inertia_ = nominal_inertias(model_);
    bool any_motor = false;
    for (std::size_t j = 0; j < joints.size(); ++j) {
      const RobotJoint& joint = joints[j];
      const JointServo servo = read_joint_servo(m, joint, mjcf_);
      const char* actuator = mj_id2name(m, mjOBJ_ACTUATOR, servo.actuator);
      ServoGains running{servo.kp, servo.kd};
      if (servo.kind == ServoKind::TorqueMotor) {
        any_motor = true;
        if (const ServoGains* given = yaml_.gains_of(joint.name)) {
          running = *given;
          out_.motor_gains.push_back({joint.name, *given, SettingSource::RobotYaml});
        } else {
          derived_.push_back(j);  // after the step is known: derived_gains()
          out_.motor_gains.push_back({joint.name, {}, SettingSource::PedilabDefault});
        }
      } else if (yaml_.overrides(joint.name)) {
        // Ambiguous: two servo loops, or a silent edit of the model's gains. The MJCF's are the robot's.
        throw ConfigError(fmt::format("{}: joint '{}' is driven by the position servo '{}' of {} (kp {:.6g}, kv {:.6g}): "
                                      "the driver adds no PD to it and does not override the model's gains; change them "
                                      "in the MJCF and remove this entry",
                                      where("driver.joint_servos." + joint.name), joint.name, actuator ? actuator : "?",
                                      mjcf_, m->actuator_gainprm[mjNGAIN * servo.actuator],
                                      -m->actuator_biasprm[mjNBIAS * servo.actuator + 2]));
      }
      gains_.push_back(running);
      limits_.push_back(std::min(-joint.torque_limit.lower, joint.torque_limit.upper));
    }
    if (yaml_.servo && !any_motor) {
      throw ConfigError(fmt::format("{}: every joint of {} has its own position servo: these gains would drive nothing; "
                                    "remove driver.servo",
                                    where("driver.servo"), mjcf_));
    }
  }

  // Each contact setting: robot.yaml's, else the model's soles on its floor, else pedilab's (a URDF).
  void contact() {
    const mjModel* m = model_.mj();
    const int floor = floor_geom(m);
    std::vector<std::pair<std::string, SoleContact>> contacts;
    if (!urdf_ && floor >= 0) contacts = sole_contacts(model_, floor);
    // The model's value of one field if every sole geom agrees on it; refused (naming the geoms)
    // where robot.yaml does not settle it.
    const auto agreed = [&](const char* key, auto field) {
      using Value = decltype(field(SoleContact{}));
      if (contacts.empty()) return std::optional<Value>();
      for (const auto& [name, c] : contacts) {
        if (field(c) != field(contacts.front().second)) {
          throw ConfigError(fmt::format("{}: missing: the soles' contacts with the floor in {} differ ({}: {}, {}: {}); "
                                        "robot.yaml must give driver.{}",
                                        where(std::string("driver.") + key), mjcf_, contacts.front().first,
                                        field(contacts.front().second), name, field(c), key));
        }
      }
      return std::optional<Value>(field(contacts.front().second));
    };

    if (yaml_.friction) {
      out_.friction = *yaml_.friction;
      out_.sources.friction = SettingSource::RobotYaml;
    } else if (const auto condim = agreed("friction", [](const SoleContact& c) { return c.condim; })) {
      const auto friction = agreed("friction", [](const SoleContact& c) { return c.friction; });
      if (*condim == 1 || !(*friction > 0.0)) {
        throw ConfigError(fmt::format("{}: missing: the soles' contact with the floor in {} is frictionless (condim {}, "
                                      "friction {}): robot.yaml must give driver.friction",
                                      where("driver.friction"), mjcf_, *condim, *friction));
      }
      out_.friction = *friction;
      out_.sources.friction = SettingSource::Model;
    } else {
      out_.friction = kDefaultFriction;
      out_.sources.friction = SettingSource::PedilabDefault;
    }

    if (yaml_.torsional_friction) {
      out_.torsional_friction = *yaml_.torsional_friction;
      out_.sources.torsional_friction = SettingSource::RobotYaml;
    } else if (const auto torsional = agreed("torsional_friction", [](const SoleContact& c) {
                 return c.condim >= 4 ? c.torsional : 0.0;
               })) {
      out_.torsional_friction = *torsional;
      out_.sources.torsional_friction = SettingSource::Model;
    } else {
      out_.torsional_friction = kDefaultTorsionalFriction;
      out_.sources.torsional_friction = SettingSource::PedilabDefault;
    }

    if (yaml_.contact_time_constant) {
      out_.contact_time_constant = *yaml_.contact_time_constant;
      out_.contact_damping_ratio = 1.0;
      out_.sources.contact = SettingSource::RobotYaml;
      return;
    }
    const auto time_constant = agreed("contact_time_constant", [](const SoleContact& c) { return c.solref[0]; });
    const auto damping_ratio = agreed("contact_time_constant", [](const SoleContact& c) { return c.solref[1]; });
    if (time_constant && *time_constant > 0.0) {
      out_.contact_time_constant = *time_constant;
      out_.contact_damping_ratio = *damping_ratio;
      out_.sources.contact = SettingSource::Model;
      return;
    }
    if (time_constant) {
      out_.notes.push_back(fmt::format("{}: the soles' solref ({}, {}) is in MuJoCo's direct form (stiffness, damping), "
                                       "not a time constant: pedilab's default contact time constant {} s",
                                       mjcf_, *time_constant, *damping_ratio, kDefaultContactTimeConstant));
    }
    out_.contact_time_constant = kDefaultContactTimeConstant;
    out_.contact_damping_ratio = 1.0;
    out_.sources.contact = SettingSource::PedilabDefault;
  }

  // Each motor joint without robot.yaml gains: the full torque at kDerivedGainFullTorqueError,
  // critically damped on the joint's inertia, no stiffer than the stability rule allows at the step.
  void derived_gains() {
    const double h = out_.timestep;
    // The critically damped servo's load (h w)^2 + 4 h w at the rule's bound 4 stability_share.
    const double hw = std::sqrt(4.0 + 4.0 * out_.stability_share) - 2.0;
    for (std::size_t j : derived_) {
      const double inertia = inertia_[j];
      const double kp = std::min(limits_[j] / kDerivedGainFullTorqueError, inertia * std::pow(hw / h, 2));
      const ServoGains gains{kp, 2.0 * std::sqrt(kp * inertia)};
      gains_[j] = gains;
      for (MotorGains& g : out_.motor_gains) {
        if (g.joint == model_.joints()[j].name) g.gains = gains;
      }
    }
  }

  // The largest stability load h^2 kp / I + 2 h kd / I over the joints with gains of their own
  // (derived ones follow the step) at step h, and its joint.
  std::pair<double, std::size_t> largest_load(double h) const {
    std::pair<double, std::size_t> worst{0.0, 0};
    for (std::size_t j = 0; j < gains_.size(); ++j) {
      if (std::find(derived_.begin(), derived_.end(), j) != derived_.end()) continue;
      const double load = (h * h * gains_[j].kp + 2.0 * h * gains_[j].kd) / inertia_[j];
      if (load > worst.first) worst = {load, j};
    }
    return worst;
  }

  // Within the servos' stability rule and MuJoCo's for the contact (time constant >= 2 steps).
  bool keeps_the_rules(double h) const {
    return largest_load(h).first <= 4.0 * out_.stability_share && out_.contact_time_constant >= 2.0 * h;
  }

  static std::optional<int> substeps_of(double h) {
    const double n = std::round(kControlPeriod / h);
    if (n < 1.0 || std::abs(n * h - kControlPeriod) > 1e-9 * kControlPeriod) return std::nullopt;
    return static_cast<int>(n);
  }

  void step() {
    if (yaml_.timestep) {
      out_.timestep = *yaml_.timestep;
      out_.sources.timestep = SettingSource::RobotYaml;
      if (yaml_.substeps) {
        out_.substeps = *yaml_.substeps;
        out_.sources.substeps = SettingSource::RobotYaml;
      } else if (const auto n = substeps_of(out_.timestep)) {
        out_.substeps = *n;
        out_.sources.substeps = SettingSource::PedilabDefault;
      } else {
        throw ConfigError(fmt::format("{}: {} s does not divide pedilab's {} s control period: give driver.substeps too",
                                      where("driver.timestep"), out_.timestep, kControlPeriod));
      }
    } else if (yaml_.substeps) {
      out_.substeps = *yaml_.substeps;
      out_.timestep = kControlPeriod / out_.substeps;
      out_.sources.timestep = out_.sources.substeps = SettingSource::RobotYaml;
    } else {
      search_step();
    }
    // MuJoCo itself keeps a contact time constant of at least two steps (its refsafe rule).
    if (out_.sources.contact != SettingSource::RobotYaml && out_.contact_time_constant < 2.0 * out_.timestep) {
      out_.notes.push_back(fmt::format("the contact time constant {} s is below two physics steps: {} s, as MuJoCo takes it",
                                       out_.contact_time_constant, 2.0 * out_.timestep));
      out_.contact_time_constant = 2.0 * out_.timestep;
    } else if (out_.contact_time_constant < 2.0 * out_.timestep) {
      throw ConfigError(fmt::format("{}: must be at least two timesteps ({} s), got {}", where("driver.contact_time_constant"),
                                    2.0 * out_.timestep, out_.contact_time_constant));
    }
  }

  // The model's step where it divides the control period and keeps the rules, else pedilab's:
  // the largest period / n that keeps them, not above kDefaultTimestep nor the model's step.
  void search_step() {
    out_.sources.substeps = SettingSource::PedilabDefault;
    const double model_step = model_.mj()->opt.timestep;
    if (!urdf_) {
      if (const auto n = substeps_of(model_step); n && keeps_the_rules(model_step)) {
        out_.timestep = model_step;
        out_.substeps = *n;
        out_.sources.timestep = SettingSource::Model;
        return;
      }
    }
    const double cap = urdf_ ? kDefaultTimestep : std::min(kDefaultTimestep, model_step);
    int n = std::max(1, static_cast<int>(std::ceil(kControlPeriod / cap * (1.0 - 1e-9))));
    while (n < kMaxSubsteps && !keeps_the_rules(kControlPeriod / n)) ++n;
    out_.substeps = n;
    out_.timestep = kControlPeriod / n;
    out_.sources.timestep = SettingSource::PedilabDefault;
    if (urdf_ && out_.timestep == kDefaultTimestep) return;  // pedilab's stated step for a URDF: no surprise
    const double model = urdf_ ? kDefaultTimestep : model_step;
    std::string why;
    if (!substeps_of(model)) {
      why = fmt::format(" does not divide pedilab's {} s control period", kControlPeriod);
    } else if (const auto [load, j] = largest_load(model); load > 4.0 * out_.stability_share) {
      why = fmt::format(" would cut the servo gains of joint '{}' to {:.0f} % (stability load {:.3g})",
                        model_.joints()[j].name, 100.0 * 4.0 * out_.stability_share / load, load);
    } else {
      why = fmt::format(" is more than half the contact time constant {} s", out_.contact_time_constant);
    }
    if (!urdf_ && out_.timestep == kDefaultTimestep) {
      out_.notes.push_back(fmt::format("{}'s timestep {} s{}: the physics step is pedilab's, {} s ({} per {} s control "
                                       "period)",
                                       mjcf_, model, why, out_.timestep, out_.substeps, kControlPeriod));
      return;
    }
    const auto [load, j] = largest_load(out_.timestep);
    const bool kept = keeps_the_rules(out_.timestep);
    out_.notes.push_back(fmt::format(
        "{}{}: the physics step is {:.6g} s ({} per {} s control period), {}{}",
        urdf_ ? fmt::format("pedilab's step for a URDF, {} s,", model) : fmt::format("{}'s timestep {} s", mjcf_, model),
        why, out_.timestep, out_.substeps, kControlPeriod,
        kept ? fmt::format("the largest up to pedilab's {} s that keeps every servo stable and the contact time constant "
                           "at least two steps",
                           kDefaultTimestep)
             : std::string("the shortest pedilab takes: gains above the stability rule are cut"),
        load > 0.0 ? fmt::format(" (largest stability load {:.3g}, joint '{}')", load, model_.joints()[j].name) : ""));
  }

  const RobotModel& model_;
  const RobotDriverSettings& yaml_;
  std::string mjcf_;
  bool urdf_;
  MujocoRobotSettings out_;
  std::vector<double> inertia_;    // per joint, the mass-matrix diagonal at the nominal posture
  std::vector<ServoGains> gains_;  // per joint, as the servo will run before any reduction
  std::vector<double> limits_;     // per joint, the smaller side of its torque limit [N m]
  std::vector<std::size_t> derived_;  // the joints whose gains are derived (torque motors without robot.yaml's)
};

}  // namespace

const char* to_string(SettingSource source) {
  switch (source) {
    case SettingSource::Model: return "model";
    case SettingSource::RobotYaml: return "robot.yaml";
    case SettingSource::PedilabDefault: return "pedilab default";
  }
  return "?";
}

const MotorGains* MujocoRobotSettings::gains_of(std::string_view joint) const {
  for (const MotorGains& g : motor_gains) {
    if (g.joint == joint) return &g;
  }
  return nullptr;
}

MujocoRobotSettings mujoco_robot_settings_for(const RobotModel& model) { return SettingsResolver(model).run(); }

}  // namespace pedilab
