#pragma once
// What the robustness trials show: robustness_summary.csv (per planner x stabiliser x scenario x
// mode the trials, falls, fall rate and its Wilson 95 % interval), paired.csv (on the same trials,
// every pair of planners with the same stabiliser and every pair of stabilisers under the same
// planner: discordant counts and the exact McNemar p-value), capacity.csv, and the report section:
// the summary table, the stabilisers' pairs, the fall rate against the push impulse (binned, with
// intervals), the push capacity per planner x stabiliser (least and mean over the directions) and
// its polar plot per direction.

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
