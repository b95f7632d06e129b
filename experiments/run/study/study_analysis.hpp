#pragma once
// A study's results: study.csv (every candidate the search evaluated, its variables, its objective
// per training scenario and their mean, the Pareto columns, whether it is on the front),
// study_summary.csv (the final candidates, best, paper and the Pareto members, on the training and
// the test scenarios, objective and each of its terms), and the report section: best against the
// paper on train and test, the generalisation gap, the Pareto front on the test set, and how the
// objective responds to each variable.

#include <filesystem>

#include "experiments/run/figures/figure_registry.hpp"
#include "experiments/run/study/study_run.hpp"
#include "reports/report/results_table.hpp"

namespace pedilab {

FigureSection analyse_study(const StudySpec& study, const StudyRun& run, const ResultsTable& results,
                            const std::filesystem::path& report_folder);

}  // namespace pedilab
