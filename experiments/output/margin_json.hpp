#pragma once
// The ZMP margin figures as metrics.json keys, written once for the plan's (prefix "lipm_"), the
// whole body's and the drive's: PREFIX + zmp_margin_min [m], zmp_margin_min_time [s],
// zmp_margin_p5 [m], zmp_violation_time [s], zmp_violation_integral [mm s]. A margin never
// measured (no defined ZMP: infinite) is null, as JSON has no infinity.

#include <cmath>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "core/metrics/margin_figures.hpp"
#include "core/metrics/margin_profile.hpp"

namespace pedilab {

inline void put_margin_json(nlohmann::json& j, const MarginFigures& m, std::string_view prefix = "") {
  const auto finite_or_null = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  const std::string p(prefix);
  j[p + "zmp_margin_min"] = finite_or_null(m.min);
  j[p + "zmp_margin_min_time"] = m.min_time;
  j[p + "zmp_margin_p5"] = finite_or_null(m.p5);
  j[p + "zmp_violation_time"] = m.violation_time;
  j[p + "zmp_violation_integral"] = kMillimetreSecondsPerMetreSecond * m.violation_integral;
}

}  // namespace pedilab
