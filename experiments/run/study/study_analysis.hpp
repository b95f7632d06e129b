#pragma once
// The study's results: study.csv (weights, objective, the two Pareto columns, whether the point
// is on the Pareto front), pairwise heat maps of the objective over q1..q4, the Pareto front of
// ZMP feasibility against COM goal accuracy, and the best weights against the paper's.

#include <filesystem>

#include "experiments/run/figures/figure_registry.hpp"
#include "reports/report/results_table.hpp"

namespace pedilab {

FigureSection analyse_study(const StudySpec& study, const ResultsTable& results,
                            const std::filesystem::path& report_folder);

}  // namespace pedilab
