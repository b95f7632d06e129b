#pragma once
// Planned motions for the whole-body tests: every shipped scenario with every registered planner,
// the forward walk of the whole-body issue and a slow sway (both with the paper's planner, bcr).

#include <algorithm>
#include <cmath>
#include <exception>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/planning/plan_sequence.hpp"
#include "core/robot/robot_model.hpp"
#include "core/whole_body/whole_body_target.hpp"
#include "experiments/registry/default_registries.hpp"
#include "experiments/scenario/scenario.hpp"
#include "tests/support/shipped_robot.hpp"

namespace pedilab::test {

// One model for the whole test binary: loading it is the expensive part and it is immutable.
inline std::shared_ptr<const RobotModel> robot() { return shipped_robot(); }

struct PlannedMotion {
  std::string name;
  PlannerState initial;
  std::vector<StepCommand> commands;
  std::vector<IntervalPlan> plans;
};

inline StepCommand command(StepFoot foot, const Eigen::Vector3d& target, double T = 0.7, double alpha = 1.0) {
  StepCommand c;
  c.foot = foot;
  c.target = target;
  c.T = T;
  c.beta = 0.5;
  c.lift = 0.02;
  c.alpha = {alpha, alpha};
  c.com_height = 0.29;
  c.weights = {RelaxationWeights{16, 0.1, 2, 18}, RelaxationWeights{20, 0.12, 1, 20}};
  return c;
}

inline PlannerState standing_start() {
  PlannerState s;
  s.feet.right = {0.0, -0.047, 0.0};
  s.feet.left = {0.0, 0.047, 0.0};
  s.com.position = {0.0, 0.0, 0.29};
  return s;
}

inline void plan(PlannedMotion& motion, const std::string& planner = "bcr") {
  const auto p = default_registries().planners.create(planner, test::robot_planner_settings());
  const auto workspace = p->make_workspace();
  plan_sequence(*p, *workspace, motion.initial, motion.commands, motion.plans);
}

// Four steps forward (L, R, L, R by 0.05 m), then three stay intervals with alpha = 0 (stop).
inline PlannedMotion forward_walk() {
  PlannedMotion m{"forward walk", standing_start(), {}, {}};
  m.commands = {command(StepFoot::Left, {0.05, 0.047, 0}), command(StepFoot::Right, {0.10, -0.047, 0}),
                command(StepFoot::Left, {0.15, 0.047, 0}), command(StepFoot::Right, {0.20, -0.047, 0})};
  for (int i = 0; i < 3; ++i) m.commands.push_back(command(StepFoot::Stay, {0.20, 0.0, 0}, 0.7, 0.0));
  plan(m);
  return m;
}

// Both feet stay; the COM sways 10 mm to each side and back over 4 s intervals with a gentle ZMP
// (beta 0.2): the COM accelerates little, so the angular momentum the LIPM neglects stays small.
inline PlannedMotion slow_sway() {
  PlannedMotion m{"slow sway", standing_start(), {}, {}};
  for (double y : {0.01, -0.01, 0.0}) {
    StepCommand c = command(StepFoot::Stay, {0.01, y, 0}, 4.0, 0.0);
    c.beta = 0.2;
    m.commands.push_back(c);
  }
  plan(m);
  return m;
}

// The instants where the planned motion is not smooth: interval boundaries (the ZMP may jump)
// and lift-offs (the swing foot starts with a vertical acceleration step).
inline std::vector<double> transition_times(const PlannedMotion& motion) {
  std::vector<double> out;
  double start = 0.0;
  for (const IntervalPlan& p : motion.plans) {
    out.push_back(start);
    if (p.swing.active) out.push_back(start + p.lift_off_time);
    start += p.T;
  }
  out.push_back(start);
  return out;
}

inline double distance_to_transition(const PlannedMotion& motion, double t) {
  double d = 1e9;
  for (double s : transition_times(motion)) d = std::min(d, std::abs(t - s));
  return d;
}

inline std::vector<WholeBodyTarget> targets_of(const PlannedMotion& motion, double dt) {
  std::vector<WholeBodyTarget> targets;
  sample_plan_targets(motion.plans, dt, targets);
  return targets;
}

// Every shipped scenario (experiments/scenarios/*.yaml) planned by every registered planner, in
// file-name order. A planner that refuses a scenario is reported in `refused` (the planner
// conformance suite owns that question), not silently dropped.
inline std::vector<PlannedMotion> shipped_scenario_motions(std::vector<std::string>& refused) {
  namespace fs = std::filesystem;
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(fs::path(PEDILAB_SOURCE_DIR) / "experiments" / "scenarios")) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  std::vector<PlannedMotion> out;
  for (const fs::path& file : files) {
    const Scenario scenario = load_scenario(file);
    for (const std::string& planner : default_registries().planners.names()) {
      PlannedMotion m{scenario.name + " / " + planner, scenario.initial, scenario.steps, {}};
      try {
        plan(m, planner);
      } catch (const std::exception& e) {
        refused.push_back(m.name + ": " + e.what());
        continue;
      }
      out.push_back(std::move(m));
    }
  }
  return out;
}

// Every motion the "IK reaches every sample" test covers: the shipped scenarios with every
// planner, and the two motions above.
inline std::vector<PlannedMotion> shipped_motions(std::vector<std::string>& refused) {
  std::vector<PlannedMotion> out = shipped_scenario_motions(refused);
  out.push_back(forward_walk());
  out.push_back(slow_sway());
  return out;
}

}  // namespace pedilab::test
