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

// The files' names and the paper's figures they are compared with in their titles.
struct PlanFigureNames {
  std::string time = "fig6_time";  // x and y against t
  std::string time_figure = "Fig. 6";
  std::string xy = "fig12c_xy";    // the xy-plane
  std::string xy_figure = "Fig. 12c";
};

// Writes <run_folder>/plots/<names.time>.png and <names.xy>.png. Throws PlotError.
void plot_plan_figures(const std::filesystem::path& run_folder, std::span<const IntervalPlan> plans,
                       const SoleGeometry& sole, const std::string& title, const PlanFigureNames& names = {});

}  // namespace pedilab
