#pragma once
// Figures of a planned run, after the paper: Fig. 6 (x and y against t: COM, ZMP, both feet,
// desired COM goals marked) and Fig. 12c (the xy-plane: footprints as sole rectangles, COM and
// ZMP paths). They read the run folder's trajectory.csv and intervals.csv.

#include <filesystem>
#include <span>
#include <string>

#include "core/geometry/support_region.hpp"
#include "core/planning/interval_plan.hpp"

namespace pedilab {

// Writes <run_folder>/plots/fig6_time.png and fig12c_xy.png. Throws PlotError.
void plot_plan_figures(const std::filesystem::path& run_folder, std::span<const IntervalPlan> plans,
                       const SoleGeometry& sole, const std::string& title);

}  // namespace pedilab
