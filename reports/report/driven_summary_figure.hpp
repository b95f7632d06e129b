#pragma once
// The driven summary figure: per planner variant (x stabiliser ...) and drive stage, the share of
// drives that did not end standing, the capture margin p5 and the touchdown error, each with its
// 95 % interval as an error bar (the driven table's values, driven_table.hpp).

#include <filesystem>
#include <optional>
#include <string>

#include "reports/report/driven_table.hpp"

namespace pedilab {

// Writes <report folder>/figures/driven/driven_summary.png; its path relative to the report folder,
// or none when no drive stage ran.
std::optional<std::string> plot_driven_summary(const DrivenSummary& summary, const std::filesystem::path& folder);

}  // namespace pedilab
