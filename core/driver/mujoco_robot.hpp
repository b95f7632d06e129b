#pragma once
// RobotDriver on a MuJoCo 2.2 simulation of the robot model standing on the MJCF's floor plane.
// Each instance owns its copy of the model (with the driver's timestep and foot friction, and any
// per-trial perturbation) and its mjData: one instance per run and thread; the RobotModel it
// starts from is shared read-only.
//
// Servos (core/driver/joint_servo.hpp), per physics step on each joint: on a torque motor the
// driver's tau = kp (q_ref - q) + kd (qd_ref - qd), saturated at the motor's limits; on a position
// servo the reference as the control (ctrl = gear q_ref), the actuator's own loop doing the rest;
// held for that step. Within a control period the position reference moves on with the velocity
// reference from the time it was given.
// With a latency L (a perturbation), the servos at time t track the references as they were at
// t - L (ReferenceHistory: exact, not rounded to a period).
// Contacts: the floor plane and both soles get the settings' friction and softness; every link
// collides with the floor, and the two legs with each other (the links of one leg, the arms and
// the trunk do not collide among themselves).
// Measurements (simulation truth): the COM is the true multibody COM and its velocity
// (mj_subtreeVel), the contact forces are MuJoCo's constraint forces of every floor contact,
// averaged over the control period, and the ZMP is their centre of pressure on the floor plane;
// the torques are the applied (saturated) actuator torques, averaged over the control period.

#include <memory>
#include <vector>

#include <mujoco/mujoco.h>

#include "core/driver/joint_servo.hpp"
#include "core/driver/model_perturbation.hpp"
#include "core/driver/mujoco_robot_settings.hpp"
#include "core/driver/reference_history.hpp"
#include "core/driver/robot_driver.hpp"

namespace pedilab {

// Throws std::invalid_argument naming the first bad setting.
void check_mujoco_robot_settings(const MujocoRobotSettings& settings);

class MujocoRobot final : public RobotDriver {
 public:
  // With the robot's own settings (mujoco_robot_settings_for: robot.yaml, the model, pedilab's
  // defaults).
  explicit MujocoRobot(std::shared_ptr<const RobotModel> model);
  // Throws ConfigError if the MJCF has no floor plane or a joint has no actuator the driver can run
  // (joint_servo.hpp), and std::invalid_argument for bad settings (naming the setting), also for a
  // motor joint without gains or a position-servo joint given gains (the MJCF's are used, never
  // overridden).
  MujocoRobot(std::shared_ptr<const RobotModel> model, const MujocoRobotSettings& settings);
  ~MujocoRobot() override;
  MujocoRobot(const MujocoRobot&) = delete;
  MujocoRobot& operator=(const MujocoRobot&) = delete;

  const RobotModel& model() const override { return *model_; }
  double control_period() const override { return settings_.control_period(); }
  double ground_height() const override { return ground_height_; }
  double contact_threshold() const override { return contact_threshold_; }

  void reset(const Eigen::Ref<const Eigen::VectorXd>& qpos) override;
  void command(const Eigen::Ref<const Eigen::VectorXd>& position,
               const Eigen::Ref<const Eigen::VectorXd>& velocity) override;
  void set_external_force(const Eigen::Vector3d& force) override;
  void step() override;
  const RobotMeasurement& measurement() const override { return measurement_; }

  // Replaces the previous perturbation by `p` (a default one restores the robot as modelled) and
  // resets to the nominal posture. Throws std::invalid_argument naming a bad field (the robot is
  // then unperturbed), also when the scaled gains would make a servo loop unstable on the
  // perturbed masses. Allocates nothing once mass_scale's size has been seen.
  void perturb(const ModelPerturbation& p);
  const ModelPerturbation& perturbation() const { return perturbation_; }

  const MujocoRobotSettings& settings() const { return settings_; }
  // Each joint's servo as it runs (model().joints() order): its kind, actuator, torque saturation
  // and gains, the robot's after the stability reduction times the perturbation's gain scale.
  const std::vector<JointServo>& servos() const { return servos_; }
  // The references the servos tracked in the last physics step (latency applied).
  const Eigen::VectorXd& servo_position_reference() const { return servo_position_; }
  const Eigen::VectorXd& servo_velocity_reference() const { return servo_velocity_; }
  const mjModel* mj_model() const { return m_; }
  const mjData* mj_data() const { return d_; }

 private:
  enum GeomRole : unsigned char { kFloorGeom, kLeftSoleGeom, kRightSoleGeom, kBodyGeom };
  void configure_contacts();    // timestep, floor, friction, contact softness, collision filter
  void configure_servos();      // each joint's actuator, torque limits, gains
  void apply(const ModelPerturbation& p);  // onto the robot's own model (perturb's work)
  // Throws std::invalid_argument if a servo loop is unstable on the current model (resets mjData).
  void check_servo_stability(double gain_scale);
  void clear_period_sums();
  void servo();                 // writes ctrl from the references and the current state
  void accumulate_torques();    // the joint torques applied during the step just taken
  void accumulate_contacts();   // the floor's wrench on the robot during the step just taken
  void check_state() const;     // throws SimulationDiverged
  void measure();               // fills measurement_ from the state (after mj_step1)

  std::shared_ptr<const RobotModel> model_;
  MujocoRobotSettings settings_;
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  double ground_height_ = 0.0;
  double contact_threshold_ = 0.0;
  std::vector<GeomRole> geom_role_;
  std::vector<JointServo> robot_servos_;  // as modelled, gains after the stability reduction
  std::vector<JointServo> servos_;        // as running: robot_servos_ with the perturbation's gain scale
  ModelPerturbation perturbation_;
  ReferenceHistory references_;          // as commanded; the servos track them perturbation_.latency late
  Eigen::VectorXd servo_position_, servo_velocity_;
  // Sums over the substeps of the current control period.
  Eigen::Vector3d force_sum_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment_sum_ = Eigen::Vector3d::Zero();  // about the world origin
  double left_fz_sum_ = 0.0, right_fz_sum_ = 0.0;
  Eigen::VectorXd torque_sum_;
  int off_sole_body_ = -1;
  bool self_contact_ = false;
  RobotMeasurement measurement_;
};

}  // namespace pedilab
