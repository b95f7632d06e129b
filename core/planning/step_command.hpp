#pragma once
// One command of the paper's Table II: what to do in the next interval.

#include <array>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "core/lipm/axis_types.hpp"
#include "core/lipm/interval_problem_check.hpp"
#include "core/planning/state.hpp"

namespace pedilab {

struct StepCommand {
  StepFoot foot = StepFoot::Stay;  // L / R: kick and step by that foot; S: stay on both feet
  // L / R: landing sole centre of the kicking foot; S: horizontal COM target (z unused) [m].
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  // L / R: the landing foot's heading about z, world frame [rad] (scenarios: yaw_deg); S: unused.
  double yaw = 0.0;
  double T = 0.7;                  // interval length [s]
  double beta = 0.5;               // kick responsivity of the ZMP function (10)
  double lift = 0.02;              // swing foot lift height hK [m]
  Eigen::Vector2d alpha{1.0, 1.0};  // goal velocity ratios alpha_x, alpha_y of eq. (24)
  double com_height = 0.29;        // COM height at the end of the interval dzGT [m]
  std::array<RelaxationWeights, 2> weights{};  // q1..q4 for x and y
};

// Refuses non-finite values (yaw included), T <= 0, beta <= 0, lift < 0, alpha < 0, com_height <= 0 and weights
// that are not positive; keys are named as in scenario files.
std::optional<FieldError> check_step_command(const StepCommand& command);

}  // namespace pedilab
