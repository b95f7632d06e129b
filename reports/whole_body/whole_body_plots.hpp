#pragma once
// Figures of a whole-body check, after the paper: Fig. 7 (planned ZMP against the inverse-dynamics
// ZMP, x and y against t, the support region shaded) and Fig. 14 (the joint torques of one leg
// against t, with the joint's torque limits). The data are written into the scripts, so the figures stand alone.

#include <filesystem>
#include <span>
#include <string>

#include "core/robot/robot_model.hpp"
#include "core/whole_body/whole_body_pipeline.hpp"
#include "core/whole_body/whole_body_target.hpp"

namespace pedilab {

// <folder>/fig7_zmp_check.png. Throws PlotError.
void plot_zmp_check(const std::filesystem::path& folder, std::span<const WholeBodyTarget> targets,
                    const WholeBodyResult& result, const SoleGeometry& sole, const std::string& title);

// <folder>/<figure>_<side>_leg_torques.png (figure "fig14": Fig. 14): one panel per joint from the
// trunk to the foot; the times in `marks` (e.g. the interval seams, where the kicks are) as dotted
// lines. Throws PlotError.
void plot_leg_torques(const std::filesystem::path& folder, const RobotModel& model, const WholeBodyResult& result,
                      StepFoot leg, std::span<const double> marks, const std::string& title,
                      const std::string& figure = "fig14");

}  // namespace pedilab
