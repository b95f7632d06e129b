#pragma once
// The ZMP margin figures' columns, declared once for every stage that measures a margin (lipm,
// wb, drive, drive_online): PREFIX + zmp_margin_min [m], zmp_margin_p5 [m], zmp_violation_time
// [s], zmp_violation_integral [mm s] (docs/metrics.md "Metrics").

#include <string>

#include "core/metrics/margin_figures.hpp"
#include "core/metrics/margin_profile.hpp"
#include "experiments/run/column_table.hpp"

namespace pedilab {

// `of_what` names the ZMP measured ("the planned LIPM ZMP", ...); `margin` reads its figures from
// the stage's source.
template <class Source, class MarginOf>
void add_margin_columns(ColumnTable<Source>& table, const std::string& of_what, MarginOf margin) {
  table.add("zmp_margin_min", "m", "least signed distance of " + of_what + " to the support region (positive inside)",
            [margin](const Source& s) -> Cell { return margin(s).min; });
  table.add("zmp_margin_p5", "m", "time-weighted 5th percentile of that margin",
            [margin](const Source& s) -> Cell { return margin(s).p5; });
  table.add("zmp_violation_time", "s", "time " + of_what + " spends outside the support region",
            [margin](const Source& s) -> Cell { return margin(s).violation_time; });
  table.add("zmp_violation_integral", "mm s", "integral of the distance outside the support region over time",
            [margin](const Source& s) -> Cell { return kMillimetreSecondsPerMetreSecond * margin(s).violation_integral; });
}

}  // namespace pedilab
