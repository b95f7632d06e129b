#pragma once
// The robot driver contract: what a walking controller needs from a robot, simulated or real. A
// fixed control period; reset to an initial posture; joint position (and velocity) references
// that the robot's joint servos track; one control period at a time; and the measurements a
// humanoid's sensors give (joints, base pose, COM, foot contact forces and the ZMP from them, the
// ankles' force/torque sensors and the trunk's IMU). An external force on the trunk stands for a
// push (in simulation applied, on a real robot unused).

#include <stdexcept>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/planning/state.hpp"
#include "core/robot/robot_model.hpp"

namespace pedilab {

// The simulated (or measured) state stopped being finite or exploded: never passed on silently.
class SimulationDiverged : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A six-axis force/torque sensor at a foot's ankle: the wrench the foot receives from the floor
// through the sole, as the sensor measures it (MuJoCo <force>/<torque> sensors at a site),
// expressed in WORLD axes (rotated from the sensor frame), torque about `position`. What the foot
// below the sensor weighs and accelerates is part of it: in the air it reads minus the foot's
// weight (UT-mu2's foot link below its sensor is massless).
struct FootWrench {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // sensor point, world [m]
  Eigen::Vector3d force = Eigen::Vector3d::Zero();     // [N], +z when the floor pushes the foot up
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();    // [N m] about `position`
};

struct FootMeasurement {
  Eigen::Vector3d sole_centre = Eigen::Vector3d::Zero();  // world [m]
  double yaw = 0.0;  // the foot's heading: its x axis about the world z [rad] (Feet::left_yaw)
  double normal_force = 0.0;                              // vertical force of the floor on this sole [N] (true contact)
  FootWrench wrench;                                      // sensed (after any sensor perturbation)
  // The foot's ZMP from its sensor on the floor plane (z = ground height), world: the point where
  // the sensed wrench's horizontal moment vanishes, p = s + (-tau_y - f_x d, tau_x - f_y d) / f_z with
  // d the sensor's height above that plane (Kajita et al., Introduction to Humanoid Robotics, ch. 3).
  Eigen::Vector2d cop = Eigen::Vector2d::Zero();
  bool cop_defined = false;                               // sensed fz above the contact threshold
};

// The IMU on the trunk (a site at the trunk body's origin, trunk axes).
struct ImuMeasurement {
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();           // [rad/s], trunk frame
  Eigen::Vector3d accelerometer = Eigen::Vector3d::Zero();  // [m/s^2] specific force, trunk frame (+g up at rest)
};

// One measurement, taken at the end of a control period. Forces and torques are the means over
// the period just simulated; positions and velocities are the state at `time`.
struct RobotMeasurement {
  double time = 0.0;                                          // driver clock [s]
  ComState com;                                               // whole-body COM, world frame
  Eigen::Vector3d base_position = Eigen::Vector3d::Zero();    // trunk frame origin, world [m]
  Eigen::Quaterniond base_orientation = Eigen::Quaterniond::Identity();
  FootMeasurement left;
  FootMeasurement right;
  double normal_force = 0.0;                                  // all floor contacts [N]
  // Centre of pressure of every floor contact on the floor plane (the measured ZMP); defined
  // while the floor carries at least the driver's contact threshold.
  Eigen::Vector2d zmp = Eigen::Vector2d::Zero();
  bool zmp_defined = false;
  ImuMeasurement imu;                                         // sensed (after any sensor perturbation)
  // The ZMP from both feet's sensors (Kajita ch. 3): p = (p_L f_zL + p_R f_zR) / (f_zL + f_zR) over
  // the feet whose cop is defined; defined while at least one is.
  Eigen::Vector2d zmp_sensed = Eigen::Vector2d::Zero();
  bool zmp_sensed_defined = false;
  Eigen::VectorXd joint_positions;                            // model().joints() order [rad]
  Eigen::VectorXd joint_velocities;                           // [rad/s]
  Eigen::VectorXd joint_torques;                              // applied (after saturation) [N m]
  // A body other than the two feet touching the floor (its MJCF body id), -1 if none.
  int off_sole_contact_body = -1;
  bool self_contact = false;                                  // two bodies of the robot touch

  const FootMeasurement& foot(StepFoot f) const { return f == StepFoot::Left ? left : right; }
};

class RobotDriver {
 public:
  virtual ~RobotDriver() = default;

  virtual const RobotModel& model() const = 0;
  virtual double control_period() const = 0;  // [s]
  // The floor height the ZMP is measured on [m].
  virtual double ground_height() const = 0;
  // The contact force below which a sole (or the floor as a whole) counts as unloaded [N].
  virtual double contact_threshold() const = 0;

  // Starts from rest at `qpos` (model().nq(): base pose, then joints in MJCF order), with the
  // joint references set to hold that posture and no external force; the clock restarts at 0.
  virtual void reset(const Eigen::Ref<const Eigen::VectorXd>& qpos) = 0;
  // Joint references (model().joints() order) at the current time; until the next command the
  // position reference advances with the velocity reference. Throws std::invalid_argument if a
  // reference is not finite or the sizes are wrong.
  virtual void command(const Eigen::Ref<const Eigen::VectorXd>& position,
                       const Eigen::Ref<const Eigen::VectorXd>& velocity) = 0;
  // A force on the trunk at its COM, world frame [N], held until changed.
  virtual void set_external_force(const Eigen::Vector3d& force) = 0;
  // Advances one control period. Throws SimulationDiverged if the state is no longer finite.
  virtual void step() = 0;
  virtual const RobotMeasurement& measurement() const = 0;
};

}  // namespace pedilab
