#pragma once
// Scenario files: the initial stance and COM, and the sequence of step commands (the paper's
// Table II), in YAML. Schema (every key shown is recognised; all but per-step overrides required):
//
//   name: walk-forward
//   description: one line            # optional
//   initial: {right_foot: [x, y, z], left_foot: [x, y, z], com: [x, y, z]}
//   weights: {x: [q1, q2, q3, q4], y: [q1, q2, q3, q4]}
//   defaults: {T: 0.7, beta: 0.5, lift: 0.02, alpha: [ax, ay], com_height: 0.29}
//   steps:
//     - {foot: L, target: [x, y, z]}       # L / R: kick and step by that foot to the sole centre
//     - {foot: R, target: [x, y, z], yaw_deg: 10}   # landing turned to that heading (world, deg;
//                                          # default: unchanged), at most kMaxStepYaw from the stance's
//     - {foot: S, target: [x, y]}          # S: stay on both feet, horizontal COM target
//     # any default, and weights: {x: [...], y: [...]} (either axis), may be overridden per step
//
// Instead of `steps`, velocity commands (experiments/scenario/velocity_steps.hpp has the rule
// that turns them into steps of the defaults' T; the stays get alpha [0, 0]):
//   velocity_commands:
//     - {t: 0.0, vx: 0.1, vy: 0.0}          # [s], [m/s]; t from 0, increasing
//     - {t: 1.4, vx: 0.05, vy: 0.0, yaw_rate: 15}  # turning left at 15 deg/s (|yaw_rate| T <= kMaxStepYaw)
//     - {t: 2.8, vx: 0.0, vy: 0.0}          # the last one a stop (vx = vy = yaw_rate = 0)
//
// Errors are ConfigError `file:line: key: reason`.

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/config/yaml_reader.hpp"
#include "core/planning/state.hpp"
#include "core/planning/step_command.hpp"
#include "experiments/scenario/velocity_steps.hpp"

namespace pedilab {

// The interval settings a scenario's `defaults` give (all of them) and a step or an experiment's
// variation may override (any of them).
struct IntervalSettings {
  double T = 0.0;
  double beta = 0.0;
  double lift = 0.0;
  Eigen::Vector2d alpha = Eigen::Vector2d::Zero();
  double com_height = 0.0;
  std::array<RelaxationWeights, 2> weights{};  // x, y
};

struct IntervalOverrides {
  std::optional<double> T, beta, lift, com_height;
  std::optional<Eigen::Vector2d> alpha;
  std::array<std::optional<RelaxationWeights>, 2> weights;  // x, y

  IntervalSettings applied_to(IntervalSettings settings) const;
};

struct StepSpec {
  StepFoot foot = StepFoot::Stay;
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  std::optional<double> yaw;    // [rad] the landing heading; none: the kicking foot's own
  IntervalOverrides overrides;  // the step's own values, over the defaults
};

struct Scenario {
  std::string name;
  std::string description;
  PlannerState initial;  // COM at rest
  IntervalSettings defaults;
  std::vector<VelocityCommand> velocity_commands;  // as written (empty: the steps were given)
  std::vector<StepSpec> specs;     // as written, or made from the velocity commands
  std::vector<StepCommand> steps;  // resolved: defaults, then each step's overrides

  // The same scenario with `variation` applied to its defaults (steps' own values still win),
  // as an experiment's parameter variation does.
  Scenario with_defaults(const IntervalOverrides& variation) const;
};

Scenario load_scenario(const std::filesystem::path& path);
// Parses scenario text; `file` names it in messages (the fuzz target enters here).
Scenario parse_scenario(const std::string& text, const std::string& file);

}  // namespace pedilab
