#pragma once
// What the robustness trials show: robustness_summary.csv (per planner x scenario x mode the
// trials, falls, fall rate and its Wilson 95 % interval), paired.csv (every pair of planners on
// the same trials: discordant counts and the exact McNemar p-value), capacity.csv, and the report
// section: the summary table, the fall rate against the push impulse (binned, with intervals)
// and a polar plot of the push capacity per direction.

#include <filesystem>

#include "experiments/run/figures/figure_registry.hpp"
#include "experiments/run/robustness/robustness_run.hpp"

namespace pedilab {

// Writes the CSVs into `folder` (the run's output) and the plots under folder/figures/robustness.
FigureSection report_robustness(const RobustnessSpec& spec, const RobustnessTables& tables,
                                const std::filesystem::path& folder);

// A trial counts as a fall when the robot did not end it standing: it fell, or the plan or the IK
// failed so that it could not walk on ("end" other than "completed").
bool trial_failed(const ResultsTable& trials, std::size_t row);

}  // namespace pedilab
