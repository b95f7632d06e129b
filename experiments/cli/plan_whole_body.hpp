#pragma once
// The robot part of `pedilab plan`: with --whole-body the check of the planned run (IK, inverse
// dynamics: joints.csv, dynamics.csv, metrics.json's "whole_body", the plots) and, with
// --render-strip, its snapshot strip. Built on the robot layer (experiments/robot/robot_layer.hpp).

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>

#include <nlohmann/json.hpp>

#include "experiments/cli/plan_command.hpp"
#include "experiments/plan/scenario_plan.hpp"

namespace pedilab {

// Writes into the staged output folder and sets metrics["whole_body"]; false if the IK did not
// reach every sample (said on `err`: the plan cannot be realised by this robot).
using WholeBodyPlanStep = std::function<bool(const std::filesystem::path& folder, nlohmann::json& metrics)>;

// Made before any work: the renderer first, so a machine without GL fails at once (exit 1) with
// nothing written. `planned` must outlive the step.
WholeBodyPlanStep prepare_whole_body_plan(const ScenarioPlan& planned, const PlanOptions& options,
                                          const std::string& title, std::ostream& out, std::ostream& err);

}  // namespace pedilab
