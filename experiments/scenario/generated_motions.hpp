#pragma once
// Generated motions: an experiment's `scenarios:` item `{generate: {...}}` stands for `count`
// scenarios drawn from ranges and probabilities, reproducible from the seed, written into the run
// folder (scenarios/<name>.yaml) and fingerprinted in the journal like any scenario file:
//
//   scenarios:
//     - generate:
//         count: 12               # scenarios
//         seed: 3
//         steps: [4, 8]           # L/R steps per motion, uniform integer
//         step_length: [0.0, 0.06]  # m forward per step, uniform per step
//         step_width: [0.09, 0.11]  # m between the feet, per motion
//         T: [0.5, 0.8]           # s per interval, per motion
//         turn_deg: [-45, 45]     # the motion's whole turn, spread evenly over its steps
//         side_kick: 0.2          # probability per step of a side step (a lateral shift instead of a stride)
//         stop: 1.0               # probability the motion ends standing (the feet closed, then a stop)
//         com_height: 0.29        # m (the robot's nominal; UT-mu2's by default)
//
// Each step walks a frame (position, heading): a stride advances it along its heading (a side step
// shifts it sideways by kSideShift, out to the stepping foot's side), the heading turns by the motion's
// turn / steps, and the stepping foot lands half the width to its side of the frame, facing the
// heading. The paper's weights (10, 0.1, 1, 20) on both axes, beta 0.5, lift 0.02. Whether a
// robot's legs reach the longest step the ranges allow is checked against the robot when the run
// loads it (longest_generated_step).

#include <string>
#include <utility>
#include <vector>

#include "core/config/yaml_reader.hpp"

namespace pedilab {

inline constexpr double kSideShift = 0.04;  // [m] a side step's lateral shift

struct MotionGenerator {
  std::string key;   // "scenarios[2].generate", for messages
  int line = 0;      // its line in the experiment file
  int count = 1;
  unsigned seed = 0;
  std::pair<int, int> steps{4, 4};
  std::pair<double, double> step_length{0.05, 0.05};  // [m]
  std::pair<double, double> step_width{0.094, 0.094};  // [m]
  std::pair<double, double> T{0.5, 0.5};              // [s]
  std::pair<double, double> turn_deg{0.0, 0.0};
  double side_kick = 0.0;
  double stop = 1.0;
  double com_height = 0.29;  // [m]
};

// The block at `node` (`key`, e.g. "scenarios[2].generate"); ConfigError naming file, key and value.
MotionGenerator read_motion_generator(const YamlReader& r, const YAML::Node& node, const std::string& key);

struct GeneratedScenario {
  std::string name;  // "<experiment block>-<i>": gen<k>-<i>, k the block's index among the generate items
  std::string text;  // the scenario file, as written into the run folder
};

// The block's `count` scenarios; `block` numbers it among the experiment's generate items.
std::vector<GeneratedScenario> generate_motions(const MotionGenerator& g, int block);

// The longest horizontal distance from the stance foot's sole centre to a landing the ranges
// allow [m] (the longest stride with a side shift, at the widest stance).
double longest_generated_step(const MotionGenerator& g);

}  // namespace pedilab
