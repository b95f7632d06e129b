#pragma once
// The ZMP margin figures' columns, named and converted once for every stage that measures a margin
// (lipm, wb, drive, drive_online): PREFIX + zmp_margin_min [m], zmp_margin_p5 [m],
// zmp_violation_time [s], zmp_violation_integral [mm s] (README "Metrics").

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "core/metrics/margin_figures.hpp"
#include "core/metrics/margin_profile.hpp"

namespace pedilab {

inline constexpr std::array<std::string_view, 4> kMarginColumns = {"zmp_margin_min", "zmp_margin_p5",
                                                                   "zmp_violation_time", "zmp_violation_integral"};

inline void append_margin_columns(std::vector<std::string>& columns, std::string_view prefix) {
  for (std::string_view c : kMarginColumns) columns.push_back(std::string(prefix).append(c));
}

// The cells of those columns, in their order and units.
inline std::array<double, 4> margin_cells(const MarginFigures& m) {
  return {m.min, m.p5, m.violation_time, kMillimetreSecondsPerMetreSecond * m.violation_integral};
}

}  // namespace pedilab
