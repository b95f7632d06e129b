#pragma once
// Each foot's contact state from its ankle force/torque sensor, as a controller decides it: the
// sensed vertical force against an on-threshold and a lower off-threshold (hysteresis: noise near
// one threshold does not chatter), each crossing held for a minimum dwell before the state changes
// (a bounce shorter than the lift-off dwell is no lift-off). An event's time is when the force
// crossed its threshold, not when the dwell confirmed it.
//
// Thresholds are shares of the robot's weight m g: on 5 %, off 2 % (UT-mu2: 3.3 N and 1.3 N).
// The off-threshold is the driver's contact threshold (MujocoRobotSettings::contact_threshold_
// share); the on-threshold sits above it so that a swing foot's sensor, which reads minus the
// foot's weight below it and its inertia (and noise), does not count as loaded. Dwell: none for a
// touchdown (the support switches at the first loaded control period, 1 ms resolution); 10 ms for
// a lift-off: UT-mu2's landing foot rattles on its stiff servos and soft contact, unloaded for
// 1-6 ms at a time within the 50 ms after touching down (walk-forward, bcr), and a swing lasts
// hundreds of milliseconds.
//
// One per drive; update() allocates nothing.

#include <array>
#include <cmath>

#include "core/driver/robot_driver.hpp"

namespace pedilab {

struct ContactDetectorSettings {
  double on_share = 0.05;         // of m g: a foot not in contact is in contact once fz exceeds this
  double off_share = 0.02;        // of m g: a foot in contact leaves it once fz falls below this
  double touchdown_dwell = 0.0;   // [s] fz above on_share this long before the foot is in contact
  double lift_off_dwell = 0.01;   // [s] fz below off_share this long before it is not
};

// Throws std::invalid_argument naming the setting (0 < off_share <= on_share, dwells >= 0, finite).
void check_contact_detector_settings(const ContactDetectorSettings& settings);

class ContactDetector {
 public:
  // `weight` = m g [N]. Throws std::invalid_argument for bad settings or weight.
  ContactDetector(double weight, const ContactDetectorSettings& settings = {});

  // From `m`'s sensed forces without hysteresis (above the on-threshold: in contact), no events.
  void start(const RobotMeasurement& m);
  void update(const RobotMeasurement& m);

  bool in_contact(StepFoot foot) const { return state(foot).contact; }
  std::array<bool, 2> contact() const { return {feet_[0].contact, feet_[1].contact}; }
  // Whether the last update() changed the state: a touchdown (into contact) or a lift-off.
  bool touched_down(StepFoot foot) const { return state(foot).changed && state(foot).contact; }
  bool lifted_off(StepFoot foot) const { return state(foot).changed && !state(foot).contact; }
  // The time of the foot's last touchdown / lift-off (the crossing); -infinity if none yet.
  double touchdown_time(StepFoot foot) const { return state(foot).touchdown; }
  double lift_off_time(StepFoot foot) const { return state(foot).lift_off; }
  // The crossing that began the current state (the last touchdown or lift-off time).
  double since(StepFoot foot) const { return in_contact(foot) ? touchdown_time(foot) : lift_off_time(foot); }

  double on_threshold() const { return on_; }
  double off_threshold() const { return off_; }
  const ContactDetectorSettings& settings() const { return settings_; }

 private:
  struct FootState {
    bool contact = false;
    bool changed = false;
    bool pending = false;        // a crossing waiting for its dwell
    double crossed = 0.0;        // when it crossed
    double touchdown = -INFINITY;
    double lift_off = -INFINITY;
  };
  const FootState& state(StepFoot foot) const { return feet_[foot == StepFoot::Left ? 0 : 1]; }
  void update(FootState& s, double fz, double time) const;

  ContactDetectorSettings settings_;
  double on_ = 0.0, off_ = 0.0;
  std::array<FootState, 2> feet_{};
};

}  // namespace pedilab
