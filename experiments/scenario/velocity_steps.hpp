#pragma once
// Walk commands as velocities (the paper's semiautomatic pedipulation from the next desired foot
// placement): a scenario's `velocity_commands` become its step commands, one interval of the
// defaults' T at a time, each from the command in force when the interval starts.
//
// The rule (per interval k from t_k, velocity v = (vx, vy) in the walk's own axes and the yaw rate
// r in force at t_k):
// - walking (v != 0 or r != 0): the kicking foot (left first, unless vy < 0, or vy = 0 and r < 0;
//   then alternating) lands turned by r T from the stance foot's heading, at the stance sole plus
//   (vx T, +-w + vy T) in the frame halfway between the two headings, w the initial stance's
//   lateral width, + for the left foot. Each foot then moves 2 v T and turns 2 r T per stride, the
//   COM v and the heading r on average. A lateral step never brings the feet closer than w / 2 (no
//   crossing): the target is moved out to it.
// - stopping (v = 0, r = 0): one closing step, the trailing foot (in the walk's heading) beside the
//   stance sole at width w and turned to its heading (none if the feet already stand so), then
//   stays (S, COM target the stance's centre, alpha 0) until the next command; after the last
//   command, which must be a stop, two stays.
// The queue is made when the scenario is read, so playback and online drives get the same steps;
// moving a placement from the measured state is the stepping layer's work (core/stepping).
// The scenario reader bounds the turn per step (kMaxStepYaw) and refuses a faster yaw rate.

#include <vector>

#include <Eigen/Core>

#include "core/planning/state.hpp"

namespace pedilab {

// The largest turn of a landing foot from its stance foot's heading [rad], for given steps and the
// velocity rule alike: at UT-mu2's stance (sole centres 9.4 cm apart, soles 6.9 cm wide) a turned
// sole's inner corner then stays about 1 cm clear of the other sole.
inline constexpr double kMaxStepYaw = 15.0 / kDegreesPerRadian;

struct VelocityCommand {
  double t = 0.0;                                    // [s] from the start
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // vx, vy [m/s], the walk's axes
  double yaw_rate = 0.0;                             // [rad/s] (scenarios: deg/s)
  bool stops() const { return velocity.isZero(0.0) && yaw_rate == 0.0; }
};

struct VelocityStep {
  StepFoot foot = StepFoot::Stay;
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  // as StepCommand::target
  double yaw = 0.0;                                  // as StepCommand::yaw
};

// `commands` start at t = 0, strictly increasing in t, the last a stop; `T` > 0 the interval.
std::vector<VelocityStep> velocity_steps(const std::vector<VelocityCommand>& commands, const Feet& initial, double T);

}  // namespace pedilab
