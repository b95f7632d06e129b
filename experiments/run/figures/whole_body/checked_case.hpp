#pragma once
// Shared by the whole-body check's figures: a case planned and checked on the full multibody
// model, and the left-leg torque figure Fig. 14 and Fig. 15 both draw.

#include <string>
#include <vector>

#include "core/whole_body/whole_body_pipeline.hpp"
#include "core/whole_body/whole_body_target.hpp"
#include "experiments/run/figures/figure_registry.hpp"

namespace pedilab {

struct CheckedCase {
  PlanRun run;
  std::vector<WholeBodyTarget> targets;
  WholeBodyResult result;
};

// Plans `scenario` with `planner`, samples its targets and runs the whole-body check on them.
CheckedCase check_case(const FigureContext& context, const std::string& planner, const Scenario& scenario);

// A sentence on the IK's first failure, or empty when it reached every sample.
std::string ik_note(const WholeBodyResult& r);

// The left leg's joint torques of the case, each against its limit (Fig. 14, Fig. 15).
FigureSection leg_torque_figure(const FigureCase& c, const FigureContext& context, const std::string& key,
                                const std::string& paper_figure);

}  // namespace pedilab
