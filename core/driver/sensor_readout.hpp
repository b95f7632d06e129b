#pragma once
// The simulated robot's ankle force/torque sensors and trunk IMU (core/robot/robot_sensors.hpp) as
// its controller reads them: MuJoCo's sensor values of each physics step, averaged over the
// control period as the contact forces are (each at the state a step starts from, as MuJoCo's
// acceleration-stage sensors and the contact forces are computed), rotated into world axes for the
// feet, then the sensor perturbation (latency, noise, bias) and the ZMPs from the sensed wrenches.
//
// Sign: MuJoCo's <force>/<torque> give the wrench the foot body receives from its parent (the ankle
// link), in the site frame, the torque about the site. The wrench the foot passes up to the leg,
// what FootWrench reports, is its negative: with the foot at rest, the floor's force on the sole
// minus the foot's weight below the sensor.
//
// One per MujocoRobot; nothing allocates after construction.

#include <array>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "core/driver/gaussian_noise.hpp"
#include "core/driver/model_perturbation.hpp"
#include "core/driver/robot_driver.hpp"
#include "core/robot/robot_sensors.hpp"

namespace pedilab {

class SensorReadout {
 public:
  // `max_latency` [s] and `control_period` [s] size the latency history.
  SensorReadout(const RobotSensors& sensors, double control_period, double max_latency);

  void set_perturbation(const SensorPerturbation& p) { perturbation_ = p; }
  // From rest: the history is emptied and `d`'s reading (after a full mj_forward) is the period's,
  // for the finish() of the reset's measurement; the noise restarts from the perturbation's seed.
  void reset(const mjModel* m, const mjData* d);
  // At the start of each control period.
  void begin_period();
  // After each physics step (mj_step2): its sensor values, at the state the step started from.
  void accumulate(const mjModel* m, const mjData* d);
  // At the end of the control period (`time`, after mj_step1): the period's mean into the history,
  // and the measurement's sensed fields from the (delayed, noisy) reading. `d` gives the sensor
  // sites' current positions.
  void finish(const mjModel* m, const mjData* d, double time, double ground_height, double contact_threshold,
              RobotMeasurement& out);

 private:
  // One reading: per foot its sensor point, force and torque about that point (world), then the
  // gyro and the accelerometer (trunk frame).
  using Reading = Eigen::Matrix<double, 24, 1>;
  static constexpr int kGyro = 18, kAccelerometer = 21;
  void push(double time, const Reading& r);
  void delayed(double time, Reading& out) const;  // the history at `time`, linear between entries
  void publish(const Reading& r, double ground_height, double contact_threshold, RobotMeasurement& out) const;

  RobotSensors sensors_;
  SensorPerturbation perturbation_;
  GaussianNoise noise_;
  // Sums over the current period's physics steps.
  std::array<Eigen::Vector3d, 2> force_sum_, moment_sum_;  // world; moment about the world origin
  Eigen::Vector3d gyro_sum_ = Eigen::Vector3d::Zero(), accelerometer_sum_ = Eigen::Vector3d::Zero();
  int steps_ = 0;
  // Ring buffer of (time, reading), oldest first from head_.
  std::vector<double> times_;
  std::vector<Reading, Eigen::aligned_allocator<Reading>> readings_;
  std::size_t head_ = 0, size_ = 0;
  Reading reading_ = Reading::Zero(), sensed_ = Reading::Zero();
};

}  // namespace pedilab
