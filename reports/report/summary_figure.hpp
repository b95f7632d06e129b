#pragma once
// The report's first figure, the answer at a glance: each planner variant's plan time per interval
// against its inverse-dynamics integrated ZMP violation (both the mean over the variant's points,
// i.e. over the scenarios and variations: neither depends on the stabiliser), falls in the driven
// simulation marked, with one ring per stabiliser when several drove the robot.

#include <filesystem>
#include <string>
#include <vector>

#include "reports/report/document.hpp"
#include "reports/report/results_table.hpp"

namespace pedilab {

struct SummaryPoint {
  std::string planner;
  std::string family;
  double plan_time_us = 0.0;  // mean of lipm.plan_time_median_us
  double violation = 0.0;     // mean of the violation column [mm s]
  bool fell = false;          // drive.fell or drive_online.fell = 1 (or unfinished) at any of its points
  // The stabilisers (the points' `stabiliser`, "" without one) it fell or stopped with, in order.
  std::vector<std::string> fell_with;
};

// The violation column the figure uses: wb.zmp_violation_integral, or without the whole-body stage
// lipm.zmp_violation_integral; empty if neither is in `results`.
std::string summary_violation_column(const ResultsTable& results);

// One point per planner variant with both means defined, in order of first appearance.
std::vector<SummaryPoint> summary_points(const ResultsTable& results);

// Writes figures/summary/summary.png under `report_folder`; returns the image with its caption
// (or a sentence saying why there is no figure). Throws PlotError.
Document summary_figure(const std::filesystem::path& report_folder, const ResultsTable& results);

}  // namespace pedilab
