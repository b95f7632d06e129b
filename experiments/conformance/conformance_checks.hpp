#pragma once
// The planner conformance checks, written once: the GoogleTest suite (tests/conformance) runs them
// over every registered planner and shipped scenario, and the Python module's check_planner() over
// any planner, a Python one included. Each check returns its failures as messages (empty: passed):
//   finite:        every sample finite, every interval solved;
//   initial_state: every interval starts exactly at the state the previous one reached;
//   lipm:          every interval an exact solution of eq. (3) with its own ZMP (independent RK4),
//                  its planned end state and start ZMP the trajectory's own;
//   deterministic: the same request gives the same plan, whatever the workspace planned before;
//   bad_commands:  bad commands and states refused naming the key (T, beta, weights.y, com, steps);
//   landing:       every L/R interval's kicking foot lands where its plan's end feet say and the
//                  other stays: on the command's target, or for planners that choose footsteps
//                  (PlannerTraits::chooses_footsteps) inside their landing region; at the
//                  commanded heading, turned by its swing;
//   turning:       planners whose traits say they do not turn (PlannerTraits::turns false) refuse
//                  a scenario's turning step naming yaw_deg (its other checks are skipped);
//   zmp_support:   for planners declaring a hard ZMP constraint, the LIPM ZMP inside the support
//                  region every 0.1 ms, and the interval's end `margin` inside;
//   settings:      settings without the robot's sole (or with a bad one) refused at construction.

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "core/planning/registry.hpp"
#include "experiments/plan/plan_runner.hpp"
#include "experiments/scenario/scenario.hpp"

namespace pedilab {

using CheckFailures = std::vector<std::string>;

CheckFailures check_finite_and_solved(const PlanRun& run, const SoleGeometry& sole);
CheckFailures check_initial_states(const Scenario& scenario, const PlanRun& run);
CheckFailures check_lipm_solution(const PlanRun& run);
// Replans with `used_workspace` (which planned `run`) and compares.
CheckFailures check_deterministic(const Planner& planner, PlannerWorkspace& used_workspace, const Scenario& scenario,
                                  const PlanRun& run);
CheckFailures check_bad_commands_refused(const Planner& planner, const Scenario& scenario);
CheckFailures check_landings(const PlannerTraits& traits, const Planner& planner, const PlanRun& run);
// For planners whose traits say they do not turn, on a scenario that does: the first turning step
// is refused with InvalidCommand("yaw_deg").
CheckFailures check_turning_refused(const Planner& planner, PlannerWorkspace& workspace, const Scenario& scenario);
bool turns(const Scenario& scenario);
CheckFailures check_zmp_in_support(const ZmpConstraintTrait& trait, const PlanRun& run, const SoleGeometry& sole);
// `good` are valid settings (the robot's): they must be accepted, the broken variants refused.
CheckFailures check_settings_refused(const PlannerRegistry::Entry& entry, const PlannerSettings& good);

struct ConformanceFailure {
  std::string check;     // finite, initial_state, ... (above)
  std::string scenario;  // the scenario's name; empty for the settings check
  std::string message;
};

struct ConformanceReport {
  std::string planner;
  std::vector<std::string> scenarios;  // names, in the order checked
  std::vector<std::string> checks;     // the checks run
  std::vector<ConformanceFailure> failures;
  bool passed() const { return failures.empty(); }
};

// Every check above on `entry` (its default options, `settings`) and each scenario file. A
// planner that throws while planning a scenario fails that scenario's checks with the message.
ConformanceReport check_planner_conformance(const PlannerRegistry::Entry& entry, const PlannerSettings& settings,
                                            std::span<const std::filesystem::path> scenarios);

}  // namespace pedilab
