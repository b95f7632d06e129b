#pragma once
// What a registered planner or interval solver declares about itself, in its registration: the
// suites (conformance, cross-check, allocation, benchmarks) and the report read these traits, so a
// new planner is tested for what it claims the moment it registers, with no list of names to edit.

#include <optional>
#include <string>

namespace pedilab {

// The planner's method, for grouping in the report and in the tuning studies: a name its
// registration gives (the built-in families: paper, cross-check, constrained-qp, spline-nlp,
// preview, mpc, dcm, adaptive). Two names mean something to the framework:
inline constexpr const char* kCrossCheckFamily = "cross-check";  // bcr's problem by a generic solver: must agree with bcr
inline constexpr const char* kExternalFamily = "external";      // registered by a plugin or from Python, unless it says

// The LIPM ZMP is held inside the support region as a hard constraint.
struct ZmpConstraintTrait {
  double margin = 0.0;        // [m] kept from every edge, with the default options
  std::string margin_option;  // the option that sets the margin ("" if fixed)
  // [m] how much of the margin the continuous trajectory may lose between the formulation's
  // constraint samples (0 for formulations constrained in closed form)
  double between_samples = 0.0;
};

struct PlannerTraits {
  std::string family = kExternalFamily;  // lower-case words joined by '-'
  // The publication the planner follows and, in a few words, where it differs.
  std::string reference;
  std::optional<ZmpConstraintTrait> zmp_constraint;
  // Cross-checks: the largest difference from bcr's boundary values (m and m/s) it must keep.
  std::optional<double> agreement_with_bcr;
  // The planner chooses where an L/R step lands (Planner::landing_region) instead of landing on
  // the command's target; the conformance suite checks the landing against that region.
  bool chooses_footsteps = false;
  // The planner plans steps that turn a foot (StepCommand::yaw, feet of any heading); one that
  // does not refuses such a request with InvalidCommand("yaw_deg").
  bool turns = true;
  // No heap allocation in plan() once the workspace has planned each interval shape once.
  bool allocation_free_when_warm = false;
  // What its iteration count counts; empty if it does not iterate.
  std::string iterations;
};

// The margin a configured planner keeps: the margin option's value if it has one.
class OptionValues;
std::optional<double> zmp_margin(const PlannerTraits& traits, const OptionValues& options);

}  // namespace pedilab
