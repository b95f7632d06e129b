#pragma once
// The report section of the tick stage: per planner variant the control tick's latency
// distribution (p50, p99, p99.9, max on a log scale, the 1 ms deadline drawn), the deadline
// misses planning at the boundary and ahead, and what planning ahead costs in tracking.

#include <filesystem>
#include <optional>

#include "experiments/run/figures/figure_registry.hpp"
#include "reports/report/results_table.hpp"

namespace pedilab {

// None if the results have no tick stage. The plot goes under folder/figures/tick.
std::optional<FigureSection> tick_latency_section(const ResultsTable& results, const std::filesystem::path& folder);

}  // namespace pedilab
