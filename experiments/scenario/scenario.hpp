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
//     - {foot: S, target: [x, y]}          # S: stay on both feet, horizontal COM target
//     # any default, and weights: {x: [...], y: [...]} (either axis), may be overridden per step
//
// Errors are ConfigError `file:line: key: reason`.

#include <filesystem>
#include <string>
#include <vector>

#include "core/config/yaml_reader.hpp"
#include "core/planning/state.hpp"
#include "core/planning/step_command.hpp"

namespace pedilab {

struct Scenario {
  std::string name;
  std::string description;
  PlannerState initial;  // COM at rest
  std::vector<StepCommand> steps;
};

Scenario load_scenario(const std::filesystem::path& path);
// Parses scenario text; `file` names it in messages (the fuzz target enters here).
Scenario parse_scenario(const std::string& text, const std::string& file);

}  // namespace pedilab
