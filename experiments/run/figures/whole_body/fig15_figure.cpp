// Fig. 15: the left-leg joint torques of the whole-body check (its step-variation walk).
#include "experiments/run/figures/whole_body/checked_case.hpp"

namespace pedilab {

namespace {

FigureSection draw_fig15(const FigureCase& c, const FigureContext& context) {
  return leg_torque_figure(c, context, "fig15", "Fig. 15");
}

}  // namespace

FigureEntry fig15_figure() { return {"fig15", "", "whole-body", draw_fig15}; }

}  // namespace pedilab
