// Fig. 14: the left-leg joint torques of the whole-body check (the paper's walk).
#include "experiments/run/figures/whole_body/checked_case.hpp"

namespace pedilab {

namespace {

FigureSection draw_fig14(const FigureCase& c, const FigureContext& context) {
  return leg_torque_figure(c, context, "fig14", "Fig. 14");
}

}  // namespace

FigureEntry fig14_figure() { return {"fig14", "", "whole-body", draw_fig14}; }

}  // namespace pedilab
