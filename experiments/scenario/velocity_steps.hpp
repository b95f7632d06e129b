#pragma once
// Walk commands as velocities (the paper's semiautomatic pedipulation from the next desired foot
// placement): a scenario's `velocity_commands` become its step commands, one interval of the
// defaults' T at a time, each from the command in force when the interval starts.
//
// The rule (per interval k from t_k, velocity v = (vx, vy) in force at t_k):
// - walking (v != 0): the kicking foot (left first, unless vy < 0; then alternating) lands at the
//   stance sole plus (vx T, +-w + vy T), w the initial stance's lateral width, + for the left foot.
//   Each foot then moves 2 v T per stride and the COM v on average. A lateral step never brings the
//   feet closer than w / 2 (no crossing): the target is moved out to it.
// - stopping (v = 0): one closing step, the trailing foot beside the stance sole at width w (none
//   if the feet already stand so), then stays (S, COM target the stance's centre, alpha 0) until
//   the next command; after the last command, which must be a stop, two stays.
// The queue is made when the scenario is read, so playback and online drives get the same steps;
// moving a placement from the measured state is the stepping layer's work (core/stepping).
// Turning is not built: a command's yaw_rate must be 0 (the scenario reader refuses others).

#include <vector>

#include <Eigen/Core>

#include "core/planning/state.hpp"

namespace pedilab {

struct VelocityCommand {
  double t = 0.0;                                    // [s] from the start
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // vx, vy [m/s]
  bool stops() const { return velocity.isZero(0.0); }
};

struct VelocityStep {
  StepFoot foot = StepFoot::Stay;
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  // as StepCommand::target
};

// `commands` start at t = 0, strictly increasing in t, the last a stop; `T` > 0 the interval.
std::vector<VelocityStep> velocity_steps(const std::vector<VelocityCommand>& commands, const Feet& initial, double T);

}  // namespace pedilab
