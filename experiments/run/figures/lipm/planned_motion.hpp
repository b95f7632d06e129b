#pragma once
// Shared by Fig. 6 and Fig. 12: the planned COM, ZMP and feet of a case, as data and plots.

#include <string>

#include "experiments/run/figures/figure_registry.hpp"
#include "reports/plan/plan_plots.hpp"

namespace pedilab {

// Plans the case, writes trajectory.csv and intervals.csv under figures/<key>/ and plots them.
void plot_planned_motion(const FigureCase& c, const FigureContext& context, const std::string& key,
                         const PlanFigureNames& names);

}  // namespace pedilab
